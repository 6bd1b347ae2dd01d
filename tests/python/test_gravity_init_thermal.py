"""A shrink pre-tension through gravity-init: a *MAT_ELASTIC_PLASTIC_THERMAL
bolt cooled by *LOAD_THERMAL_VARIABLE over the transient's first
millisecond (no LCIDR), as the reference model pre-tensions its U-bolts,
stretching a spring it clamps; a 10-kg mass at their joint hangs on the
bolt under gravity (so that the settle does work for the at-rest check to
compare with). The settle must build the pre-tension, and
the GravInit deck must hold it without shrinking the bolt again.
Units t, mm, s; the statics are two springs in series."""
from __future__ import annotations

import math
from pathlib import Path

import pytest

import rigkit
import rigkit.solver
import settle_decks
from rigkit.solver.gravity_init import spring_loads

pytestmark = pytest.mark.skipif(not rigkit.solver.available(), reason="this build has no solver")

L, ALPHA, DT, E, DIAMETER = 100.0, 1e-5, -100.0, 2.0e5, 22.0
K_BOLT = E * math.pi * DIAMETER**2 / 4 / L  # axial stiffness of the bolt (a round bar: CST 1, inner diameter 0), N/mm
K_SPRING = K_BOLT                     # the clamped spring, as stiff
FORCE = ALPHA * abs(DT) * L / (1 / K_BOLT + 1 / K_SPRING)  # 38,000 N
PULL = FORCE / K_SPRING               # node 2 moves 0.05 mm towards the bolt's fixed end


def bolt_and_spring() -> str:
    return f"""*KEYWORD
*NODE
1, 0.0, 0.0, 0.0
2, {L}, 0.0, 0.0
3, {2 * L}, 0.0, 0.0
*PART
shrink bolt
1, 1, 1
*SECTION_BEAM
1, 1, 0.833333, 2, 1
{DIAMETER}, {DIAMETER}, 0.0, 0.0
*MAT_ELASTIC_PLASTIC_THERMAL
1, 7.89e-9
0.0, 2000.0
{E}, {E}
0.3, 0.3
{ALPHA}, {ALPHA}
1.0e4, 1.0e4
0.0, 0.0
*ELEMENT_BEAM
1, 1, 1, 2
*PART
clamped spring
2, 2, 2
*SECTION_DISCRETE
2, 0
0.0, 0.0
*MAT_SPRING_ELASTIC
2, {K_SPRING}
*ELEMENT_DISCRETE
2, 2, 2, 3, 0, 1.0
*BOUNDARY_SPC_NODE
1, 0, 1, 1, 1, 1, 1, 1
2, 0, 0, 1, 0, 1, 1, 1
3, 0, 1, 1, 1, 1, 1, 1
*ELEMENT_MASS
9, 2, 0.01
*SET_NODE_LIST
1
1, 2
*DEFINE_CURVE
5
0.0, 0.0
0.001, 1.0
100.0, 1.0
*LOAD_THERMAL_VARIABLE
1
{DT}, 0.0, 5
*LOAD_BODY_Z
7, 1.0
*DEFINE_CURVE
7
0.0, 9810.0
100.0, 9810.0
*CONTROL_DYNAMIC_RELAXATION
250, 1.0e-8, 0.995
*CONTROL_TERMINATION
0.01
*END
"""


@pytest.fixture(scope="module")
def bolt(tmp_path_factory):
    return settle_decks.gravity_initialised(tmp_path_factory, "bolt", bolt_and_spring())


def x_of(result, node: int) -> float:
    return float(result.final_xyz[list(result.final_node_id).index(node), 0])


def test_the_settle_builds_the_pre_tension(bolt):
    # Statics: bolt and spring in series, F = ALPHA |dT| L / (1/k_b + 1/k_s);
    # 1 % (the support-load tolerance).
    assert bolt.converged
    assert L - x_of(bolt.settle, 2) == pytest.approx(PULL, rel=0.01)
    (spring,) = spring_loads(bolt.settle)
    assert spring["mean_force"] == pytest.approx(FORCE, rel=0.01)
    edits = [e["why"] for e in bolt.settle.settled["edits"]]
    assert any("held at its settled temperature -100" in w for w in edits)


def test_the_gravinit_deck_holds_the_pre_tension(bolt):
    # 5 ms, five times the shrink's ramp: the bolt must not shrink again (the
    # unedited curve would cool it by another dT from the restored stress
    # and double the pull), and the spring starts at its settled force.
    out = Path(bolt.out_dir)
    restarted = rigkit.solver.run(str(out / bolt.gravinit_name), end_time=0.005)
    assert restarted.status == "completed"
    assert L - x_of(restarted, 2) == pytest.approx(PULL, rel=0.01)
    # The GravInit main holds the settled temperature: TS 0, TB = -100 (with
    # the deck's own card back, the same run pulls 0.100 mm: measured).
    deck = rigkit.Deck.load(str(out / bolt.gravinit_name))
    (load,) = [k for k in deck.keywords() if k.name == "LOAD_THERMAL_VARIABLE"]
    assert (load.cards[1]["ts"], load.cards[1]["tb"]) == (0.0, pytest.approx(DT, rel=1e-12))
    assert bolt.passed, [c.as_dict() for c in bolt.checks] + bolt.problems
