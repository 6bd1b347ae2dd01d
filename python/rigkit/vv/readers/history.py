"""rigkit's own history file in JSON (the CSV form is read by csv_reader).

Layout, version 1::

    {
      "format": "rigkit-history", "version": 1,
      "time": {"unit": "s", "values": [0.0, 0.0001, ...]},
      "channels": {
        "ax": {"unit": "g", "values": [...]},
        "kinetic_energy": {"unit": "J", "values": [...]}
      },
      "meta": {"run": "...", "initial_mass": 36200.0, ...}
    }

Every channel shares the time column. ``meta`` is free-form; the solution
verification reads its keys (see rigkit.vv.verification).
"""
from __future__ import annotations

from pathlib import Path

from rigkit._json_file import load_json
from rigkit.vv.curves import Curve, CurveSet


def _require(condition: bool, path: Path, message: str) -> None:
    if not condition:
        raise ValueError(f"{path}: {message}")


def read_history_json(path: str | Path) -> CurveSet:
    path = Path(path)
    doc = load_json(path)
    _require(isinstance(doc, dict) and doc.get("format") == "rigkit-history", path,
             "not a rigkit history file (expected \"format\": \"rigkit-history\")")
    _require(doc.get("version") == 1, path, f"history version {doc.get('version')!r} is not supported (only 1)")
    time = doc.get("time")
    _require(isinstance(time, dict) and isinstance(time.get("values"), list), path,
             "\"time\" must be an object with a \"values\" list")
    channels = doc.get("channels")
    _require(isinstance(channels, dict) and channels, path, "\"channels\" must be a non-empty object")
    out = {}
    for name, channel in channels.items():
        _require(isinstance(channel, dict) and isinstance(channel.get("values"), list), path,
                 f"channel '{name}' must be an object with a \"values\" list")
        try:
            out[name] = Curve(name, time["values"], channel["values"], str(channel.get("unit", "")),
                              str(time.get("unit", "s")), str(path))
        except (TypeError, ValueError) as exc:
            raise ValueError(f"{path}: channel '{name}': {exc}") from None
    meta = doc.get("meta", {})
    _require(isinstance(meta, dict), path, "\"meta\" must be an object")
    return CurveSet(out, source=str(path), meta=meta)
