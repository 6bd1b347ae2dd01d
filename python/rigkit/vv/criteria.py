"""Acceptance criteria as data: ``criteria.json`` beside this file, with
named sets and user overrides.

    crit = Criteria.load()                       # packaged defaults
    crit = Criteria.load("my-criteria.json")     # a file in the same layout
    crit = crit.with_overrides({"time_history.full-scale.anova.std_max": 0.30})
    crit.time_history("component")["sprague_geers"]["magnitude_max_percent"]  # 20.0
"""
from __future__ import annotations

import copy
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping

from rigkit._json_file import load_json

_PACKAGED = Path(__file__).with_name("criteria.json")


@dataclass(frozen=True)
class Criteria:
    data: dict
    source: str

    @classmethod
    def load(cls, path: str | Path | None = None) -> "Criteria":
        file = Path(path) if path is not None else _PACKAGED
        data = load_json(file, what="criteria")
        if not isinstance(data, dict) or "time_history" not in data:
            raise ValueError(f"{file}: criteria file needs a \"time_history\" object")
        return cls(data, str(file))

    def with_overrides(self, overrides: Mapping[str, Any]) -> "Criteria":
        """A copy with dotted keys replaced: {"time_history.full-scale.anova.std_max": 0.3}."""
        data = copy.deepcopy(self.data)
        for dotted, value in overrides.items():
            node = data
            parts = dotted.split(".")
            for part in parts[:-1]:
                if not isinstance(node.get(part), dict):
                    raise ValueError(f"criteria override '{dotted}': no group '{part}'")
                node = node[part]
            if parts[-1] not in node:
                raise ValueError(f"criteria override '{dotted}': no criterion '{parts[-1]}' (known: {', '.join(node)})")
            node[parts[-1]] = float(value)
        return Criteria(data, self.source + " (with overrides)")

    def time_history(self, name: str) -> dict:
        sets = self.data["time_history"]
        if name not in sets:
            raise ValueError(f"no time-history criteria named '{name}' (known: {', '.join(sets)})")
        return sets[name]

    def section(self, name: str) -> dict:
        if name not in self.data:
            raise ValueError(f"criteria have no section '{name}'")
        return self.data[name]
