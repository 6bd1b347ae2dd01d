"""Crash-test conditions as data (recipes/tests/*.json, rigkit.recipes.test_conditions).

The shipped files must say what the reference sheets (../shared/reference,
from the seed report) say of each test: speed and angle exactly, the barrier,
and the report's friction 0.2 vehicle-barrier and 0.65 tyre-barrier; a bad
file is refused with its name and the field.
"""
from __future__ import annotations

import json

import pytest

from rigkit.recipes import test_conditions as tc


def test_both_report_tests_are_shipped():
    assert tc.available() == ["7069-13", "TL5CMB-2"]


@pytest.mark.parametrize("name", ["TL5CMB-2", "7069-13"])
def test_conditions_match_the_reference_sheets(reference, name):
    sheet = json.loads((reference / "vehicles.json").read_text())[f"{name}_test_vehicle"]["impact"]
    t = tc.load(name)
    assert (t.speed_kmh, t.angle_deg) == (sheet["speed_kmh"], sheet["angle_deg"])
    assert (t.vehicle_barrier_friction, t.tire_barrier_friction) == (0.2, 0.65)  # seed report, Chapter 3
    assert f"{t.barrier['height_mm'] / 25.4:.0f}-in" in sheet["barrier"]  # 42-in barriers
    assert t.vehicle_sheet == name and t.accelerometers[0].model_id == 14  # the tractor CG, for occupant risk
    assert t.speed_mm_s == pytest.approx(t.speed_kmh / 3.6 * 1000)


def test_7069_13_impact_point_is_24_ft_from_the_upstream_end(reference):
    sheet = json.loads((reference / "vehicles.json").read_text())["7069-13_test_vehicle"]["impact"]
    assert "impact 24 ft from upstream end" in sheet["barrier"]
    assert tc.load("7069-13").impact_point_from_upstream_m == pytest.approx(24 * 0.3048, abs=0.01)


def test_what_the_report_does_not_give_is_null_with_a_note():
    t = tc.load("TL5CMB-2")
    assert t.impact_point_from_upstream_m is None and "does not give" in t.notes["impact_point_note"]
    assert t.start_upstream_m == 4.7


def test_a_users_file_loads_by_path_and_bad_ones_name_the_field(tmp_path):
    good = json.loads((tc.TESTS / "7069-13.json").read_text())
    good["name"] = "my TL-4"
    (tmp_path / "mine.json").write_text(json.dumps(good))
    assert tc.load(tmp_path / "mine.json").name == "my TL-4"
    for field, value, message in [("angle_deg", 95, "field 'angle_deg' = 95 is outside (0, 90)"),
                                  ("speed_kmh", "fast", "field 'speed_kmh' must be a number"),
                                  ("impact_point_from_upstream_m", 40.0, "field .impact_point_from_upstream_m. = 40 is beyond the barrier.s length 30 m")]:
        bad = dict(good, **{field: value})
        (tmp_path / "bad.json").write_text(json.dumps(bad))
        with pytest.raises(tc.TestConditionError, match="bad.json: " + message.replace("(", r"\(").replace(")", r"\)")):
            tc.load(tmp_path / "bad.json")
    bad = dict(good, friction={"vehicle_barrier": 0.2})
    (tmp_path / "bad.json").write_text(json.dumps(bad))
    with pytest.raises(tc.TestConditionError, match="friction: field 'tire_barrier' is missing"):
        tc.load(tmp_path / "bad.json")
    (tmp_path / "broken.json").write_text("{\n  \"name\": \n")
    with pytest.raises(tc.TestConditionError, match=r"broken.json:3:\d+: not valid JSON"):
        tc.load(tmp_path / "broken.json")
    with pytest.raises(tc.TestConditionError, match="no test called 'TL9'"):
        tc.load("TL9")
