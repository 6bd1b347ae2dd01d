"""The files of a run's output folder, each made by one function from a RunResult.

    energy.csv / energy.json      global energies, rigkit history layout (rigkit.vv reads both)
    histories/node_<id>.csv       x y z vx vy vz ax ay az of a recorded node
    histories/accelerometer_<id>.csv  ax ay az in the accelerometer's rotating frame
    histories/rigidwall_<id>.csv  normal force and fx fy fz on a planar rigid wall
    nodesin.k                     *NODE with the final (deformed) coordinates

Values are in deck units (rigkit never assumes a unit system), so the
columns carry no unit; numbers are written with 17 significant digits so
they read back exactly.
"""
from __future__ import annotations

import json
from collections import Counter

import numpy as np

from rigkit.solver.accelerometer import AccelerometerError, local_history
from rigkit.solver.result import ENERGY_CHANNELS, NODE_COLUMNS, RunResult

# A part counts as moving (NCHRP table: "moving parts have < 5 % of mass
# added") when its peak kinetic energy reaches this fraction of the model's.
# An approximation of the report's notion of "the parts that move".
MOVING_PART_KE_FRACTION = 0.01


def _number(v: float) -> str:
    return "%.17g" % v


def history_csv(time: np.ndarray, channels: dict[str, np.ndarray], meta: dict[str, object]) -> str:
    """A rigkit history CSV: '# rigkit-history 1', '# key: value' lines, header, rows."""
    lines = ["# rigkit-history 1"]
    lines += [f"# {k}: {v}" for k, v in meta.items()]
    names = list(channels)
    lines.append(", ".join(["time"] + names))
    columns = [np.asarray(time, dtype=float)] + [np.asarray(channels[n], dtype=float) for n in names]
    for row in zip(*columns):
        lines.append(", ".join(_number(v) for v in row))
    return "\n".join(lines) + "\n"


def history_json(time: np.ndarray, channels: dict[str, np.ndarray], meta: dict, time_unit: str = "") -> str:
    doc = {"format": "rigkit-history", "version": 1,
           "time": {"unit": time_unit, "values": [float(v) for v in time]},
           "channels": {n: {"unit": "", "values": [float(v) for v in c]} for n, c in channels.items()},
           "meta": meta}
    return json.dumps(_finite(doc), separators=(",", ":")) + "\n"  # compact: long runs have many samples


def _finite(value):
    """JSON has no NaN or infinity: they become null."""
    if isinstance(value, dict):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite(v) for v in value]
    if isinstance(value, (float, np.floating)):
        return float(value) if np.isfinite(value) else None
    if isinstance(value, np.integer):
        return int(value)
    return value


def energy_channels(result: RunResult) -> dict[str, np.ndarray]:
    e = result.energies
    channels = {name: getattr(e, attr) for name, attr in ENERGY_CHANNELS.items()}
    # glstat's energy ratio: total / (initial total + external work); only
    # where that denominator is not zero (a model starting at rest under
    # gravity has none at t = 0), so the channel is left out otherwise.
    denominator = e.total[0] + e.external_work if len(e) else np.zeros(0)
    if len(e) and np.all(denominator != 0):
        channels["energy_ratio"] = e.total / denominator
    return channels


def moving_parts(result: RunResult) -> set[int]:
    e = result.energies
    if not len(e) or e.part_kinetic.size == 0:
        return set()
    peak = e.part_kinetic.max(axis=0)
    model_peak = e.kinetic.max()
    if model_peak <= 0:
        return set()
    return {int(pid) for pid, p in zip(result.part_ids, peak) if p >= MOVING_PART_KE_FRACTION * model_peak}


