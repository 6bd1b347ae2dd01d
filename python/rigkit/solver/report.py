"""The run report: run.json for programs, run.txt for people.

The first line of run.txt says whether contacts were skipped, because a
run without its contacts answers a different question than the deck asks
and a reader must not miss that.
"""
from __future__ import annotations

import json

from rigkit.solver.outputs import _finite, shooting_nodes
from rigkit.solver.result import RunResult


def first_line(result: RunResult) -> str:
    if result.options.get("skip_contact"):
        skipped = result.contacts_skipped
        if skipped:
            return (f"CONTACTS SKIPPED: {len(skipped)} contact keyword(s) were not run (--skip-contact); "
                    "results without contact forces.")
        return "CONTACTS SKIPPED: --skip-contact was given; the deck has no contact keyword the run left out."
    return "Contacts: run as the deck defines them."


def report_dict(result: RunResult) -> dict:
    v = result.verification
    e = result.energies
    last = {}
    if len(e):
        last = {name: float(getattr(e, name)[-1]) for name in
                ("kinetic", "internal", "hourglass", "damping", "rigid_wall", "sliding", "external_work", "total",
                 "added_mass")}
    return _finite({
        "format": "rigkit-run", "version": 1,
        "summary": first_line(result),
        "deck": result.deck,
        "status": result.status,
        "stop_reason": result.stop_reason,
        "contacts_skipped": bool(result.options.get("skip_contact")),
        "skipped": result.skipped,
        "options": result.options,
        "end_time": result.end_time,
        "time_reached": result.time_reached,
        "cycles": result.cycles,
        "time_step": {"initial": result.initial_dt, "smallest": result.smallest_dt,
                      "controlling_element": result.controlling_element},
        "dynamic_relaxation": {"settle": result.options.get("settle", "deck"),
                               "converged": result.relaxation_converged,
                               "pseudo_time": result.relaxation_time, "cycles": result.relaxation_cycles},
        "mass": {"total": result.total_mass, "added": result.total_added_mass},
        "shooting_nodes": _shooting_state(result),
        "parts": result.parts,
        "contacts": result.contacts,
        "approximations": result.approximations,
        "diagnostics": result.diagnostics,
        "final_energies": last,
        "verification": v.to_dict() if v is not None else {"passed": None, "error": result.verification_error},
        "outputs": result.outputs,
        "wall_seconds": result.wall_seconds,
    })


def _shooting_state(result: RunResult) -> str:
    """"checked: none", "checked: found" or "not checked" (with why)."""
    found = shooting_nodes(result)
    if found is True:
        return "checked: found"
    if found is False:
        return "checked: none"
    if not result.shooting_nodes_checked:
        return "not checked (no material wave speed: point masses and rigid bodies only)"
    return "not checked (the run did not complete)"


def contact_lines(contacts: list[dict]) -> list[str]:
    """One line per interface: what it is, its size, what it found at the start and did."""
    out = []
    for c in contacts:
        name = f"{c.get('id', 0)} {c.get('title', '')}".strip()
        line = f"{name}: {c.get('keyword', '')} as {c.get('form', '')}, {c.get('slave_nodes', 0)} slave nodes"
        if str(c.get("form", "")).startswith("penalty"):
            line += f", {c.get('master_segments', 0)} master segments"
            if c.get("edges"):
                line += f", {c['edges']} edges ({c.get('beams', 0)} beams) checked edge to edge"
                if c.get("initial_edge_overlaps"):
                    line += f" ({c['initial_edge_overlaps']} pair(s) overlapping at the start, tracked)"
            line += f", {c.get('sorts', 0)} searches, active {c.get('active_cycles', 0)} cycles"
            if c.get("initial_penetrations"):
                line += (f"; {c['initial_penetrations']} initial penetration(s), largest "
                         f"{_g(c.get('largest_initial_penetration', 0.0))} at node "
                         f"{c.get('largest_initial_penetration_node', 0)}, {c.get('nodes_moved', 0)} node(s) moved out")
            line += f"; energy peak {_g(c.get('peak_energy', 0.0))}, lowest {_g(c.get('lowest_energy', 0.0))}"
            if c.get("stuck"):
                line += f"; {c['stuck']} node(s) stuck (tiebreak)"
            if c.get("soft_stiffness_ratio"):
                line += f"; SOFT 1 stiffness up to {_g(c['soft_stiffness_ratio'])} x SOFT 0"
        elif c.get("form") == "force transducer":
            line += f", active {c.get('active_cycles', 0)} cycles (measures the other contacts' force, applies none)"
        else:
            line += f", {c.get('tied', 0)} tied, {c.get('untied', 0)} not tied"
            if c.get("largest_tie_projection"):
                line += f" (largest projection {_g(c['largest_tie_projection'])})"
        out.append(line)
    return out


def report_json(result: RunResult) -> str:
    return json.dumps(report_dict(result), indent=2) + "\n"


def _g(x: float) -> str:
    return f"{x:.6g}"


def report_text(result: RunResult) -> str:
    lines = [first_line(result)]
    lines.append(f"rigkit run of {result.deck or 'a deck'}: {result.status}"
                 + (f" ({result.stop_reason})" if result.stop_reason else ""))
    lines.append(f"  simulated time {_g(result.time_reached)} of {_g(result.end_time)} in {result.cycles} cycles, "
                 f"{result.wall_seconds:.1f} s wall clock")
    lines.append(f"  time step: initial {_g(result.initial_dt)}"
                 + (f" (element {result.controlling_element})" if result.controlling_element else "")
                 + f", smallest {_g(result.smallest_dt)}")
    settle = result.options.get("settle", "deck")
    if result.relaxation_cycles or settle != "none":
        state = "converged" if result.relaxation_converged else "not converged"
        if not result.relaxation_cycles:
            state = "none run"
        lines.append(f"  dynamic relaxation (settle={settle}): {state}, {result.relaxation_cycles} cycles, "
                     f"pseudo-time {_g(result.relaxation_time)}")
    lines.append(f"  mass {_g(result.total_mass)}, added by mass scaling {_g(result.total_added_mass)}")
    lines.append(f"  shooting nodes: {_shooting_state(result)}")
    if result.skipped:
        lines.append("Not run:")
        lines += [f"  {s}" for s in result.skipped]
    lines.append("Approximations:")
    lines += [f"  - {a}" for a in result.approximations] or ["  (none reported)"]
    lines.append("Parts:")
    lines.append(f"  {'id':>10}  {'mass':>12}  {'added mass':>12}  {'elements':>9}  {'eroded':>7}  formulation / title")
    for p in result.parts:
        lines.append(f"  {p.get('id', 0):>10}  {_g(p.get('mass', 0.0)):>12}  {_g(p.get('added_mass', 0.0)):>12}  "
                     f"{p.get('elements', 0):>9}  {p.get('eroded', 0):>7}  {p.get('formulation', '')}"
                     + (f" / {p['title']}" if p.get("title") else ""))
    if result.contacts:
        lines.append("Contacts:")
        lines += [f"  {line}" for line in contact_lines(result.contacts)]
    warnings = [d for d in result.diagnostics if d.get("severity") != "info"]
    if warnings:
        lines.append("Diagnostics:")
        lines += [f"  {d.get('text', d.get('message', ''))}" for d in warnings]
    lines.append("")
    if result.verification is not None:
        lines.append(result.verification.table().rstrip("\n"))
    else:
        lines.append(f"Solution verification table not formed: {result.verification_error}")
    if result.outputs:
        lines.append("")
        lines.append("Files: " + ", ".join(result.outputs))
    return "\n".join(lines) + "\n"
