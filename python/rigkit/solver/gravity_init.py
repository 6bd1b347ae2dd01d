"""rigkit.solver.gravity_init: settle a deck under its own gravity and write
the deck that starts from the settled state, as the seed report's Appendix A
does by hand (nodesin.k, dynain.k, every include's *NODE blocks behind a
*END, 00MainGravInit.k), then check that the new deck really starts at rest.

    from rigkit.solver import gravity_init
    result = gravity_init("model/00Main.k", "settled/", method="dr")

Steps: (1) settle with every contact active: the deck's
*CONTROL_DYNAMIC_RELAXATION (method "dr"), damped settling ("damped") or
kinetic damping ("kinetic");
body loads without a relaxation curve are ramped in over `ramp_cycles`;
(2) write dynain.k, nodesin.k, the copied tree with spring offsets and
airbag CN set to their settled values, and the GravInit main; (3) run the
GravInit main under gravity for `check_time` with its initial velocities
left out and judge: largest nodal speed, kinetic energy against the
settling work, support loads (contact interfaces and rigid walls), drift.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

from rigkit._json_file import load_json
from rigkit.solver import restart_files
from rigkit.solver._files import Staging
from rigkit.solver.outputs import nodesin_text
from rigkit.solver.result import RunResult
from rigkit.solver.suspension_loads import leaf_spring_loads, leaf_spring_lines

METHODS = ("dr", "damped", "kinetic")
DEFAULT_RAMP_CYCLES = 5000
# A settle is static when, besides DRTOL's kinetic-energy test, the
# out-of-balance force is below this fraction of the weight (L2 norms over
# the free nodes and bodies): an overdamped settle creeps with almost no
# kinetic energy, and on the 45-ft vehicle DRTOL alone passed 2 mm into a
# 20-mm air-spring sag.
FORCE_TOLERANCE = 1e-3
# The damped settle's damping, as a fraction of critical for the lowest
# frequency the solver estimates. Mass-proportional damping slows the
# slowest mode to a decay rate of fraction x omega_1 below critical and
# omega_1 / (2 fraction) above it, so a settle is fastest near critical.
# The estimate runs above omega_1 while the load ramps in, so nominal 0.5
# (measured: a mass on a spring as fast as at 1, the cantilever strip 2.4
# times faster than at 0.05, 5 times faster than at 0.7).
DEFAULT_DAMPING = 0.5
DEFAULT_CHECK_TIME_S = 0.05     # 50 ms, the at-rest check
SPEED_LIMIT_MM_S = 5.0          # largest nodal speed at rest
KINETIC_FRACTION = 1e-3         # of the settling work
SUPPORT_LOAD_CHANGE = 0.01      # a support load may change by 1 %
SUPPORT_LOAD_FLOOR = 1e-3       # supports carrying less than this fraction of the weight are not judged

# Gravity's magnitude in the unit systems crash decks use, and what 1 mm/s
# and 1 s are in each (ton-mm-s, kg-m-s, kg-mm-ms, lbf-s2/in-in-s).
_UNIT_SYSTEMS = (
    (9810.0, "mm, s", 1.0, 1.0),
    (9.81, "m, s (or mm, ms)", 1e-3, 1.0),  # m/s and mm/ms are the same speed; time 1 or 1000: see _time_unit
    (0.00981, "mm, ms", 1e-3, 1e3),
    (386.09, "in, s", 1 / 25.4, 1.0),
    (32.174, "ft, s", 1 / 304.8, 1.0),
)


@dataclass
class Check:
    name: str
    passed: bool
    measured: float
    limit: float
    detail: str = ""

    def as_dict(self) -> dict:
        return {"name": self.name, "passed": self.passed, "measured": self.measured, "limit": self.limit,
                "detail": self.detail}


@dataclass
class GravityInitResult:
    settle: RunResult
    check: RunResult | None
    checks: list[Check]
    not_kept: list[str]
    files: list[str]
    out_dir: str
    method: str
    units: str
    main_name: str
    gravinit_name: str
    supports: list[dict] = field(default_factory=list)           # at the end of the check run
    settled_supports: list[dict] = field(default_factory=list)   # at the end of the settle
    problems: list[str] = field(default_factory=list)  # why a check could not run
    moved_blocks: dict = field(default_factory=dict)   # keyword -> blocks moved behind *END in the copied tree
    warnings: list[str] = field(default_factory=list)  # what may have kept the settle from its static state
    speed_limit: float = 0.0
    check_time: float = 0.0
    report_notes: list[str] = field(default_factory=list)  # parts of the report that could not be made
    damping: float | None = None  # the damped settle's fraction of critical (None for dynamic relaxation)
    hold: str = "none"            # the settle's inertia relief (HOLDS)

    @property
    def converged(self) -> bool:
        return self.settle.relaxation_converged

    @property
    def passed(self) -> bool:
        return self.converged and bool(self.checks) and all(c.passed for c in self.checks) and not self.problems


def unit_system(gravity: float) -> tuple[str, float, float] | None:
    """(name, one mm/s in deck speed units, one second in deck time units) from |g|, or None."""
    for g, name, mm_per_s, second in _UNIT_SYSTEMS:
        if abs(gravity - g) <= 0.01 * g:
            if g == 9.81:
                return name, 1e-3, 1.0  # mm/ms = m/s: the speed is the same; the check time is taken as seconds
            return name, mm_per_s, second
    return None


def _supports(result: RunResult) -> list[dict]:
    """The load each contact interface and rigid wall carries at its last
    sample (the magnitude of the force on its slave side), with where a
    penalty contact's force acts (a tyre's contact patch)."""
    out = []
    titles = {int(c["id"]): c.get("title", "") for c in result.contacts}
    for h in result.contact_forces:
        if len(h["time"]):
            f = np.array([h["fx"][-1], h["fy"][-1], h["fz"][-1]])
            first = np.array([h["fx"][0], h["fy"][0], h["fz"][0]])
            at = [float(h[k][-1]) for k in ("cx", "cy", "cz")] if len(h.get("cx", ())) else []
            out.append({"kind": "contact", "id": int(h["id"]), "title": titles.get(int(h["id"]), ""),
                        "force": f.tolist(), "load": float(np.linalg.norm(f)),
                        "first_load": float(np.linalg.norm(first)),
                        "at": at if at and all(math.isfinite(v) for v in at) else None})
    for w in result.rigid_walls:
        if len(w["time"]):
            out.append({"kind": "rigid wall", "id": int(w["id"]), "load": float(abs(w["normal_force"][-1])),
                        "first_load": float(abs(w["normal_force"][0])), "force": [float(w["fx"][-1]),
                                                                                   float(w["fy"][-1]),
                                                                                   float(w["fz"][-1])]})
    return out


def supported_weight(settle: RunResult) -> float:
    """The weight the supports carry: of the mass free to move (what no SPC
    or MAT_RIGID CON1 holds in all three translations: not the road)."""
    mass = settle.free_mass if settle.free_mass is not None else settle.total_mass
    return float(mass) * float(np.linalg.norm(settle.body_acceleration))


def _support_total(supports: list[dict], settle: RunResult) -> dict:
    """The supports' force along the body load's acceleration (LOAD_BODY's
    base acceleration points up for gravity down: on the supported side the
    upward reaction counts positive) and its share of the supported weight."""
    g = np.asarray(settle.body_acceleration, dtype=float)
    norm = float(np.linalg.norm(g))
    weight = supported_weight(settle)
    along = float(sum(np.dot(np.asarray(s["force"], dtype=float), g) / norm for s in supports)) if norm > 0 else 0.0
    return {"along_gravity": along, "weight": weight, "of_weight": along / weight if weight > 0 else 0.0}


WHEEL_WORDS = ("tire", "tyre", "wheel")


def wheel_rows(settle: RunResult) -> list[dict]:
    """The wheels at the end of the settle: the slave parts of penalty
    contacts whose title names a tire, tyre or wheel, each with the force
    the contact exerts on it and where it acts (its contact patch)."""
    titles = {int(p["id"]): p.get("title", "") for p in settle.parts}
    rows = []
    for c in settle.contacts:
        for p in c.get("part_loads", ()):
            title = titles.get(int(p["part"]), "")
            at = [float(v) for v in p["at"]]
            if any(w in title.lower() for w in WHEEL_WORDS) and all(math.isfinite(v) for v in at):
                rows.append({"part": int(p["part"]), "title": title, "contact": int(c["id"]),
                             "force": [float(v) for v in p["force"]], "at": at})
    return rows


def wheel_loads(wheels: list[dict], settle: RunResult) -> dict:
    """Each wheel's load along gravity, the axles and, for a five-axle
    tractor-semitrailer, the report's axle groups M1, M2+M3, M4+M5 (also
    in mass units: load / |g|).

    Axles: the wheels sorted along the horizontal direction in which their
    contact patches spread most, front (that direction's largest coordinate)
    first; a new axle starts where the gap to the previous wheel exceeds 5 %
    of the wheelbase (tandem axles are some 1.3 m apart, the wheels of one
    axle share their position to a few millimetres)."""
    g = np.asarray(settle.body_acceleration, dtype=float)
    norm = float(np.linalg.norm(g))
    if norm == 0 or not wheels:
        return {"wheels": [], "axles": [], "groups": {}}
    up = g / norm  # LOAD_BODY's base acceleration: up for gravity down
    rows = [dict(w, load=float(np.dot(np.asarray(w["force"], dtype=float), up))) for w in wheels]
    pts = np.array([r["at"] for r in rows])
    flat = pts - np.outer(pts @ up, up)  # onto the ground plane
    flat -= flat.mean(axis=0)
    axis = np.linalg.svd(flat, full_matrices=False)[2][0] if len(rows) > 1 else np.array([1.0, 0.0, 0.0])
    axis = axis if axis[np.argmax(np.abs(axis))] > 0 else -axis
    for r, p in zip(rows, pts):
        r["station"] = float(p @ axis)
    rows.sort(key=lambda r: -r["station"])
    span = rows[0]["station"] - rows[-1]["station"]
    axles: list[list[dict]] = []
    for r in rows:
        if axles and axles[-1][-1]["station"] - r["station"] <= 0.05 * span:
            axles[-1].append(r)
        else:
            axles.append([r])
    axle_rows = [{"wheels": [w["part"] for w in a], "station": float(np.mean([w["station"] for w in a])),
                  "load": float(sum(w["load"] for w in a)), "mass": float(sum(w["load"] for w in a) / norm)}
                 for a in axles]
    groups = {}
    if len(axle_rows) == 5:
        for name, members in (("M1", (0,)), ("M2+M3", (1, 2)), ("M4+M5", (3, 4))):
            load = sum(axle_rows[i]["load"] for i in members)
            groups[name] = {"load": load, "mass": load / norm}
    total = sum(r["load"] for r in rows)
    weight = supported_weight(settle)
    return {"wheels": rows, "axles": axle_rows, "groups": groups, "total": total,
            "of_weight": total / weight if weight > 0 else 0.0, "direction": axis.tolist()}


STATICS_FILE = "vehicle.json"  # build-trailer's, beside its main file: masses and static axle loads in kg
# kg in one mass unit of the unit systems whose mass unit is certain
# (t-mm-s, kg-m-s); unit_system()'s names.
_KG_PER_MASS_UNIT = {"mm, s": 1000.0, "m, s (or mm, ms)": 1.0}


def against_statics(groups: dict, statics: Path, units: str) -> dict | None:
    """The axle groups beside build-trailer's rigid-body statics
    (vehicle.json "axle_loads_kg"): kg each and the difference; None
    without the file, or with no M1, M2+M3, M4+M5 to compare."""
    if not groups or not statics.is_file():
        return None
    loads = load_json(statics, what="build-trailer summary").get("axle_loads_kg", {})
    kg = _KG_PER_MASS_UNIT.get(units)
    if kg is None:
        return {"file": statics.name, "groups": {}, "note": f"not compared: the deck's mass unit in {units} is not known"}
    rows = {}
    for name, g in groups.items():
        if name in loads and loads[name] > 0:
            settled = g["mass"] * kg
            rows[name] = {"settled_kg": settled, "statics_kg": float(loads[name]),
                          "difference": settled / float(loads[name]) - 1.0}
    return {"file": statics.name, "groups": rows}


def spring_loads(settle: RunResult) -> list[dict]:
    """Per discrete-spring part: how many springs, their mean settled force
    (tension positive) and deflection; and its spring sets, the springs
    between the same two nodes in this and other parts summed (an air
    spring's Maxwell and quasi-static branches are one bag)."""
    springs = list(settle.settled.get("springs", ()))
    if not springs:
        return []
    titles = {int(p["id"]): p.get("title", "") for p in settle.parts}
    by_pair: dict[tuple, float] = {}
    for k in springs:
        pair = tuple(sorted(int(n) for n in k["nodes"]))
        by_pair[pair] = by_pair.get(pair, 0.0) + float(k["force"])
    out = []
    for pid in sorted({int(k["part_id"]) for k in springs}):
        mine = [k for k in springs if int(k["part_id"]) == pid]
        sets = sorted({tuple(sorted(int(n) for n in k["nodes"])) for k in mine})
        set_forces = [by_pair[p] for p in sets]
        out.append({"part": pid, "title": titles.get(pid, ""), "springs": len(mine),
                    "mean_force": float(np.mean([k["force"] for k in mine])),
                    "mean_deflection": float(np.mean([k["deflection"] for k in mine])),
                    "set_forces": set_forces})
    return out


def at_rest_checks(settle: RunResult, check: RunResult, speed_limit: float, check_time: float) -> tuple[list[Check], list[dict]]:
    """Step 8 of gravity-init: the GravInit deck run under gravity alone."""
    where = (f"node {check.peak_node_id}" + (f" (part {check.peak_node_part})" if check.peak_node_part else "")
             + f" at t = {check.peak_node_time:.4g}") if check.peak_node_id else "no node moved"
    checks = [Check("largest nodal speed", check.peak_node_speed <= speed_limit, check.peak_node_speed, speed_limit,
                    f"the fastest node of any cycle of the check run: {where}")]
    work = abs(settle.settle_external_work)
    peak_ke = float(np.max(check.energies.kinetic)) if len(check.energies) else math.inf
    checks.append(Check("kinetic energy / settling work", work > 0 and peak_ke <= KINETIC_FRACTION * work,
                        peak_ke / work if work > 0 else math.inf, KINETIC_FRACTION,
                        f"peak kinetic energy {peak_ke:.6g} of the check run; the loads did {work:.6g} while settling"))
    start = {int(n): xyz for n, xyz in zip(settle.final_node_id, settle.final_xyz)}
    moved = 0.0
    for n, xyz in zip(check.final_node_id, check.final_xyz):
        if int(n) in start:
            moved = max(moved, float(np.linalg.norm(xyz - start[int(n)])))
    drift_limit = speed_limit * check_time
    checks.append(Check("drift", moved <= drift_limit, moved, drift_limit,
                        "largest nodal displacement over the check run; the limit is the speed limit over its length"))
    weight = settle.total_mass * float(np.linalg.norm(settle.body_acceleration))
    supports = _supports(check)
    judged = [s for s in supports if s["first_load"] > SUPPORT_LOAD_FLOOR * weight]
    for s in judged:
        change = abs(s["load"] - s["first_load"]) / s["first_load"]
        checks.append(Check(f"{s['kind']} {s['id']} load change", change <= SUPPORT_LOAD_CHANGE, change,
                            SUPPORT_LOAD_CHANGE, f"{s['first_load']:.6g} at the start, {s['load']:.6g} at the end"))
    return checks, supports


def settle_warnings(settle: RunResult) -> list[str]:
    """What may keep a settle from its static state, one sentence each."""
    viscous = [int(p["id"]) for p in settle.parts if p.get("viscous_hourglass")]
    if not viscous:
        return []
    shown = ", ".join(str(i) for i in viscous[:10]) + (f" and {len(viscous) - 10} more" if len(viscous) > 10 else "")
    return [f"{'part' if len(viscous) == 1 else 'parts'} {shown}: viscous hourglass control (IHQ 1-3) does not resist a sustained load, so their hourglass "
            "modes creep while settling. On the cantilever test a settle damped at 0.05 of critical crept past its "
            "static sag and did not converge; near critical it was still creeping 6.9 % past it after 3 s. The "
            "stiffness forms (IHQ 4-6) hold; kinetic damping (--method kinetic) settled it within 0.3 %."]


HOLDS = ("driving", "road", "none")


def gravity_init(main, out_dir, method: str = "dr", threads: int = 0, *, ramp_cycles: int = DEFAULT_RAMP_CYCLES,
                 check_time: float | None = None, speed_limit: float | None = None, step_factor: float = 1.0,
                 max_cycles: int = 2_000_000, damping: float = DEFAULT_DAMPING, finish_cycles: int = 20_000,
                 hold: str = "driving",
                 progress: Callable[[dict], object] | None = None) -> GravityInitResult:
    """Settle `main`, write the restart deck into out_dir (all or nothing) and
    check it. step_factor > 1 settles with mass scaled to that many times
    the first stable step (the static state does not depend on mass; the
    GravInit deck keeps the deck's own masses), then finishes at the deck's
    own masses and step for at most finish_cycles cycles, so that joints and
    SOFT 1 contacts carry their loads at the restart's stiffness. hold is
    the inertia relief that keeps a vehicle on free wheels from rolling
    while it settles: 'driving' along the deck's initial velocity (the way
    it rolls; the whole road plane without one), 'road' the whole plane
    normal to gravity, 'none'. check_time and speed_limit are in deck units (default 50 ms and
    5 mm/s in the units the deck's gravity shows); damping is the damped
    settle's fraction of critical damping (method "damped" only); a deck whose gravity is not
    in a known unit system needs both. Raises DeckError for keywords the
    solver cannot run, ValueError for a deck it cannot gravity-initialise.
    progress(dict) is called as in rigkit.solver.run, for the settle and then
    for the check run (its reset(), when it has one, between the two)."""
    import rigkit
    from rigkit.solver.running import run

    if method not in METHODS:
        raise ValueError(f"method must be one of {', '.join(METHODS)}, not {method!r}")
    if not damping > 0:
        raise ValueError(f"damping must be a positive fraction of critical, not {damping!r}")
    if hold not in HOLDS:
        raise ValueError(f"hold must be one of {', '.join(HOLDS)}, not {hold!r}")
    if finish_cycles < 0:
        raise ValueError(f"finish_cycles must not be negative, not {finish_cycles!r}")
    main = Path(main)
    out_dir = Path(out_dir)
    deck = rigkit.Deck.load(str(main))
    names = restart_files.relative_names(deck, main.parent)
    # The settle starts at rest: the deck's initial velocities (driving
    # speed, wheel spin) would be the relaxation's peak kinetic energy, and
    # its convergence measure would pass as soon as they were damped out.
    # They stay in the GravInit deck.
    settle = run(deck, settle="deck" if method == "dr" else method, threads=threads, settle_only=True,
                 settle_ramp=-float(ramp_cycles), capture_state=True, progress=progress, initial_velocities=False,
                 settle_step_factor=float(step_factor) if step_factor > 1 else 0.0, settle_cycle_limit=max_cycles,
                 damped_settle_fraction=float(damping), settle_force_tolerance=FORCE_TOLERANCE,
                 settle_finish_cycles=int(finish_cycles), settle_relief=hold)
    settle.deck = str(main)
    if settle.status != "completed":
        raise RuntimeError(f"the settle {settle.status}: {settle.stop_reason}")
    if settle.relaxation_cycles == 0:
        raise ValueError(f"{main}: nothing settled: the deck has no body load (*LOAD_BODY_*) and no deformable part")
    gravity = float(np.linalg.norm(settle.body_acceleration))
    units = unit_system(gravity)
    if units is None and (check_time is None or speed_limit is None):
        raise ValueError(f"{main}: gravity {gravity:.6g} is in no unit system gravity-init knows "
                         "(ton-mm-s, kg-m-s, kg-mm-ms, in-s, ft-s): give check_time and speed_limit in deck units")
    units_name = units[0] if units else "deck units as given"
    if speed_limit is None:
        speed_limit = SPEED_LIMIT_MM_S * units[1]
    if check_time is None:
        check_time = DEFAULT_CHECK_TIME_S * units[2]

    settled = settle.settled
    edited = deck.copy()
    not_kept = list(settled.get("not_kept", ()))
    not_kept += [f"not written: {why}" for why in edited.write_fields(list(settled.get("edits", ())))]
    main_name = names[0]
    gravinit = restart_files.gravinit_name(main_name)
    with Staging(out_dir) as stage:
        moved_total: dict[str, int] = {}
        copied_main = b""
        for index, name in enumerate(names):
            data, moved = restart_files.disable_behind_end(edited.render(index))
            for k, v in moved.items():
                moved_total[k] = moved_total.get(k, 0) + v
            stage.path(name).write_bytes(data)
            if index == 0:
                copied_main = data
        stage.write_text("nodesin.k", nodesin_text(
            settle, f"settled coordinates after {settle.relaxation_cycles} settle cycles "
                    f"({'converged' if settle.relaxation_converged else 'NOT converged'})"))
        stage.write_text("dynain.k", restart_files.dynain_text(settled, str(main), settle.relaxation_time))
        stage.path(gravinit).write_bytes(restart_files.gravinit_main_text(copied_main))
        check, checks, supports, problems = None, [], [], []
        if hasattr(progress, "reset"):  # a display that times the run starts again for the check run
            progress.reset()
        try:
            check = run(str(stage.dir / gravinit), end_time=check_time, threads=threads, settle="deck",
                        initial_velocities=False, progress=progress)
        except rigkit.DeckError as exc:
            problems.append(f"the GravInit deck does not run: {exc}")
        if check is not None:
            if check.status != "completed":
                problems.append(f"the check run {check.status}: {check.stop_reason}")
            else:
                checks, supports = at_rest_checks(settle, check, speed_limit, check_time)
        result = GravityInitResult(settle, check, checks, not_kept, [], str(out_dir), method, units_name, main_name,
                                   gravinit, supports=supports, problems=problems, moved_blocks=moved_total,
                                   warnings=settle_warnings(settle), speed_limit=speed_limit, check_time=check_time,
                                   settled_supports=_supports(settle),
                                   damping=float(damping) if method == "damped" else None, hold=hold)
        _write_report(stage, result)
        result.files = list(stage.files)
    return result


def report_dict(r: GravityInitResult) -> dict:
    s = r.settle
    weight = supported_weight(s)
    wheels = wheel_loads(wheel_rows(s), s)
    if s.deck:
        compared = against_statics(wheels["groups"], Path(s.deck).parent / STATICS_FILE, r.units)
        if compared is not None:
            wheels["statics"] = compared
    return {
        "main": r.main_name, "gravinit": r.gravinit_name, "method": r.method, "units": r.units,
        "passed": r.passed, "converged": r.converged,
        "settle": {"cycles": s.relaxation_cycles, "pseudo_time": s.relaxation_time, "wall_seconds": s.wall_seconds,
                   "ramped": s.settle_ramped, "damping": r.damping, "external_work": s.settle_external_work,
                   "hold": r.hold, "relief_force": list(s.settle_relief_force),
                   "relief_withheld": s.settle_relief_withheld,
                   "body_acceleration": list(s.body_acceleration), "mass": s.total_mass, "free_mass": s.free_mass, "weight": weight,
                   "relaxation": {k: np.asarray(v).tolist() for k, v in s.relaxation.items()},
                   "approximations": s.approximations},
        "written": {"elements_with_stress": int(len(s.settled.get("element_id", ()))),
                    "field_edits": [e["why"] for e in s.settled.get("edits", ())],
                    "blocks_behind_end": r.moved_blocks},
        "airbags": list(s.settled.get("airbags", ())),
        "settled_supports": r.settled_supports,
        "settled_support_total": _support_total(r.settled_supports, s),
        "wheel_loads": wheels,
        "springs": spring_loads(s),
        "leaf_springs": leaf_spring_loads(s, r.units),
        "not_kept": r.not_kept,
        "warnings": r.warnings,
        "check": None if r.check is None else {
            "end_time": r.check.end_time, "cycles": r.check.cycles, "wall_seconds": r.check.wall_seconds,
            "speed_limit": r.speed_limit, "check_time": r.check_time,
            "checks": [c.as_dict() for c in r.checks], "supports": r.supports,
            "approximations": r.check.approximations},
        "problems": r.problems,
        "report_notes": r.report_notes,
        "files": r.files,
    }


def _where_the_motion_is(settle: RunResult) -> list[str]:
    """The last convergence check: its measure, and the part that held most of the kinetic energy."""
    rel = settle.relaxation
    if not len(rel.get("cycle", ())):
        return []
    line = f"last check: cycle {int(rel['cycle'][-1])}, measure {float(rel['ratio'][-1]):.3g} of its peak"
    if len(rel.get("leading_part", ())) and int(rel["leading_part"][-1]) != 0:
        part = int(rel["leading_part"][-1])
        title = next((p.get("title", "") for p in settle.parts if int(p["id"]) == part), "")
        line += (f"; part {part}{_titled(title)} held {float(rel['leading_share'][-1]):.0%} of the "
                 "kinetic energy")
    return [line]


def _titled(title: str | None) -> str:
    return f" ({title})" if title else ""


def _wheel_lines(w: dict, weight: float) -> list[str]:
    if not w["wheels"]:
        return []
    lines = ["", f"wheel loads at the end of the settle (the tire/tyre/wheel parts touching penalty contacts; "
                 f"{len(w['axles'])} axle(s), front first):"]
    for k, axle in enumerate(w["axles"], 1):
        lines.append(f"  axle {k} at {axle['station']:.6g}: {axle['load']:.6g} ({axle['mass']:.6g} in mass units), "
                     f"parts {', '.join(str(i) for i in axle['wheels'])}")
    statics = w.get("statics", {})
    for name, g in w["groups"].items():
        line = f"  {name}: {g['load']:.6g} ({g['mass']:.6g} in mass units, {g['load'] / weight:.4f} of the weight)"
        if name in statics.get("groups", {}):
            c = statics["groups"][name]
            line += (f"; {c['settled_kg']:,.0f} kg against {c['statics_kg']:,.0f} kg by build-trailer's statics "
                     f"({c['difference']:+.1%})")
        lines.append(line)
    if statics.get("note"):
        lines.append(f"  {statics['file']}: {statics['note']}")
    lines.append(f"  all wheels: {w['total']:.6g} = {w['of_weight']:.4f} of the weight")
    return lines


def _spring_lines(parts: list[dict]) -> list[str]:
    if not parts:
        return []
    lines = ["", "discrete springs at the end of the settle (force: tension positive; a set is the springs "
                 "between the same two nodes, all parts summed):"]
    for p in parts:
        sets = np.asarray(p["set_forces"])
        lines.append(f"  part {p['part']}{_titled(p['title'])}: {p['springs']} spring(s), mean force "
                     f"{p['mean_force']:.6g}, mean deflection {p['mean_deflection']:.6g}; {len(sets)} set(s), "
                     f"load {sets.min():.6g} to {sets.max():.6g}")
    return lines


def report_text(r: GravityInitResult, d: dict | None = None) -> str:
    """settle.txt; d is report_dict(r) when the caller has it already."""
    d = d if d is not None else report_dict(r)
    s = d["settle"]
    verdict = "PASS: the GravInit deck starts at rest by every check below" if r.passed else \
        "FAIL: " + ("the settle did not converge; " if not r.converged else "") + \
        ("a check failed or could not run" if (r.problems or not all(c.passed for c in r.checks)) else "")
    lines = [f"rigkit gravity-init {r.main_name} -> {r.gravinit_name}", verdict, "",
             f"settle ({r.method}{'' if r.damping is None else f', {r.damping:g} of critical damping'}): {s['cycles']} cycles, pseudo-time {s['pseudo_time']:.6g}, "
             f"{'converged' if r.converged else 'NOT converged'}, {s['wall_seconds']:.1f} s wall",
             f"mass {s['mass']:.6g}, of it free to move {s['free_mass'] if s['free_mass'] is not None else s['mass']:.6g} "
             f"(weight {s['weight']:.6g}; units: {r.units}); work of the loads {s['external_work']:.6g}"]
    if r.hold != "none" and s["relief_withheld"]:
        lines.append(f"inertia relief ({r.hold}): not applied, since the model is held where it is: {s['relief_withheld']}")
    elif r.hold != "none":
        held = float(np.linalg.norm(s["relief_force"]))
        lines.append(f"inertia relief ({r.hold}): at the end it held {held:.4g} along the road"
                     + (f" ({held / s['weight']:.3g} of the weight)" if s["weight"] else "")
                     + ", a net force of the model that the restart deck does not have")
    lines += _where_the_motion_is(r.settle)
    if r.check is not None:
        lines += ["", f"at-rest check: the GravInit deck for {r.check.end_time:.6g} under gravity, initial velocities "
                      f"left out ({r.check.cycles} cycles)"]
        for c in r.checks:
            lines.append(f"  [{'ok' if c.passed else 'FAIL'}] {c.name}: {c.measured:.4g} (limit {c.limit:.4g})  {c.detail}")
    for p in r.problems:
        lines.append(f"  [FAIL] {p}")
    if r.settled_supports:
        total = _support_total(r.settled_supports, r.settle)
        lines += ["", "support loads at the end of the settle (contact interfaces and rigid walls):"]
        lines += [f"  {x['kind']} {x['id']}{_titled(x.get('title'))}: {x['load']:.6g}" for x in r.settled_supports]
        lines.append(f"  along gravity, all together: {total['along_gravity']:.6g} = {total['of_weight']:.4f} of the "
                     "weight (constraints and springs to fixed nodes are not measured; where bodies rest on each other, "
                     "as ballast on a floor, the same weight counts once for each interface it passes)")
    lines += _wheel_lines(d["wheel_loads"], s["weight"]) + _spring_lines(d["springs"])
    lines += leaf_spring_lines(d["leaf_springs"])
    if r.supports:
        lines += ["", "support loads at the end of the check run:"]
        lines += [f"  {x['kind']} {x['id']}: {x['load']:.6g}" for x in r.supports]
    if r.warnings:
        lines += ["", "warnings:"] + [f"  - {w}" for w in r.warnings]
    lines += ["", "not carried into the GravInit deck:"] + [f"  - {n}" for n in r.not_kept or ["nothing"]]
    lines += ["", "approximations of the settle:"] + [f"  - {a}" for a in s["approximations"]]
    lines += [f"note: {n}" for n in r.report_notes]
    return "\n".join(lines) + "\n"


def _write_report(stage, r: GravityInitResult) -> None:
    _plot(stage, r)
    r.files = list(stage.files) + ["settle.txt", "settle.json"]
    d = report_dict(r)
    stage.write_text("settle.txt", report_text(r, d))
    stage.write_text("settle.json", json.dumps(d, indent=2, default=float))


def _plot(stage, r: GravityInitResult) -> None:
    """settle.png: the relaxation measure against cycles (matplotlib, the
    package's `plot` extra; without it the report says the picture is missing)."""
    rel = r.settle.relaxation
    if not len(rel.get("cycle", ())):
        return
    try:
        import matplotlib
    except ImportError:
        r.report_notes.append("settle.png not written: matplotlib is not installed (pip install 'rigkit[plot]')")
        return

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    ax.semilogy(rel["cycle"], np.maximum(rel["ratio"], 1e-30), label="kinetic energy / its peak")
    ax.set_xlabel("cycle")
    ax.set_ylabel("relaxation measure")
    ax.set_title(f"settle of {r.main_name} ({r.method})")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(stage.path("settle.png"), dpi=100)
    plt.close(fig)
