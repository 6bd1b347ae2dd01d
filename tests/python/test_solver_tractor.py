"""The coarse reference tractor under gravity (issue 5's acceptance).

The generator (examples/models/build.py) writes the whole vehicle; the test
writes its own tractor-only main deck beside it: the tractor and its 60-psi
air-ride include, and 20control.k's controls, gravity and road
(*RIGIDWALL_PLANAR under every node, so under the tyres) without the
*DATABASE_HISTORY_NODE cards that name trailer nodes. Contacts are skipped
(the tractor's self contact is not implemented yet).

The tractor starts AT REST: the test's copy of 01a_tractor_sleeper.k leaves
out its *INITIAL_VELOCITY_GENERATION cards (23.6 m/s and wheel spin), since
gravity initialisation settles the vehicle before the impact speed is given
(report, Appendix A). Everything else is the generated deck as written:
the ten tyres are *AIRBAG_SIMPLE_PRESSURE_VOLUME bags at 0.69 MPa and the
U-bolts are pre-tensioned by *LOAD_THERMAL_VARIABLE cooling their
*MAT_ELASTIC_PLASTIC_THERMAL shrink beams.

The 50-ms run takes about 17,200 cycles (step 2.9 us): 33-48 s on one
thread here, so it is part of the suite (CI runs it).
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

import rigkit
import rigkit.solver as solver

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))
from models.build import build_model  # noqa: E402


G = 9810.0  # mm/s^2, the generator's gravity curve
END_TIME = 0.05


def without_keywords(text: str, prefixes: tuple[str, ...]) -> str:
    """The deck text without the keyword blocks whose line starts with one of prefixes."""
    out, skipping = [], False
    for line in text.splitlines(keepends=True):
        if line.startswith("*"):
            skipping = line.upper().startswith(prefixes)
        if not skipping:
            out.append(line)
    return "".join(out)


@pytest.fixture(scope="module")
def tractor_deck(tmp_path_factory) -> Path:
    model = tmp_path_factory.mktemp("coarse")
    build_model(model, "coarse")
    run_dir = tmp_path_factory.mktemp("tractor")
    tractor = (model / "01a_tractor_sleeper.k").read_text()
    (run_dir / "tractor_at_rest.k").write_text(without_keywords(tractor, ("*INITIAL_VELOCITY",)))
    control = (model / "20control.k").read_text()
    (run_dir / "control.k").write_text(without_keywords(control, ("*DATABASE_HISTORY_NODE",)))
    main = run_dir / "main.k"
    main.write_text(
        "*KEYWORD\n*TITLE\nrigkit coarse tractor alone, at rest, under gravity on the road\n"
        f"*INCLUDE\n{run_dir / 'tractor_at_rest.k'}\n"
        f"*INCLUDE\n{model / '01c_tractor_airride_60psi.k'}\n"
        f"*INCLUDE\n{run_dir / 'control.k'}\n*END\n")
    return main


def test_the_solver_honours_every_keyword_contact_included(tractor_deck):
    deck = rigkit.Deck.load(str(tractor_deck))
    text = (tractor_deck.parent / "tractor_at_rest.k").read_text()
    assert "*AIRBAG_SIMPLE_PRESSURE_VOLUME" in text and "*LOAD_THERMAL_VARIABLE" in text
    assert rigkit._rigkit.unsupported_keywords(deck, skip_contact=True) == []
    assert rigkit._rigkit.unsupported_keywords(deck, skip_contact=False) == []


def test_the_tractor_runs_50_ms_under_gravity(tractor_deck, tmp_path):
    # One thread: on this two-core machine under load, two OpenMP threads
    # ran the tractor's cycles six times slower than one.
    result = solver.run(str(tractor_deck), out_dir=str(tmp_path / "out"), end_time=END_TIME, threads=1,
                        skip_contact=True)
    assert result.status == "completed", result.stop_reason
    assert result.time_reached == pytest.approx(END_TIME, rel=1e-3)
    assert result.contacts_skipped  # the report says the self contact was not run
    assert any("AIRBAG_SIMPLE_PRESSURE_VOLUME" in a for a in result.approximations)

    # No NaN anywhere in what the run produced.
    e = result.energies
    for name in ("kinetic", "internal", "hourglass", "external_work", "total"):
        assert np.all(np.isfinite(getattr(e, name))), name
    assert np.all(np.isfinite(result.final_xyz))

    # The verification table is formed and written.
    assert result.verification is not None, result.verification_error
    assert result.verification.table()
    assert "run.txt" in result.outputs

    # Energy: everything the model holds came from gravity and the tyres'
    # air (both external work), so total / external work stays within the
    # report's 10 % once there is work to compare with (after 1 ms).
    late = e.time > 1e-3
    ratio = e.total[late] / e.external_work[late]
    assert np.all((ratio > 0.9) & (ratio < 1.1)), (ratio.min(), ratio.max())

    # The road. The tyres' shells start stress-free at the full 0.69 MPa
    # (the deck has no LCIDDR ramp and no dynamic relaxation), so at t = 0
    # the air pushes the treads into the road and the rims up: the wall
    # force starts well above the weight and the tractor is thrown up,
    # then falls back. It does NOT settle onto the weight within 50 ms;
    # that needs the pressure ramped in a settle (see the report). What
    # holds whatever the bounce: a stonewall only pushes (F >= 0); the
    # inflating tyres load the road above the weight at the start; and the
    # road carried part of the weight over the run (mean force > 0).
    weight = result.model_mass * G
    (wall,) = result.rigid_walls
    t, force = np.asarray(wall["time"]), np.asarray(wall["normal_force"])
    assert np.all(np.isfinite(force)) and np.all(force >= 0)
    trapezoid = getattr(np, "trapezoid", None) or np.trapz
    mean = trapezoid(force, t) / t[-1]
    early = t < 1e-3
    print(f"wall force: peak in the first ms {force[early].max() / weight:.3f} W, mean over 50 ms "
          f"{mean / weight:.3f} W, at 50 ms {force[-1] / weight:.3f} W, W = {weight:.1f} N "
          f"(M = {result.model_mass:.4f} t); {result.cycles} cycles in {result.wall_seconds:.0f} s")
    assert force[early].max() > weight
    assert mean > 0