def energy_meta(result: RunResult) -> dict:
    """What rigkit.vv.verify_solution reads from a history's meta (see rigkit.vv.verification)."""
    e = result.energies
    moving = moving_parts(result)
    index = {int(pid): i for i, pid in enumerate(result.part_ids)}
    parts = {}
    for p in result.parts:
        entry = {"name": p.get("title", ""), "mass": p.get("mass", 0.0), "added_mass": p.get("added_mass", 0.0),
                 "moving": int(p["id"]) in moving}
        i = index.get(int(p["id"]))
        if i is not None and len(e) and e.part_internal.shape[1] > i:
            entry["internal_energy"] = float(e.part_internal[-1, i])
            entry["hourglass_energy"] = float(e.part_hourglass[-1, i])
        parts[str(p["id"])] = entry
    meta = {"run": result.deck, "status": result.status, "initial_mass": result.total_mass, "parts": parts}
    if result.contacts:
        meta["contacts"] = {name: {"name": c.get("title", "") or c.get("keyword", ""),
                                   "peak_energy": c.get("peak_energy", 0.0), "lowest_energy": c.get("lowest_energy", 0.0)}
                            for name, c in zip(contact_names(result.contacts), result.contacts)}
    negative = negative_volumes(result)
    if negative is not None:
        meta["negative_volumes"] = negative
    shooting = shooting_nodes(result)
    if shooting is not None:
        meta["shooting_nodes"] = shooting
    if result.relaxation_cycles:
        meta["settle"] = {"converged": bool(result.relaxation_converged), "cycles": int(result.relaxation_cycles),
                          "pseudo_time": float(result.relaxation_time)}
    return meta


def _diagnostic_says(result: RunResult, *words: str) -> bool:
    texts = [result.stop_reason] + [f"{d.get('code', '')} {d.get('message', '')}" for d in result.diagnostics]
    return any(all(w in t.lower().replace("-", " ") for w in words) for t in texts)


def negative_volumes(result: RunResult) -> bool | None:
    """True when the solver reported a negative volume; False for a run that
    completed without one (the solver stops on, or diagnoses, a negative
    volume); None (not assessed) for a run that did not complete."""
    if _diagnostic_says(result, "negative", "volume"):
        return True
    return False if result.completed else None


def shooting_nodes(result: RunResult) -> bool | None:
    """True when the solver reported a shooting node; False when it checked
    every cycle of a completed run and found none; otherwise None (not
    assessed: no material wave speed to check against, or the run stopped)."""
    if _diagnostic_says(result, "shooting", "node"):
        return True
    return False if result.shooting_nodes_checked and result.completed else None


def write_energy(stage, result: RunResult) -> None:
    channels = energy_channels(result)
    meta = energy_meta(result)
    csv_meta = {"run": result.deck, "status": result.status, "initial_mass": _number(result.total_mass)}
    stage.write_text("energy.csv", history_csv(result.energies.time, channels, csv_meta))
    stage.write_text("energy.json", history_json(result.energies.time, channels, meta))


def write_node_histories(stage, result: RunResult) -> None:
    for nid, h in sorted(result.nodes.items()):
        stage.write_text(f"histories/node_{nid}.csv",
                         history_csv(h["time"], {c: h[c] for c in NODE_COLUMNS}, {"node": nid}))


def write_accelerometers(stage, result: RunResult) -> list[str]:
    """Returns the problems (an accelerometer whose nodes were not recorded, ...)."""
    problems = []
    for acc in result.accelerometers:
        try:
            local = local_history(acc, result.nodes)
        except AccelerometerError as exc:
            problems.append(str(exc))
            continue
        n1, n2, n3 = acc["nodes"]
        stage.write_text(f"histories/accelerometer_{acc['id']}.csv",
                         history_csv(local["time"], {k: local[k] for k in ("ax", "ay", "az")},
                                     {"accelerometer": acc["id"], "nodes": f"{n1} {n2} {n3}",
                                      "frame": "local x N1->N2, xy plane through N3 (rotating)"}))
    return problems


def write_rigid_walls(stage, result: RunResult) -> None:
    for w in result.rigid_walls:
        stage.write_text(f"histories/rigidwall_{w['id']}.csv",
                         history_csv(w["time"], {k: w[k] for k in ("normal_force", "fx", "fy", "fz")},
                                     {"rigidwall": w["id"]}))


