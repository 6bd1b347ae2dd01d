"""The generators' documented constants agree with the reference sheets.

The generators carry the report's numbers as constants (clones have no
../shared); where the reference folder is there (or RIGKIT_REFERENCE points
at it), this test checks them against it so a typo cannot hide.
"""
from __future__ import annotations

import json
import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))
from models import airride, ballast, bogie, materials, tractor, trailer  # noqa: E402


def test_coupon_table(reference):
    table = json.loads((reference / "trailer-materials.json").read_text())["materials"]
    assert len(table) == len(materials.COUPONS)
    for row in table:
        kind, ys, us, elong, ra = materials.COUPONS[row["part"]]
        assert (ys, us, elong, ra) == (row["yield"], row["ultimate"], row["elongation"], row["RA"]), row["part"]
        assert (kind == "aluminium") == (row["type"] == "aluminium")


def test_air_spring_table(reference):
    data = json.loads((reference / "airspring.json").read_text())
    rows = data["points"] + [data["extrapolated_for_TL5CMB-2"]]
    for row in rows:
        bag = airride.PRESSURES[float(row["pressure_psig"])]
        assert (bag.k0_lb_in, bag.kinf_lb_in, bag.beta) == (row["K0"], row["Kinf"], row["beta"])
    assert airride.PRESSURES[72.5].curve_scale == 1.24
    assert airride.PRESSURES[72.5].k0_lb_in * airride.LBF_PER_IN == pytest.approx(55.0, rel=0.01)


def test_masses_and_dimension_sheet(reference):
    sheet = json.loads((reference / "vehicles.json").read_text())
    masses = sheet["FE_model_masses_kg"]
    assert tractor.TARGET_MASS * 1000 == masses["long_wheelbase_sleeper_tractor"]
    assert trailer.TARGET_MASS * 1000 == masses["semitrailer_48ft"]
    assert ballast.TARGET_MASS * 1000 == masses["ballast_TL5CMB-2"]
    dims = sheet["TL5CMB-2_FE_model"]["dimensions_mm"]
    assert (trailer.FLOOR_HEIGHT, trailer.OVERALL_HEIGHT) == (dims["L"], dims["W"])
    assert (trailer.KINGPIN_TO_TANDEM, bogie.AXLE_SPREAD, tractor.TANDEM_SPREAD) == (dims["E"], dims["F"], dims["D"])
    assert trailer.target_mass(45) * 1000 == pytest.approx(masses["semitrailer_45ft"], abs=1e-6)
    assert sheet["baseline_tractor"]["wheelbase_in"] == 242
