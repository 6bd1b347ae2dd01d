"""A settle that does not converge fails the verification table and `rigkit
run` exits 3; one that converges passes that row.

The deck: a rigid 1-t block on four springs (the C++ settle test's), under
gravity by dynamic relaxation. With DRTERM cut to a few cycles' pseudo-time
the relaxation cannot converge.
"""
from __future__ import annotations

import json
import subprocess
import sys

import rigkit

SETTLE_ROW = "The settling phase (dynamic relaxation or damped settle) converged"


def block_on_springs(drterm: float) -> str:
    corners = [(0, 0), (1, 0), (1, 1), (0, 1)]
    lines = ["*KEYWORD", "*NODE"]
    lines += [f"{i + 1}, {x}, {y}, 0.5" for i, (x, y) in enumerate(corners)]
    lines += [f"{i + 5}, {x}, {y}, 1.5" for i, (x, y) in enumerate(corners)]
    lines += [f"{i + 11}, {x}, {y}, 0.0" for i, (x, y) in enumerate(corners)]
    lines += ["*ELEMENT_SOLID", "1, 1, 1, 2, 3, 4, 5, 6, 7, 8", "*PART", "block", "1, 1, 1",
              "*SECTION_SOLID", "1, 1", "*MAT_RIGID", "1, 1000.0, 1.0e9, 0.0", "1.0, 4, 7", "*ELEMENT_DISCRETE"]
    lines += [f"{i + 1}, 2, {i + 11}, {i + 1}, 0, 1.0" for i in range(4)]
    lines += ["*PART", "springs", "2, 2, 2", "*SECTION_DISCRETE", "2, 0", "0.0, 0.0", "*MAT_SPRING_ELASTIC", "2, 1.0e6",
              "*SET_NODE_LIST", "20", "11, 12, 13, 14", "*BOUNDARY_SPC_SET", "20, 0, 1, 1, 1, 1, 1, 1",
              "*LOAD_BODY_Z", "1, 1.0", "*DEFINE_CURVE", "1, 2", "0.0, 9.81", "100.0, 9.81",
              "*CONTROL_DYNAMIC_RELAXATION", f"100, 1.0e-8, 0.995, {drterm}", "*DATABASE_GLSTAT", "0.001",
              "*CONTROL_TERMINATION", "0.01", "*END"]
    return "\n".join(lines) + "\n"


def run_cli(tmp_path, drterm: float):
    deck = tmp_path / "main.k"
    deck.write_text(block_on_springs(drterm))
    assert not rigkit._rigkit.unsupported_keywords(rigkit.Deck.load(str(deck)))
    out = tmp_path / "out"
    run = subprocess.run([sys.executable, "-m", "rigkit.cli", "run", str(deck), "--out", str(out), "--json",
                          "--no-progress"], capture_output=True, text=True)
    return run, json.loads((out / "run.json").read_text())


def settle_row(report: dict) -> dict:
    rows = [r for r in report["verification"]["rows"] if r["criterion"] == SETTLE_ROW]
    assert len(rows) == 1, report["verification"]["rows"]
    return rows[0]


def test_a_relaxation_that_does_not_converge_fails_the_table_and_exits_3(tmp_path):
    run, report = run_cli(tmp_path, drterm=0.1)  # ~4 cycles of pseudo-time: it cannot converge
    assert run.returncode == 3, run.stdout + run.stderr
    assert settle_row(report)["passed"] is False
    assert report["verification"]["passed"] is False


def test_a_relaxation_that_converges_passes_that_row(tmp_path):
    run, report = run_cli(tmp_path, drterm=1000.0)
    assert settle_row(report)["passed"] is True
    assert run.returncode == 0, run.stdout + run.stderr
