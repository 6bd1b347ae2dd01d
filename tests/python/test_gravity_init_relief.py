"""Inertia relief while settling: what holds a model along the road.

A vehicle on free wheels has no stiffness along the road, so a settle lets
it roll wherever the smallest net force along the road pushes it (the
coarse tractor rolled 63 mm back on its own tyres' friction). gravity-init
cancels the model's net force normal to gravity by one acceleration given
to everything free, as static analyses of unsupported structures do
(inertia relief), and reports the force it held.

The test's model is a block on a frictionless plane tilted by THETA, which
nothing but the relief can hold: in balance, the normal force N and the
horizontal force H held satisfy N cos(THETA) = m g and N sin(THETA) = H, so
H = m g tan(THETA). SI units (kg, m, s)."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import rigkit.solver
import settle_decks
from rigkit.solver.gravity_init import report_dict

pytestmark = pytest.mark.skipif(not rigkit.solver.available(), reason="this build has no solver")

G = settle_decks.GRAVITY
THETA = math.radians(10.0)
EDGE, DENSITY = 0.5, 1000.0
MASS = DENSITY * EDGE**3


HALF = EDGE / 2
CORNERS = [(-HALF, -HALF), (HALF, -HALF), (HALF, HALF), (-HALF, HALF)]
BLOCK_NODES = [(101 + i, x, y, 0.006) for i, (x, y) in enumerate(CORNERS)] + \
              [(105 + i, x, y, 0.006 + EDGE) for i, (x, y) in enumerate(CORNERS)]  # before the tilt


def tilted(x: float, y: float, z: float) -> tuple[float, float, float]:
    """(x, y, z) turned by THETA about the y axis: the plane z = 0 rises along -x."""
    c, s = math.cos(THETA), math.sin(THETA)
    return (x * c + z * s, y, -x * s + z * c)


def block_on_a_tilted_plane(initial_velocity: str = "") -> str:
    """An elastic 0.5 m cube (one fully integrated hex) 1 mm off a fixed,
    frictionless rigid plate (10 mm thick) tilted by THETA, on it by a
    nodes-to-surface contact; gravity along -z, ramped in by gravity-init."""
    nodes = [(1, -1.0, -1.0, 0.0), (2, 1.0, -1.0, 0.0), (3, 1.0, 1.0, 0.0), (4, -1.0, 1.0, 0.0)] + BLOCK_NODES
    d = "*KEYWORD\n*NODE\n" + "".join(
        f"{n}, {', '.join(f'{v:.12g}' for v in tilted(x, y, z))}\n" for n, x, y, z in nodes)
    d += "*ELEMENT_SHELL\n1, 1, 1, 2, 3, 4\n*PART\nplate\n1, 1, 1\n*SECTION_SHELL\n1\n0.01\n"
    d += "*MAT_RIGID\n1, 7850.0, 1.0e7, 0.3\n1.0, 7, 7\n"
    d += "*ELEMENT_SOLID\n2, 2, " + ", ".join(str(101 + i) for i in range(8)) + "\n"
    d += f"*PART\nblock\n2, 2, 2\n*SECTION_SOLID\n2, 2\n*MAT_ELASTIC\n2, {DENSITY}, 1.0e8, 0.3\n"
    d += "*CONTACT_AUTOMATIC_NODES_TO_SURFACE_ID\n1, block on the plate\n2, 1, 3, 3\n\n\n"
    d += initial_velocity
    d += "*CONTROL_TIMESTEP\n0.0, 0.5\n"  # a lone cube hex: TSSFAC 0.5 (see test_gravity_init_loads)
    d += "\n".join(settle_decks.gravity_cards(0)) + "\n"
    return d + "*CONTROL_DYNAMIC_RELAXATION\n250, 1.0e-8, 0.995\n*CONTROL_TERMINATION\n0.05\n*END\n"


@pytest.fixture(scope="module")
def tilted_plane(tmp_path_factory):
    return settle_decks.gravity_initialised(tmp_path_factory, "tilted", block_on_a_tilted_plane(), method="kinetic",
                                            hold="road")


def test_the_relief_holds_a_block_on_a_frictionless_slope_with_m_g_tan_theta(tilted_plane):
    # Statics of the block on the slope (above): H = m g tan(THETA). 1 %:
    # the settle's force tolerance (1e-3 of the weight) and the contact's
    # 1-mm compliance are far below it.
    assert tilted_plane.converged
    held = np.asarray(tilted_plane.settle.settle_relief_force)
    assert np.linalg.norm(held) == pytest.approx(MASS * G * math.tan(THETA), rel=0.01)
    assert abs(held[2]) < 1e-9 * MASS * G  # normal to gravity
    assert held[0] > 0  # the plate's push has a component down the slope (+x); the relief held it
    # The block stayed where it was put: its nodes moved no more than the
    # contact's sink and the block's own squash (2 mm), not down the slope.
    s = tilted_plane.settle
    start = {n: np.array(tilted(x, y, z)) for n, x, y, z in BLOCK_NODES}
    moved = [np.linalg.norm(s.final_xyz[i] - start[int(n)]) for i, n in enumerate(s.final_node_id) if int(n) in start]
    assert len(moved) == 8 and max(moved) < 0.002
    assert any("inertia relief" in a for a in report_dict(tilted_plane)["settle"]["approximations"])
    assert "inertia relief (road): at the end it held" in (Path(tilted_plane.out_dir) / "settle.txt").read_text()


def test_without_the_relief_the_block_slides_off(tmp_path):
    # The same deck settled by rigkit.solver.run without relief: nothing
    # holds the block, it slides down the slope and the settle does not
    # come to rest within the cycles the relieved one needed many times over.
    deck = tmp_path / "tilted.k"
    deck.write_text(block_on_a_tilted_plane())
    result = rigkit.solver.run(deck, settle="kinetic", settle_only=True, settle_ramp=-5000.0,
                               settle_cycle_limit=40_000, settle_force_tolerance=1e-3)
    assert not result.relaxation_converged


def test_driving_holds_only_along_the_initial_velocity(tmp_path):
    # The block given a speed along +y (level on the slope): 'driving' holds
    # the model along y only, so the slope's push down +x is not held and the
    # block slides off; the report names the way it held.
    velocity = "*SET_NODE_LIST\n1\n" + ", ".join(str(n) for n, *_ in BLOCK_NODES) + "\n"
    velocity += "*INITIAL_VELOCITY\n1\n0.0, 2.0, 0.0\n"
    deck = tmp_path / "rolling.k"
    deck.write_text(block_on_a_tilted_plane(velocity))
    result = rigkit.solver.run(deck, settle="kinetic", settle_only=True, settle_ramp=-5000.0, initial_velocities=False,
                               settle_cycle_limit=20_000, settle_force_tolerance=1e-3, settle_relief="driving")
    assert not result.relaxation_converged
    assert any("inertia relief along the deck's initial velocity (0, 1, 0)" in a for a in result.approximations)
    held = np.asarray(result.settle_relief_force)
    assert held[0] == 0 and held[2] == 0


def test_a_model_its_supports_hold_gets_no_relief(tmp_path):
    # The rigid block on springs from fixed feet (settle_decks) is held by
    # its springs: a relief would cancel what they carry sideways. The run
    # leaves it out and says why.
    deck = tmp_path / "block.k"
    deck.write_text(settle_decks.block_on_springs(0, ["*CONTROL_TERMINATION", "1.0"]))
    result = rigkit.solver.run(deck, settle="kinetic", settle_only=True, settle_ramp=-500.0,
                               settle_cycle_limit=5_000, settle_relief="road")
    assert any(a.startswith("settling: no inertia relief, since the model is held where it is: ")
               for a in result.approximations), result.approximations
    assert not any(a.startswith("settling with inertia relief") for a in result.approximations)
    assert tuple(result.settle_relief_force) == (0.0, 0.0, 0.0)
    assert result.settle_relief_withheld  # the supports that hold it, named for the report
