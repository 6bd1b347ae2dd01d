"""rigkit gravity-init: settle, restart files, and the at-rest check.

Decks are built here in SI units (kg, m, s) so that each result has a
closed form:
- a rigid 1 m cube of 1000 kg on four springs of 1e6 N/m sags
  m g / (4 k) = 2.4525 mm;
- a steel strip clamped at one end (L = 1 m, b = 0.2 m, t = 10 mm) sags at
  its tip by q L^4 / (8 E I) = 5.5006 mm under its own weight
  (Euler-Bernoulli; the shell with nu = 0.3 is a little stiffer across its
  width, so the tolerance is 1 %).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import rigkit
import rigkit.solver
import settle_decks
from rigkit.solver import restart_files
from rigkit.solver.gravity_init import gravity_init, report_dict

pytestmark = pytest.mark.skipif(not rigkit.solver.available(), reason="this build has no solver")

G = settle_decks.GRAVITY
SAG_BLOCK = settle_decks.BLOCK_SAG
E, RHO, L, B, T = 2.1e11, 7850.0, 1.0, 0.2, 0.01
SAG_TIP = RHO * G * T * B * L**4 / (8 * E * B * T**3 / 12)
GRAVITY = "\n".join(settle_decks.gravity_cards(0)) + "\n"  # SIDR 0: gravity-init ramps it in


def block_on_springs(dr: str = "*CONTROL_DYNAMIC_RELAXATION\n100, 1.0e-8, 0.995") -> str:
    return settle_decks.block_on_springs(0, dr.split("\n") + ["*CONTROL_TERMINATION", "0.05"])


def cantilever(nx: int = 10, ny: int = 2) -> str:
    def nid(i, j):
        return 1 + i + j * (nx + 1)
    d = "*KEYWORD\n*NODE\n"
    d += "".join(f"{nid(i, j)}, {L * i / nx}, {B * j / ny}, 0.0\n" for j in range(ny + 1) for i in range(nx + 1))
    d += "*ELEMENT_SHELL\n"
    d += "".join(f"{1 + i + j * nx}, 1, {nid(i, j)}, {nid(i + 1, j)}, {nid(i + 1, j + 1)}, {nid(i, j + 1)}\n"
                 for j in range(ny) for i in range(nx))
    d += f"*PART\nstrip\n1, 1, 1\n*SECTION_SHELL\n1, 2, 0.833, 3\n{T}, {T}, {T}, {T}\n"
    d += f"*MAT_ELASTIC\n1, {RHO}, {E}, 0.3\n"
    d += "*SET_NODE_LIST\n20\n" + ", ".join(str(nid(0, j)) for j in range(ny + 1)) + "\n"
    d += "*BOUNDARY_SPC_SET\n20, 0, 1, 1, 1, 1, 1, 1\n"
    return d + GRAVITY + "*CONTROL_DYNAMIC_RELAXATION\n250, 1.0e-6, 0.995\n*CONTROL_TERMINATION\n0.05\n*END\n"


TIP = 11  # node at x = L, y = 0


def z_of(result, node: int) -> float:
    return float(result.final_xyz[list(result.final_node_id).index(node), 2])


@pytest.fixture(scope="module")
def block(tmp_path_factory):
    return settle_decks.gravity_initialised(tmp_path_factory, "block", block_on_springs(), check_time=0.2)


@pytest.fixture(scope="module")
def strip(tmp_path_factory):
    return settle_decks.gravity_initialised(tmp_path_factory, "strip", cantilever())


def test_block_settles_at_its_static_sag(block):
    # m g / (4 k); tolerance 0.5 % (the issue's).
    assert block.converged
    sag = 0.5 - np.mean([z_of(block.settle, n) for n in (1, 2, 3, 4)])
    assert sag == pytest.approx(SAG_BLOCK, rel=0.005)
    assert block.settle.settle_ramped  # SIDR 0 gravity was ramped in, and the report says so
    assert any("ramped in" in a for a in block.settle.approximations)


def test_the_settle_starts_at_rest_and_the_gravinit_deck_keeps_the_initial_velocities(tmp_path):
    # A block thrown down at 10 m/s under sudden gravity (a one-cycle ramp).
    # Settled with that speed, the relaxation's peak would be the throw's
    # 50 kJ, and DRTOL 1e-6 would pass at 0.05 J: a swing of 6 % of the sag
    # (0.5 k_total a^2 = 0.05 J). Settled at rest the peak is the swing's
    # 12 J and the block ends within 0.5 % of the sag; the GravInit deck
    # still has the throw.
    throw = ["*SET_NODE_LIST", "30", "1, 2, 3, 4, 5, 6, 7, 8", "*INITIAL_VELOCITY", "30", "0.0, 0.0, -10.0"]
    (tmp_path / "main.k").write_text(block_on_springs("\n".join(
        ["*CONTROL_DYNAMIC_RELAXATION", "100, 1.0e-6, 0.995"] + throw)))
    g = gravity_init(tmp_path / "main.k", tmp_path / "out", ramp_cycles=1)
    assert g.converged
    sag = 0.5 - np.mean([z_of(g.settle, n) for n in (1, 2, 3, 4)])
    assert sag == pytest.approx(SAG_BLOCK, rel=0.005)
    assert "*INITIAL_VELOCITY" in (tmp_path / "out" / g.gravinit_name).read_text()


def largest_swing(main: Path, settle, nodes, end_time: float) -> float:
    """The largest z excursion of `nodes` from their settled place over a run of `main`, sampled every cycle."""
    r = rigkit.solver.run(str(main), end_time=end_time, history_nodes=nodes, history_interval=1e-9)
    return max(float(np.abs(r.nodes[n]["z"] - z_of(settle, n)).max()) for n in nodes)


def test_block_gravinit_deck_stays_at_its_sag(block):
    # 0.2 s of the GravInit deck moves less than 0.1 % of the sag (the issue's).
    assert block.passed, [c.as_dict() for c in block.checks]
    main = Path(block.out_dir) / block.gravinit_name
    assert largest_swing(main, block.settle, [1, 2, 3, 4], 0.2) < 1e-3 * SAG_BLOCK
    assert main.read_text().count(",,-0.0024525") == 4  # OFFSET = the settled deflection of each spring


def test_block_with_unloaded_springs_falls(block, tmp_path):
    # The same GravInit deck with the OFFSETs taken out (springs unloaded at
    # the settled length, as a plain restart from nodesin.k leaves them):
    # the block swings down by twice its sag, far past the 0.1 % above.
    import re
    import shutil

    out = tmp_path / "unloaded"
    shutil.copytree(Path(block.out_dir), out)
    main = out / block.gravinit_name
    main.write_text(re.sub(r",,-0\.0024525\d*", ",,0.0", main.read_text()))
    assert largest_swing(main, block.settle, [1, 2, 3, 4], 0.2) > SAG_BLOCK


def test_strip_sags_as_a_cantilever(strip):
    assert strip.converged
    assert -z_of(strip.settle, TIP) == pytest.approx(SAG_TIP, rel=0.01)


def test_strip_gravinit_deck_starts_in_balance(strip):
    # First cycles: internal forces balance gravity, so no node accelerates
    # by more than 1 % of g (the 1 %); over the 50-ms check the tip
    # moves less than 1 % of its sag (the DR tolerance's residual swing).
    assert strip.passed, [c.as_dict() for c in strip.checks] + strip.problems
    main = Path(strip.out_dir) / strip.gravinit_name
    nodes = [TIP, 6, 22, 33]
    r = rigkit.solver.run(str(main), end_time=2e-4, history_nodes=nodes, history_interval=5e-5)
    for n in nodes:
        a = np.abs(r.nodes[n]["az"][1:]).max()
        assert a < 0.01 * G, (n, a)
    assert abs(z_of(strip.check, TIP) - z_of(strip.settle, TIP)) < 0.01 * SAG_TIP


def test_strip_without_its_stresses_falls(strip, tmp_path):
    # The same deck with an empty dynain.k: it starts unstressed and the tip
    # drops by more than its sag within the 50 ms.
    import shutil
    out = tmp_path / "unstressed"
    shutil.copytree(Path(strip.out_dir), out)
    (out / "dynain.k").write_text("*KEYWORD\n*END\n")
    r = rigkit.solver.run(str(out / strip.gravinit_name), end_time=0.05)
    assert abs(z_of(r, TIP) - z_of(strip.settle, TIP)) > SAG_TIP
    # The run says where its fastest node was: on the free edge (x = L,
    # nodes 11, 22, 33) of part 1, after the start (the swing's first
    # quarter period is 30 ms at 8.4 Hz).
    assert r.peak_node_id in (11, 22, 33) and r.peak_node_part == 1
    assert 0.0 < r.peak_node_time <= 0.05


def test_restart_matches_a_continued_settle(tmp_path):
    # The original deck relaxed (same ramp) and run on for 10 ms, against
    # the GravInit deck run 10 ms: same positions to 1e-6 of the model's
    # size (the issue's), with dynain.k's 16-digit stresses.
    (tmp_path / "strip.k").write_text(cantilever())
    g = gravity_init(tmp_path / "strip.k", tmp_path / "out")
    continued = rigkit.solver.run(str(tmp_path / "strip.k"), end_time=0.01, settle_ramp=-5000.0)
    restarted = rigkit.solver.run(str(tmp_path / "out" / g.gravinit_name), end_time=0.01)
    assert continued.cycles == restarted.cycles
    a = dict(zip(continued.final_node_id.tolist(), continued.final_xyz))
    worst = max(float(np.linalg.norm(xyz - a[n])) for n, xyz in zip(restarted.final_node_id.tolist(), restarted.final_xyz))
    assert worst < 1e-6 * L


def piston(p0: float, side: float = 1.0, mass: float = 1000.0) -> str:
    """A gas spring: a unit-cube airbag (one quad per face), bottom fixed, top
    carrying `mass` and free in z only. p = CN V0 / V, so the top settles
    where CN side^3 / z = m g."""
    d = "*KEYWORD\n*NODE\n"
    corners = [(0, 0), (side, 0), (side, side), (0, side)]
    d += "".join(f"{i + 1 + 4 * k}, {x}, {y}, {z}\n" for k, z in enumerate((0.0, side)) for i, (x, y) in enumerate(corners))
    d += "*ELEMENT_MASS\n" + "".join(f"{n}, {n}, {mass / 4}\n" for n in range(1, 9))
    d += "*SET_NODE_LIST\n1\n1, 2, 3, 4\n*SET_NODE_LIST\n2\n5, 6, 7, 8\n"
    d += "*BOUNDARY_SPC_SET\n1, 0, 1, 1, 1\n*BOUNDARY_SPC_SET\n2, 0, 1, 1, 0\n"
    d += "*SET_SEGMENT\n3\n1, 4, 3, 2\n5, 6, 7, 8\n1, 2, 6, 5\n4, 8, 7, 3\n1, 5, 8, 4\n2, 3, 7, 6\n"
    d += f"*AIRBAG_SIMPLE_PRESSURE_VOLUME_ID\n11, piston\n3, 0\n{p0}, 1.0\n"
    return d + GRAVITY + ("*CONTROL_DYNAMIC_RELAXATION\n100, 1.0e-8, 0.995\n*CONTROL_TIMESTEP\n1.0e-4, 0.9\n"
                          "*CONTROL_TERMINATION\n0.05\n*END\n")


def test_airbag_starts_at_its_settled_pressure(tmp_path):
    # CN = 0.8 m g / side^2: the piston settles at z = 0.8 side (statics,
    # tolerance 0.5 %), the GravInit deck's CN is the settled pressure m g /
    # side^2, and the piston stays there for 0.5 s; with the deck's own CN
    # (now read against the settled volume) it drops by more than 5 % of its
    # height in that time (towards z = 0.64, a quarter of its period).
    import re
    import shutil

    p0 = 0.8 * 1000.0 * G
    (tmp_path / "piston.k").write_text(piston(p0))
    g = gravity_init(tmp_path / "piston.k", tmp_path / "out")
    assert g.converged
    assert z_of(g.settle, 5) == pytest.approx(0.8, rel=0.005)
    (bag,) = g.settle.settled["airbags"]
    assert bag["pressure"] == pytest.approx(1000.0 * G, rel=0.005)
    main = tmp_path / "out" / g.gravinit_name
    assert g.passed, [c.as_dict() for c in g.checks] + g.problems
    assert largest_swing(main, g.settle, [5], 0.5) < 1e-3 * 0.2
    out = tmp_path / "original_cn"
    shutil.copytree(tmp_path / "out", out)
    text = (out / g.gravinit_name).read_text()
    cn = re.search(r"AIRBAG_SIMPLE_PRESSURE_VOLUME_ID\n11, piston\n3, 0\n([^,]+),", text)
    assert cn and float(cn.group(1)) == pytest.approx(1000.0 * G, rel=0.005)
    (out / g.gravinit_name).write_text(text.replace(cn.group(0), cn.group(0).replace(cn.group(1), f"{p0}")))
    assert largest_swing(out / g.gravinit_name, g.settle, [5], 0.5) > 0.05 * 0.8


def test_tyre_pressure_comes_in_with_the_gravity_gravity_init_ramps(tmp_path):
    # The deck's gravity has no relaxation curve, so gravity-init ramps it
    # in, and the bag without LCIDDR comes in with it: both start at 0 in
    # the deck's shape, and the report says so. The settle still ends at
    # the statics (z = 0.8 side, 0.5 %). Measured: the piston's fastest
    # speed while settling 0.037 m/s, against 0.132 m/s with the pressure
    # full from t = 0 (the bound 0.06 lies between).
    (tmp_path / "piston.k").write_text(piston(0.8 * 1000.0 * G))
    g = gravity_init(tmp_path / "piston.k", tmp_path / "out")
    assert g.converged
    assert any(a.startswith("settling: airbags without LCIDDR had their pressure ramped") for a in g.settle.approximations)
    assert z_of(g.settle, 5) == pytest.approx(0.8, rel=0.005)
    assert g.settle.peak_node_speed < 0.06


def test_a_bag_with_its_own_relaxation_curve_keeps_it(tmp_path):
    # LCIDDR gives the bag's CN during dynamic relaxation: gravity-init uses
    # the deck's curve and does not ramp the bag (the issue: "use the deck's
    # SIDR curves where they have them").
    p0 = 0.8 * 1000.0 * G
    deck = piston(p0).replace(f"3, 0\n{p0}, 1.0\n", f"3, 0\n{p0}, 1.0, 0, 77\n")
    deck = deck.replace("*END\n", f"*DEFINE_CURVE\n77\n0.0, {p0}\n100.0, {p0}\n*END\n")
    assert ", 0, 77" in deck
    (tmp_path / "piston.k").write_text(deck)
    g = gravity_init(tmp_path / "piston.k", tmp_path / "out")
    assert g.converged
    assert not any("airbags without LCIDDR" in a for a in g.settle.approximations)
    assert z_of(g.settle, 5) == pytest.approx(0.8, rel=0.005)


def beam_cantilever(tube: bool, n: int = 10) -> str:
    """Ten Hughes-Liu beams (2 x 2 Gauss, or rigkit's tube points), clamped at node 1."""
    d = "*KEYWORD\n*NODE\n" + "".join(f"{i + 1}, {L * i / n}, 0.0, 0.0\n" for i in range(n + 1))
    d += "*ELEMENT_BEAM\n" + "".join(f"{i + 1}, 1, {i + 1}, {i + 2}\n" for i in range(n))
    d += "*PART\nbar\n1, 1, 1\n*SECTION_BEAM\n"
    d += "1, 1, 0.833, 2, 1\n0.06, 0.06, 0.04, 0.04\n" if tube else "1, 1, 0.833, 2, 0\n0.05, 0.05, 0.05, 0.05\n"
    d += f"*MAT_ELASTIC\n1, {RHO}, {E}, 0.3\n*BOUNDARY_SPC_NODE\n1, 0, 1, 1, 1, 1, 1, 1\n"
    return d + GRAVITY + "*CONTROL_DYNAMIC_RELAXATION\n250, 1.0e-6, 0.995\n*CONTROL_TERMINATION\n0.05\n*END\n"


@pytest.mark.parametrize("tube", [False, True], ids=["rectangle", "tube"])
def test_beams_restart_with_their_section_stresses(tmp_path, tube):
    # Tip sag q L^4 / (8 E I) within 1 % (Euler-Bernoulli; the 2 x 2 Gauss
    # rule integrates the linear bending stress exactly); the GravInit deck
    # passes the at-rest checks and agrees with the continued settle to
    # 1e-6 of the length over 10 ms (the restart tolerance).
    import math

    area = math.pi / 4 * (0.06**2 - 0.04**2) if tube else 0.05**2
    inertia = math.pi / 64 * (0.06**4 - 0.04**4) if tube else 0.05**4 / 12
    (tmp_path / "bar.k").write_text(beam_cantilever(tube))
    g = gravity_init(tmp_path / "bar.k", tmp_path / "out")
    assert g.passed, [c.as_dict() for c in g.checks] + g.problems
    assert -z_of(g.settle, 11) == pytest.approx(RHO * area * G * L**4 / (8 * E * inertia), rel=0.01)
    assert "*INITIAL_STRESS_BEAM" in (tmp_path / "out" / "dynain.k").read_text()
    assert any("tubular" in n for n in g.not_kept) == tube
    continued = rigkit.solver.run(str(tmp_path / "bar.k"), end_time=0.01, settle_ramp=-5000.0)
    restarted = rigkit.solver.run(str(tmp_path / "out" / g.gravinit_name), end_time=0.01)
    assert np.abs(continued.final_xyz - restarted.final_xyz).max() < 1e-6 * L


def test_mass_scaled_settle_reaches_the_same_state(strip, tmp_path):
    # The static state does not depend on mass: settled with mass scaled to
    # 4 x the first step, the tip ends where the unscaled settle put it
    # (within 0.5 %, the DR tolerance's residual), the report says what was
    # scaled, and the GravInit deck (the deck's own masses) passes its checks.
    (tmp_path / "strip.k").write_text(cantilever())
    g = gravity_init(tmp_path / "strip.k", tmp_path / "out", step_factor=4)
    assert g.passed, [c.as_dict() for c in g.checks] + g.problems
    assert z_of(g.settle, TIP) == pytest.approx(z_of(strip.settle, TIP), rel=0.005)
    assert any(a.startswith("settling with mass scaling to 4 x") for a in g.settle.approximations)
    assert "*CONTROL_TIMESTEP" not in (tmp_path / "out" / g.gravinit_name).read_text()
    with pytest.raises(rigkit.DeckError, match="settle_step_factor needs settle_only"):
        rigkit.solver.run(str(tmp_path / "strip.k"), end_time=0.001, settle_step_factor=4.0)


def test_damped_settle_of_a_viscous_hourglass_strip_does_not_pass_as_converged(tmp_path):
    # With IHQ 1 the strip's hourglass modes creep under its weight. Damped
    # lightly (0.05 of critical, rigkit run's), the kinetic energy stays
    # above DRTOL 1e-6 of its peak. It once "converged" in a window at a
    # turning point of its 70-NRCYCK swing, 3 % off the sag; now the window
    # spans a period, the settle reports it did not converge (DRTERM 3 s),
    # and the report warns. At the default, near critical, it creeps too:
    # the out-of-balance force, the largest over each window, stays above
    # 1e-3 of the weight (measured 6.9 % past the sag at 3 s; it passed 0.6 %
    # past when the force test took one sample per window). Kinetic damping
    # leaves no speed to creep with and settles within 1 % (measured 0.3 %);
    # with IHQ 4 the damped settle converges within 1 % too.
    (tmp_path / "strip.k").write_text(cantilever().replace("250, 1.0e-6, 0.995", "250, 1.0e-6, 0.995, 3.0"))
    g = gravity_init(tmp_path / "strip.k", tmp_path / "out", method="damped", damping=0.05)
    assert not g.converged and not g.passed
    assert any("viscous hourglass" in w for w in g.warnings)
    g = gravity_init(tmp_path / "strip.k", tmp_path / "out_default", method="damped")
    assert not g.converged and any("viscous hourglass" in w for w in g.warnings)
    assert -z_of(g.settle, TIP) > 1.01 * SAG_TIP
    g = gravity_init(tmp_path / "strip.k", tmp_path / "out_kinetic", method="kinetic")
    assert g.converged and any("viscous hourglass" in w for w in g.warnings)
    assert -z_of(g.settle, TIP) == pytest.approx(SAG_TIP, rel=0.01)
    stiff = cantilever().replace("*CONTROL_TERMINATION", "*CONTROL_HOURGLASS\n4, 0.1\n*CONTROL_TERMINATION")
    (tmp_path / "stiff.k").write_text(stiff)
    g = gravity_init(tmp_path / "stiff.k", tmp_path / "out4", method="damped")
    assert g.converged and not g.warnings
    assert -z_of(g.settle, TIP) == pytest.approx(SAG_TIP, rel=0.01)


def block_on_wall() -> str:
    """A 1 m elastic cube of 1000 kg (2 x 2 x 2 hexes) 5 mm above a planar rigid wall at z = 0."""
    ids = {(i, j, k): 1 + i + 3 * j + 9 * k for k in range(3) for j in range(3) for i in range(3)}
    d = "*KEYWORD\n*NODE\n" + "".join(f"{n}, {0.5 * i}, {0.5 * j}, {0.005 + 0.5 * k}\n" for (i, j, k), n in ids.items())
    d += "*ELEMENT_SOLID\n"
    e = 1
    for k in range(2):
        for j in range(2):
            for i in range(2):
                c = [ids[(i + a, j + b, k + h)] for h in (0, 1) for a, b in ((0, 0), (1, 0), (1, 1), (0, 1))]
                d += f"{e}, 1, " + ", ".join(map(str, c)) + "\n"
                e += 1
    d += "*PART\nblock\n1, 1, 1\n*SECTION_SOLID\n1, 1\n*MAT_ELASTIC\n1, 1000.0, 1.0e7, 0.3\n"
    d += "*RIGIDWALL_PLANAR\n0, 0, 0, 0.0\n0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0\n"
    return d + GRAVITY + "*CONTROL_DYNAMIC_RELAXATION\n250, 1.0e-8, 0.995\n*CONTROL_TERMINATION\n0.05\n*END\n"


def test_support_loads_add_up_to_the_weight(tmp_path):
    # The wall carries the whole weight m g at the end of the settle (1 %:
    # the relaxation's velocity scaling shows in its last force sample) and
    # through the check run, whose load-change row judges it (1 %).
    (tmp_path / "wall.k").write_text(block_on_wall())
    g = gravity_init(tmp_path / "wall.k", tmp_path / "out")
    assert g.passed, [c.as_dict() for c in g.checks] + g.problems
    total = report_dict(g)["settled_support_total"]
    assert total["of_weight"] == pytest.approx(1.0, rel=0.01)
    (row,) = [c for c in g.checks if c.name == "rigid wall 1 load change"]
    assert row.passed and row.measured < 0.01
    assert "along gravity, all together" in (tmp_path / "out" / "settle.txt").read_text()


def test_without_matplotlib_the_report_says_the_picture_is_missing(tmp_path, monkeypatch):
    import sys

    monkeypatch.setitem(sys.modules, "matplotlib", None)  # import matplotlib raises ImportError
    (tmp_path / "main.k").write_text(block_on_springs())
    g = gravity_init(tmp_path / "main.k", tmp_path / "out")
    assert g.passed and "settle.png" not in g.files
    assert "settle.png not written: matplotlib is not installed" in (tmp_path / "out" / "settle.txt").read_text()


def test_a_settle_stopped_by_its_cycle_limit_is_not_converged_and_still_reported(tmp_path):
    (tmp_path / "strip.k").write_text(cantilever())
    g = gravity_init(tmp_path / "strip.k", tmp_path / "out", max_cycles=2000)
    assert g.settle.relaxation_cycles == 2000 and not g.converged and not g.passed
    text = (tmp_path / "out" / "settle.txt").read_text()
    assert text.startswith("rigkit gravity-init strip.k -> stripGravInit.k\nFAIL: the settle did not converge")
    assert "NOT converged" in text and "last check: cycle 2000" in text


def test_written_files(strip):
    out = Path(strip.out_dir)
    assert {"strip.k", "nodesin.k", "dynain.k", "stripGravInit.k", "settle.json", "settle.txt",
            "settle.png"} <= set(strip.files)
    copied = (out / "strip.k").read_text()
    head, _, tail = copied.partition("*END\n")
    assert "*NODE" not in head and "*CONTROL_DYNAMIC_RELAXATION" not in head
    assert tail.startswith("*NODE")  # deleting the *END line re-enables the deck's own nodes
    gravinit = (out / "stripGravInit.k").read_text()
    assert "nodesin.k" in gravinit and "dynain.k" in gravinit and "-999" in gravinit
    deck = rigkit.Deck.load(str(out / "stripGravInit.k"))
    assert len(deck.nodes) == 33
    stresses = [k for k in deck.keywords() if k.name == "INITIAL_STRESS_SHELL"]
    assert sum(len([c for c in k.cards if "eid" in c]) for k in stresses) == 20


def test_pydyna_reads_every_written_file(strip):
    dyna = pytest.importorskip("ansys.dyna.core")
    out = Path(strip.out_dir)
    for name in ("strip.k", "nodesin.k", "dynain.k", "stripGravInit.k"):
        deck = dyna.Deck()
        deck.loads((out / name).read_text())
        kinds = {(k.keyword, k.subkeyword) for k in deck.all_keywords if hasattr(k, "keyword")}
        assert kinds, name
        if name == "dynain.k":
            (shells,) = [k for k in deck.all_keywords if getattr(k, "subkeyword", "") == "STRESS_SHELL"]
            assert "-999" not in str(shells)


def test_not_kept_is_reported(strip):
    assert any("hourglass" in n for n in strip.not_kept)
    text = (Path(strip.out_dir) / "settle.txt").read_text()
    assert text.startswith("rigkit gravity-init strip.k -> stripGravInit.k\nPASS")
    assert "not carried into the GravInit deck" in text
    assert "part 1 (strip) held 100% of the kinetic energy" in text


def test_disable_behind_end_keeps_every_other_byte():
    data = b"$ head\r\n*KEYWORD\r\n*NODE\r\n1, 0, 0, 0\r\n*PART\r\np\r\n1, 1, 1\r\n*NODE %\r\n2, 1, 0, 0\r\n*END\r\nafter\r\n"
    out, moved = restart_files.disable_behind_end(data)
    assert moved == {"NODE": 2}
    assert out == (b"$ head\r\n*KEYWORD\r\n*PART\r\np\r\n1, 1, 1\r\n*END\r\n*NODE\r\n1, 0, 0, 0\r\n"
                   b"*NODE %\r\n2, 1, 0, 0\r\nafter\r\n")
    # A file with no *END gets one; a file with nothing to move is untouched.
    assert restart_files.disable_behind_end(b"*NODE\n1,0,0,0")[0] == b"*END\n*NODE\n1,0,0,0\n"
    assert restart_files.disable_behind_end(b"*PART\np\n")[0] == b"*PART\np\n"


def test_gravinit_name():
    assert restart_files.gravinit_name("00Main.k") == "00MainGravInit.k"
    assert restart_files.gravinit_name("sub/run.key") == "sub/runGravInit.key"


def test_cli_exit_code_and_json(tmp_path):
    import json
    import subprocess
    import sys

    (tmp_path / "main.k").write_text(block_on_springs())
    p = subprocess.run([sys.executable, "-m", "rigkit.cli", "gravity-init", str(tmp_path / "main.k"), "--out",
                        str(tmp_path / "out"), "--json", "--no-progress"], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    report = json.loads(p.stdout)
    assert report["passed"] and report["converged"]
    # A settle that cannot converge in its cycles exits 3 and says so.
    (tmp_path / "stiff.k").write_text(block_on_springs("*CONTROL_DYNAMIC_RELAXATION\n100, 1.0e-30, 0.995, 1.0"))
    p = subprocess.run([sys.executable, "-m", "rigkit.cli", "gravity-init", str(tmp_path / "stiff.k"), "--out",
                        str(tmp_path / "out2"), "--no-progress"], capture_output=True, text=True)
    assert p.returncode == 3, p.stdout + p.stderr
    assert "NOT converged" in p.stdout


def test_kinetic_damping_settles_the_rigid_block_from_the_cli(tmp_path):
    # The rigid block on four springs: kinetic damping stops the body as
    # well as the nodes, so it settles at m g / (4 k) within 0.5 % (the
    # issue's tolerance) and its GravInit deck passes the at-rest checks.
    import json
    import subprocess
    import sys

    (tmp_path / "main.k").write_text(block_on_springs())
    p = subprocess.run([sys.executable, "-m", "rigkit.cli", "gravity-init", str(tmp_path / "main.k"), "--out",
                        str(tmp_path / "out"), "--method", "kinetic", "--json", "--no-progress"],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    report = json.loads(p.stdout)
    assert report["passed"] and report["converged"] and report["method"] == "kinetic"
    assert any(a.startswith("kinetic damping") for a in report["settle"]["approximations"])
    # Its springs to fixed feet hold it: the default relief is left out, and
    # the report says so rather than that it held nothing.
    assert report["settle"]["hold"] == "driving" and report["settle"]["relief_withheld"]
    assert "inertia relief (driving): not applied, since the model is held where it is: " in \
        (tmp_path / "out" / "settle.txt").read_text()
    nodes = rigkit.Deck.load(str(tmp_path / "out" / "nodesin.k")).nodes
    z = {int(i): float(x[2]) for i, x in zip(nodes.ids, np.asarray(nodes.xyz).reshape(-1, 3))}
    assert 0.5 - np.mean([z[n] for n in (1, 2, 3, 4)]) == pytest.approx(SAG_BLOCK, rel=0.005)
