"""The files a gravity-initialised deck starts from, as the seed report's
Appendix A lays them out: dynain.k (*INITIAL_STRESS_SHELL / _SOLID / _BEAM), the
include tree copied with each file's *NODE blocks moved behind a *END (the
coordinates come from nodesin.k instead), and the GravInit main that
includes both and runs no relaxation phase.

Everything here works on text: the copied files are the writer's bytes for
the edited deck (rigkit.Deck.render), with whole keyword blocks moved, so a
diff against the original shows the edited cards and the moved blocks only.
"""
from __future__ import annotations

from pathlib import PurePosixPath

import numpy as np

from rigkit.solver.outputs import fit_long_field

# Keyword blocks the restart deck must not read: the settled coordinates
# replace the nodes, and the relaxation already happened.
DISABLED_KEYWORDS = ("NODE", "CONTROL_DYNAMIC_RELAXATION")

# Element kinds as the solver numbers them (ElementState::Kind), and each
# keyword's six stress fields in Voigt order xx yy zz xy yz zx.
_STRESS_KEYWORDS = {0: "INITIAL_STRESS_SHELL", 1: "INITIAL_STRESS_SOLID", 2: "INITIAL_STRESS_BEAM"}
_VOIGT = ("sigxx", "sigyy", "sigzz", "sigxy", "sigyz", "sigzx")
_STRESS_FIELDS = {"INITIAL_STRESS_SHELL": _VOIGT, "INITIAL_STRESS_SOLID": _VOIGT,
                  "INITIAL_STRESS_BEAM": ("sig11", "sig22", "sig33", "sig12", "sig23", "sig31")}


def _keyword_name(line: bytes) -> str:
    """The keyword a '*' line opens, upper case, without format marks (+, %, -)."""
    token = line[1:].split(None, 1)[0] if line[1:].strip() else b""
    return token.decode("ascii", "replace").upper().rstrip("+%-")


def _lines(data: bytes) -> list[bytes]:
    return data.splitlines(keepends=True)


def _eol(data: bytes) -> bytes:
    return b"\r\n" if b"\r\n" in data else b"\n"


def disable_behind_end(data: bytes, names=DISABLED_KEYWORDS) -> tuple[bytes, dict[str, int]]:
    """The file with every keyword block called one of `names` moved after a
    *END at its end (the file's own *END when it has one, else a new one),
    in their order; everything else keeps its bytes and order. Returns the
    text and how many blocks of each name moved."""
    eol = _eol(data)
    blocks: list[list[bytes]] = [[]]  # blocks[0]: text before the first keyword
    after_end: list[bytes] = []
    end_line: bytes | None = None
    for line in _lines(data):
        if end_line is not None:
            after_end.append(line)
        elif line.startswith(b"*"):
            if _keyword_name(line) == "END":
                end_line = line
            else:
                blocks.append([line])
        else:
            blocks[-1].append(line)
    kept, moved = [blocks[0]], []
    counts: dict[str, int] = {}
    for block in blocks[1:]:
        name = _keyword_name(block[0])
        if name in names:
            counts[name] = counts.get(name, 0) + 1
            moved.append(block)
        else:
            kept.append(block)
    if not moved:
        return data, counts
    out = b"".join(b"".join(b) for b in kept)
    if out and not out.endswith(b"\n"):
        out += eol
    out += end_line if end_line is not None else b"*END" + eol
    if not out.endswith(b"\n"):
        out += eol
    for block in moved:
        text = b"".join(block)
        out += text if text.endswith(b"\n") else text + eol
    return out + b"".join(after_end), counts


def insert_before_end(data: bytes, text: bytes) -> bytes:
    """`text` (whole keyword blocks) put before the file's *END, or at its end."""
    eol = _eol(data)
    text = text.replace(b"\r\n", b"\n").replace(b"\n", eol)
    out: list[bytes] = []
    placed = False
    for line in _lines(data):
        if not placed and line.startswith(b"*") and _keyword_name(line) == "END":
            if out and not out[-1].endswith(b"\n"):
                out[-1] += eol
            out.append(text)
            placed = True
        out.append(line)
    if not placed:
        if out and not out[-1].endswith(b"\n"):
            out[-1] += eol
        out.append(text)
    return b"".join(out)


