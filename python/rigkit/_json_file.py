"""One JSON file read with an error that names it: the file, and the line
and column of bad JSON (criteria, histories, test conditions)."""
from __future__ import annotations

import json
from pathlib import Path


def load_json(path: str | Path, error: type[Exception] = ValueError, what: str = ""):
    """The document in `path`; `error` (ValueError unless given) when it
    cannot be read or is not JSON. `what` names the document in the message."""
    try:
        return json.loads(Path(path).read_text(encoding="utf-8"))
    except OSError as exc:
        raise error(f"{path}: cannot read{' ' + what if what else ''}: {exc.strerror or exc}") from None
    except json.JSONDecodeError as exc:
        raise error(f"{path}:{exc.lineno}:{exc.colno}: {what + ' ' if what else ''}not valid JSON: {exc.msg}") from None
