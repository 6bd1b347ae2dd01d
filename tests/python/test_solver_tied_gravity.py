"""Gravity on a constraint tie: a tied node's weight counts once.

A constraint tie (*CONTACT_TIED_..._CONSTRAINED_OFFSET and the other
constraint forms) moves its slave's mass onto the master segment's nodes
and carries the slave's forces there. The slave's weight, loaded on the
slave and carried over, must not be loaded a second time through the mass
it moved. Galileo's answer is exact: a model falling freely under gravity
moves every node by g t^2 / 2, whatever is tied to what. Counting the
block's tied bottom nodes twice made the plate and block of this test fall
at 1.46 g (and made the coarse 45-ft vehicle's wheels carry 1.10 of its
weight, the ballast's bottom face counted twice). Where the segment is on
a rigid body, the body carries the tied mass: a slave on a segment wholly
on one body becomes that body's node, and the share of a slave's mass on a
body's node joins the body's mass, centre and inertia.

The test's model: a 1000 kg elastic block (one solid element) whose bottom
face is tied 10 mm above a 78.5 kg steel plate (one shell element), in SI
units (kg, m, s). Tolerance 1e-6 of the fall: the central-difference
update is exact for a constant acceleration from rest at every step, so
what is left is round-off."""
from __future__ import annotations

import numpy as np
import pytest

import rigkit
import rigkit.solver
import settle_decks

pytestmark = pytest.mark.skipif(not rigkit.solver.available(), reason="this build has no solver")

G = settle_decks.GRAVITY
START_Z = {**{n: 0.0 for n in (1, 2, 3, 4)}, **{n: 0.01 for n in (11, 12, 13, 14, 19)},
           **{n: 1.01 for n in (15, 16, 17, 18)}}


def tied_block(plate_material: str, extra: tuple[str, ...] = (), slaves: str = "11, 12, 13, 14") -> str:
    plate = [(1, 0.0, 0.0), (2, 1.0, 0.0), (3, 1.0, 1.0), (4, 0.0, 1.0)]
    lines = ["*KEYWORD", "*NODE"]
    for offset in (0, 10, 14):
        lines += [f"{n + offset}, {x}, {y}, {START_Z[n + offset]}" for n, x, y in plate]
    lines += ["*ELEMENT_SHELL", "1, 1, 1, 2, 3, 4", "*ELEMENT_SOLID", "2, 2, 11, 12, 13, 14, 15, 16, 17, 18",
              "*PART", "plate", "1, 1, 1", "*SECTION_SHELL", "1, 2, 1.0, 2", "0.1, 0.1, 0.1, 0.1",
              f"*{plate_material}", "1, 7850.0, 2.0e11, 0.3",
              "*PART", "block", "2, 2, 2", "*SECTION_SOLID", "2, 1", "*MAT_ELASTIC", "2, 1000.0, 2.0e9, 0.3",
              "*SET_NODE_LIST", "1", slaves,
              "*CONTACT_TIED_NODES_TO_SURFACE_CONSTRAINED_OFFSET", "1, 1, 4, 3", "0.0, 0.0",
              *extra, "*CONTROL_TERMINATION", "0.1"]
    return "\n".join(lines + settle_decks.gravity_cards(0) + ["*END"]) + "\n"


def fall_of_every_node(deck) -> tuple[np.ndarray, float]:
    result = rigkit.solver.run(deck)
    assert result.status == "completed", result.stop_reason
    fall = np.array([START_Z[int(n)] - z for n, z in zip(result.final_node_id, result.final_xyz[:, 2])])
    return fall, 0.5 * G * result.time_reached ** 2


def test_a_tied_block_and_its_plate_fall_at_g(tmp_path):
    deck = tmp_path / "tied.k"
    deck.write_text(tied_block("MAT_ELASTIC"))
    fall, expected = fall_of_every_node(deck)
    assert np.allclose(fall, expected, rtol=1e-6), (fall, expected)


def test_a_block_tied_to_a_rigid_plate_falls_with_it_at_g(tmp_path):
    # The tied nodes become nodes of the plate's body, so the body carries
    # the block's bottom face's mass. TSSFAC 0.5: this lone hexahedron with
    # a held face is not stable at 0.9 of its step in rigkit (on fixed feet
    # too), which is not what this test is about.
    deck = tmp_path / "tied_rigid.k"
    deck.write_text(tied_block("MAT_RIGID", ("*CONTROL_TIMESTEP", "0.0, 0.5")))
    fall, expected = fall_of_every_node(deck)
    assert np.allclose(fall, expected, rtol=1e-6), (fall, expected)


def test_a_tie_onto_a_segment_partly_on_a_rigid_body_falls_at_g(tmp_path):
    # Nodes 1 and 2 of the plate are a nodal rigid body. The block's corners
    # 11 and 12 sit on them and join that body; node 19, a 100 kg point mass
    # over the plate's middle, hangs on the body and on the free nodes 3 and
    # 4, so half its mass must join the body's.
    deck = tmp_path / "tied_partly_rigid.k"
    extra = ("*CONSTRAINED_NODAL_RIGID_BODY", "10, 0, 10", "*SET_NODE_LIST", "10", "1, 2",
             "*NODE", "19, 0.5, 0.5, 0.01", "*ELEMENT_MASS", "3, 19, 100.0")
    deck.write_text(tied_block("MAT_ELASTIC", extra, slaves="11, 12, 13, 14, 19"))
    fall, expected = fall_of_every_node(deck)
    assert np.allclose(fall, expected, rtol=1e-6), (fall, expected)
