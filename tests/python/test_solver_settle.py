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
import settle_decks

SETTLE_ROW = "The settling phase (dynamic relaxation or damped settle) converged"


def block_on_springs(drterm: float) -> str:
    return settle_decks.block_on_springs(2, ["*CONTROL_DYNAMIC_RELAXATION", f"100, 1.0e-8, 0.995, {drterm}",
                                             "*DATABASE_GLSTAT", "0.001", "*CONTROL_TERMINATION", "0.01"])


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