def contact_names(contacts: list[dict]) -> list[str]:
    """Each interface's name in files and meta: its ID, and for the second and
    later contacts that share an ID, "<id>-2", "<id>-3", ... in deck order."""
    seen: Counter = Counter()
    names = []
    for c in contacts:
        cid = int(c["id"])
        seen[cid] += 1
        names.append(str(cid) if seen[cid] == 1 else f"{cid}-{seen[cid]}")
    return names


def write_contact_forces(stage, result: RunResult) -> list[str]:
    """histories/contact_<id>.csv: the force on the interface's slave side and
    the interface's energy (layout: docs/contact.md). A contact ID the deck
    gives to more than one contact gets contact_<id>-2.csv, -3, ... for the
    second and later ones (in deck order), so that none is lost; returns a
    warning per such ID."""
    uses = Counter(int(h["id"]) for h in result.contact_forces)
    names = contact_names(result.contact_forces)
    for index, h in enumerate(result.contact_forces):
        c = result.contacts[index] if index < len(result.contacts) else {}
        cid = int(h["id"])
        name = f"contact_{names[index]}"
        meta = {"contact": cid, "keyword": c.get("keyword", ""), "title": c.get("title", ""), "form": c.get("form", "")}
        stage.write_text(f"histories/{name}.csv",
                         history_csv(h["time"], {k: h[k] for k in ("fx", "fy", "fz", "energy", "impulse_x", "impulse_y",
                                                                   "impulse_z") if k in h and len(h[k]) == len(h["time"])}, meta))
    return [f"contact ID {cid} is given to {n} contacts: their histories are contact_{cid}.csv, "
            + ", ".join(f"contact_{cid}-{k}.csv" for k in range(2, n + 1)) for cid, n in sorted(uses.items()) if n > 1]


# The widest coordinate *NODE can hold is a 20-column long-format field;
# rigkit.keyword_text fits every value whose shortest decimal form (repr)
# has at most 20 characters (measured on random values of all magnitudes).
_NODE_FIELD_CHARS = 20


def fit_long_field(v: float) -> float:
    """v itself when its shortest decimal form fits a long-format field, else v
    rounded to the most significant digits that fit (13 or more for any double)."""
    if len(repr(v)) <= _NODE_FIELD_CHARS:
        return v
    for digits in range(16, 0, -1):
        c = float(f"{v:.{digits}g}")
        if len(repr(c)) <= _NODE_FIELD_CHARS:
            return c
    return v


def nodesin_text(result: RunResult, when: str | None = None) -> str:
    """*NODE cards with the final coordinates, laid out by the schema (rigkit.keyword_text).

    Coordinates whose exact decimal form does not fit the 20-column field
    (e.g. -1.2345678901234567e-05) are rounded to fit; the header says how many."""
    from rigkit import keyword_text

    xyz = [[float(v) for v in row] for row in result.final_xyz]
    fitted = [[fit_long_field(v) for v in row] for row in xyz]
    rounded = sum(a != b for r0, r1 in zip(xyz, fitted) for a, b in zip(r0, r1))
    cards = [("node", {"nid": int(nid), "x": x, "y": y, "z": z, "tc": int(tc), "rc": int(rc)})
             for nid, (x, y, z), tc, rc in zip(result.final_node_id, fitted, result.final_tc, result.final_rc)]
    body = keyword_text("NODE", cards) if cards else "*NODE\n"
    when = when or f"final coordinates at t = {result.time_reached:.6g} ({result.status})"
    head = f"$ nodesin.k from rigkit run of {result.deck or 'a deck'}: {when}; replaces the deck's *NODE cards\n"
    if rounded:
        head += f"$ {rounded} coordinate(s) rounded to fit a 20-column field (13 or more significant digits)\n"
    return head + "*KEYWORD\n" + body + ("" if body.endswith("\n") else "\n") + "*END\n"


def write_nodesin(stage, result: RunResult) -> None:
    stage.write_text("nodesin.k", nodesin_text(result))
