"""Decks the settle and gravity-init tests share, in SI units (kg, m, s).

block_on_springs: a rigid 1 m cube of 1000 kg (bottom at z = 0.5) on four
springs of 1e6 N/m from fixed foot nodes 11-14 at z = 0; sway held
(MAT_RIGID CON1 = 4, CON2 = 7). It sags m g / (4 k) = 2.4525 mm.
"""
from __future__ import annotations

SPRING_K, BLOCK_MASS, GRAVITY = 1.0e6, 1000.0, 9.81
BLOCK_SAG = BLOCK_MASS * GRAVITY / (4 * SPRING_K)


def gravity_cards(sidr: int) -> list[str]:
    """Constant gravity along -z; SIDR 0 acts in the transient only, 2 in both phases."""
    return ["*LOAD_BODY_Z", "1, 1.0", "*DEFINE_CURVE", f"1, {sidr}", "0.0, 9.81", "100.0, 9.81"]


def block_on_springs(sidr: int, controls: list[str]) -> str:
    corners = [(0, 0), (1, 0), (1, 1), (0, 1)]
    lines = ["*KEYWORD", "*NODE"]
    lines += [f"{i + 1}, {x}, {y}, 0.5" for i, (x, y) in enumerate(corners)]
    lines += [f"{i + 5}, {x}, {y}, 1.5" for i, (x, y) in enumerate(corners)]
    lines += [f"{i + 11}, {x}, {y}, 0.0" for i, (x, y) in enumerate(corners)]
    lines += ["*ELEMENT_SOLID", "1, 1, 1, 2, 3, 4, 5, 6, 7, 8", "*PART", "block", "1, 1, 1",
              "*SECTION_SOLID", "1, 1", "*MAT_RIGID", "1, 1000.0, 1.0e9, 0.0", "1.0, 4, 7", "*ELEMENT_DISCRETE"]
    lines += [f"{i + 1}, 2, {i + 11}, {i + 1}, 0, 1.0" for i in range(4)]
    lines += ["*PART", "springs", "2, 2, 2", "*SECTION_DISCRETE", "2, 0", "0.0, 0.0", "*MAT_SPRING_ELASTIC",
              f"2, {SPRING_K}", "*SET_NODE_LIST", "20", "11, 12, 13, 14", "*BOUNDARY_SPC_SET", "20, 0, 1, 1, 1, 1, 1, 1"]
    return "\n".join(lines + gravity_cards(sidr) + controls + ["*END"]) + "\n"


def gravity_initialised(tmp_path_factory, name: str, deck: str, **options):
    """gravity-init of `deck` written as <name>.k in a new folder (module fixtures share it)."""
    from rigkit.solver.gravity_init import gravity_init

    root = tmp_path_factory.mktemp(name)
    (root / f"{name}.k").write_text(deck)
    return gravity_init(root / f"{name}.k", root / "out", **options)