def relative_names(deck, main_dir) -> list[str]:
    """Each file's path relative to the main file's folder (POSIX), so the
    copy keeps the layout the include cards name. A file outside that folder
    cannot be placed beside the copy: ValueError names it."""
    from pathlib import Path

    main_dir = Path(main_dir).resolve()
    names = []
    for f in deck.files:
        p = Path(f["path"]).resolve()
        try:
            names.append(str(PurePosixPath(*p.relative_to(main_dir).parts)))
        except ValueError:
            raise ValueError(f"{f['path']}: the include is outside the main file's folder {main_dir}; "
                             "gravity-init copies the tree under --out with its relative layout, which this file has "
                             "not (copy the tree under one folder first)") from None
    return names


def dynain_text(settled: dict, deck_name: str, time: float) -> str:
    """*INITIAL_STRESS_SHELL, _SOLID and _BEAM for every element the run gave
    a state, laid out by the schema (rigkit.keyword_text: long
    format where a value needs it; values rounded to the 13 or more digits a
    20-column field holds)."""
    from rigkit import keyword_text

    ids = np.asarray(settled.get("element_id", ()), dtype=np.int64)
    points = np.asarray(settled.get("points", ()), dtype=np.int64)
    kind = np.asarray(settled.get("kind", ()), dtype=np.int64)
    rule = np.asarray(settled.get("rule", np.zeros(ids.size)), dtype=np.int64)
    stress = np.asarray(settled.get("stress", np.zeros((0, 6))), dtype=float).reshape(-1, 6)
    eps = np.asarray(settled.get("plastic_strain", ()), dtype=float)
    zeta = np.asarray(settled.get("zeta", ()), dtype=float)
    starts = np.concatenate([[0], np.cumsum(points)]).astype(np.int64)
    cards: dict[str, list] = {name: [] for name in _STRESS_KEYWORDS.values()}
    for k, eid in enumerate(ids):
        rows = range(int(starts[k]), int(starts[k + 1]))
        name = _STRESS_KEYWORDS[int(kind[k])]
        out = cards[name]
        if name == "INITIAL_STRESS_SHELL":
            out.append(("element", {"eid": int(eid), "nplane": 1, "nthick": len(rows)}))
        elif name == "INITIAL_STRESS_SOLID":
            out.append(("element", {"eid": int(eid), "nint": len(rows)}))
        else:  # global axes (LOCAL 0); trusses have no section rule
            header = {"eid": int(eid), "npts": len(rows), "local": 0}
            if rule[k] > 0:
                header["rule"] = int(rule[k])
            out.append(("element", header))
        for r in rows:
            values = dict(zip(_STRESS_FIELDS[name], (fit_long_field(float(v)) for v in stress[r])))
            values["eps"] = fit_long_field(float(eps[r]))
            if name == "INITIAL_STRESS_SHELL":
                values["t"] = fit_long_field(float(zeta[r]))
            out.append(("stress", values))
    head = (f"$ dynain.k from rigkit gravity-init of {deck_name}: integration-point stresses (global axes) and "
            f"effective plastic strains at the end of the settle (pseudo-time {time:.6g})\n")
    body = "".join(keyword_text(name, c) for name, c in cards.items() if c)
    return head + "*KEYWORD\n" + body + "*END\n"


def gravinit_main_text(copied_main: bytes) -> bytes:
    """The GravInit main: the copied main file with the settled coordinates
    and stresses included, and dynamic relaxation switched off even where a
    curve's SIDR asks for it (IDRFLG = -999)."""
    from rigkit import keyword_text

    extra = ("$ rigkit gravity-init: start from the settled state (nodesin.k, dynain.k), no relaxation phase\n"
             "*INCLUDE\nnodesin.k\n*INCLUDE\ndynain.k\n"
             + keyword_text("CONTROL_DYNAMIC_RELAXATION", [("dr", {"idrflg": -999})]))
    return insert_before_end(copied_main, extra.encode())


def gravinit_name(main_name: str) -> str:
    """00Main.k gives 00MainGravInit.k."""
    p = PurePosixPath(main_name)
    return str(p.with_name(p.stem + "GravInit" + p.suffix))
