"""NCHRP 22-24 solution verification (report Table B-1) from an energy history.

The history is an LS-DYNA ``glstat`` file or a rigkit history (CSV or JSON)
with these channels (names as glstat gives them): ``total_energy``,
``internal_energy``, ``hourglass_energy`` (required), ``kinetic_energy``,
``added_mass``, ``percentage_increase`` and ``sliding_interface_energy``
(optional). Part-level and
topological facts come from the history's ``meta`` (rigkit JSON):

    "meta": {
      "initial_mass": 36200.0,
      "parts": {"7803": {"name": "welds", "internal_energy": 1.2e5, "hourglass_energy": 3.1e3,
                         "mass": 1.5, "added_mass": 6.0, "moving": true}, ...},
      "contacts": {"7": {"name": "bar on block", "peak_energy": 2.1e3, "lowest_energy": -15.0}, ...},
      "shooting_nodes": false,
      "negative_volumes": false
    }

A criterion the history cannot answer is reported as not assessed (None),
never as passed.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from rigkit.vv.criteria import Criteria
from rigkit.vv.curves import CurveSet
from rigkit.vv.readers import read_curves
from rigkit.vv.results import _clean


@dataclass
class VerificationRow:
    criterion: str
    value_percent: float | None  # the "Change (%)" column; None when not a ratio
    passed: bool | None          # None: not assessed
    detail: str = ""


@dataclass
class VerificationResult:
    rows: list[VerificationRow]
    source: str
    notes: list[str] = field(default_factory=list)

    @property
    def passed(self) -> bool:
        """True when no assessed criterion fails (see ``not_assessed``)."""
        return all(r.passed is not False for r in self.rows)

    @property
    def not_assessed(self) -> list[str]:
        return [r.criterion for r in self.rows if r.passed is None]

    def to_dict(self) -> dict:
        return _clean({"format": "rigkit-solution-verification", "version": 1, "source": self.source,
                       "rows": [r.__dict__ for r in self.rows], "passed": self.passed,
                       "not_assessed": self.not_assessed, "notes": self.notes})

    def table(self) -> str:
        width = 78
        lines = ["Analysis Solution Verification Table (NCHRP 22-24, report Table B-1)",
                 f"{'Verification evaluation criterion':{width}}  {'Change (%)':>10}  Pass?"]
        for r in self.rows:
            value = "-" if r.value_percent is None else f"{r.value_percent:.2f}"
            verdict = "n/a" if r.passed is None else ("YES" if r.passed else "NO")
            lines.append(f"{r.criterion:{width}}  {value:>10}  {verdict}")
            if r.detail:
                lines.append(f"    {r.detail}")
        lines.append("")
        lines.append(f"The analysis solution {'passes' if self.passed else 'does NOT pass'} the assessed criteria"
                     + (f"; not assessed: {len(self.not_assessed)}" if self.not_assessed else "") + ".")
        return "\n".join(lines) + "\n"


def _ratio_row(criterion: str, numerator: float, denominator: float, limit: float, detail: str = "") -> VerificationRow:
    if denominator == 0:
        return VerificationRow(criterion, None, None, "denominator is zero: " + (detail or "cannot form the ratio"))
    ratio = abs(numerator / denominator)
    return VerificationRow(criterion, 100 * ratio, bool(ratio < limit), detail)


def _series(curves: CurveSet, name: str):
    return curves.channels[name].y if name in curves else None


def _negative_sliding_row(sliding, contacts: dict, limit: float, floor: float = 0.0) -> VerificationRow:
    """The sliding interface energy (the total, and each interface the meta
    lists) must not fall below -limit x its peak: a negative contact energy
    means forces that push bodies together, i.e. a penetration the contact
    did not resolve. Energies within `floor` of zero are round-off (an
    interface that never touched)."""
    label = f"Sliding interface energy not negative by more than {100 * limit:g} % of its peak"
    candidates = []
    if sliding is not None and len(sliding):
        candidates.append(("all interfaces", float(max(sliding.max(), 0.0)), float(min(sliding.min(), 0.0))))
    for cid, c in contacts.items():
        candidates.append((f"contact {cid} {c.get('name', '')}".strip(), float(max(c.get("peak_energy", 0.0), 0.0)),
                           float(min(c.get("lowest_energy", 0.0), 0.0))))
    if not candidates:
        return VerificationRow(label, None, None, "no sliding interface energy in the history")
    candidates = [(n, p if p > floor else 0.0, lo if lo < -floor else 0.0) for n, p, lo in candidates]
    active = [c for c in candidates if c[1] > 0 or c[2] < 0]
    if not active:
        return VerificationRow(label, None, None, "no contact energy (no interface touched)")
    def share(c):
        return -c[2] / c[1] if c[1] > 0 else float("inf")
    worst = max(active, key=share)
    name, peak, lowest = worst
    ratio = share(worst)
    return VerificationRow(label, 100 * ratio + 0.0 if ratio != float("inf") else None, bool(ratio <= limit),
                           f"{name}: lowest {lowest:.6g}, peak {peak:.6g}")


def verify_solution(history: str | Path | CurveSet, *, criteria_file=None) -> VerificationResult:
    curves = read_curves(history) if isinstance(history, (str, Path)) else history
    lim = Criteria.load(criteria_file).section("solution_verification")
    meta = curves.meta or {}
    total, internal, hourglass = (_series(curves, n) for n in ("total_energy", "internal_energy", "hourglass_energy"))
    missing = [n for n, s in (("total_energy", total), ("internal_energy", internal),
                              ("hourglass_energy", hourglass)) if s is None]
    if missing:
        raise ValueError(f"{curves.source}: energy history lacks {', '.join(missing)} "
                         f"(channels: {', '.join(curves.names())})")
    rows = [
        _ratio_row(f"Total energy must not vary more than {100 * lim['total_energy_change_max']:g} % from start to end",
                   total[-1] - total[0], total[0], lim["total_energy_change_max"],
                   f"start {total[0]:.6g}, end {total[-1]:.6g}"),
        _ratio_row(f"Hourglass energy at the end < {100 * lim['hourglass_of_initial_total_max']:g} % of the initial total",
                   hourglass[-1], total[0], lim["hourglass_of_initial_total_max"]),
        _ratio_row(f"Hourglass energy at the end < {100 * lim['hourglass_of_internal_max']:g} % of the internal energy at the end",
                   hourglass[-1], internal[-1], lim["hourglass_of_internal_max"]),
    ]
    parts = meta.get("parts") or {}
    label = f"Part with the most hourglass energy < {100 * lim['part_hourglass_of_internal_max']:g} % of its internal energy"
    with_hg = {pid: p for pid, p in parts.items() if "hourglass_energy" in p and "internal_energy" in p}
    if with_hg:
        pid, p = max(with_hg.items(), key=lambda kv: kv[1]["hourglass_energy"])
        rows.append(_ratio_row(label, p["hourglass_energy"], p["internal_energy"],
                               lim["part_hourglass_of_internal_max"], f"part {pid} {p.get('name', '')}".strip()))
    else:
        rows.append(VerificationRow(label, None, None, "no part energies in the history's meta"))

    label = f"Mass added to the model < {100 * lim['added_mass_max']:g} % of its initial mass"
    increase, added = _series(curves, "percentage_increase"), _series(curves, "added_mass")
    if increase is not None:
        rows.append(VerificationRow(label, float(increase[-1]), bool(increase[-1] / 100 < lim["added_mass_max"]),
                                    "from glstat 'percentage increase'"))
    elif added is not None and meta.get("initial_mass"):
        rows.append(_ratio_row(label, added[-1], float(meta["initial_mass"]), lim["added_mass_max"]))
    else:
        rows.append(VerificationRow(label, None, None, "no added-mass history (mass scaling off, or not recorded)"))

    label = f"Part with the most added mass < {100 * lim['part_added_mass_max']:g} % of its initial mass"
    with_mass = {pid: p for pid, p in parts.items() if "added_mass" in p and p.get("mass")}
    if with_mass:
        pid, p = max(with_mass.items(), key=lambda kv: kv[1]["added_mass"] / kv[1]["mass"])
        rows.append(_ratio_row(label, p["added_mass"], p["mass"], lim["part_added_mass_max"],
                               f"part {pid} {p.get('name', '')}".strip()))
    else:
        rows.append(VerificationRow(label, None, None, "no part masses in the history's meta"))

    label = f"Moving parts have < {100 * lim['moving_added_mass_max']:g} % of mass added"
    moving = [p for p in with_mass.values() if p.get("moving")]
    if moving:
        rows.append(_ratio_row(label, sum(p["added_mass"] for p in moving), sum(p["mass"] for p in moving),
                               lim["moving_added_mass_max"]))
    else:
        rows.append(VerificationRow(label, None, None, "no moving parts marked in the history's meta"))

    for key, text in (("shooting_nodes", "There are no shooting nodes in the solution"),
                      ("negative_volumes", "There are no solid elements with negative volumes")):
        flag = meta.get(key)
        rows.append(VerificationRow(text, None, None if flag is None else not bool(flag),
                                    "" if flag is not None else f"'{key}' not in the history's meta"))
    # A settle (dynamic relaxation or the damped settle) that did not converge
    # leaves the transient starting from a state that is not at rest.
    settle = meta.get("settle")
    label = "The settling phase (dynamic relaxation or damped settle) converged"
    if settle is None:
        rows.append(VerificationRow(label, None, None, "no settling phase run"))
    else:
        rows.append(VerificationRow(label, None, bool(settle.get("converged")),
                                    f"{settle.get('cycles', 0)} cycles, pseudo-time {settle.get('pseudo_time', 0.0):.6g}"))
    # round-off: a billionth of the largest total energy of the run
    floor = 1e-9 * float(max(abs(total.max()), abs(total.min()))) if len(total) else 0.0
    rows.append(_negative_sliding_row(_series(curves, "sliding_interface_energy"), meta.get("contacts") or {},
                                      lim["negative_sliding_of_peak_max"], floor))
    return VerificationResult(rows, curves.source)
