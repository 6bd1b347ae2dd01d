"""Crash-test conditions as data: what `rigkit verify-variant --test NAME`
places a variant against (recipes/tests/*.json, one file per test).

Each file gives, from the seed report's chapters on the test:
  speed_kmh, angle_deg           the impact speed and angle;
  barrier                        kind, height_mm, length_m, how it is modelled;
  impact_point_from_upstream_m   where along the barrier the vehicle strikes
                                 (null where the report does not say);
  start_upstream_m               how far upstream the report's FE run started
                                 (null where it does not say);
  friction                       vehicle_barrier and tire_barrier coefficients;
  vehicle_sheet                  the recipes/sheets entry of the test vehicle;
  total_mass_kg                  the test vehicle's mass;
  accelerometers                 the FE model's accelerometers that matter,
                                 each {model_id, where, use}.
Keys ending in _note (and "source") say where a value comes from, or why it
is missing. Users add their own tests as files of the same shape and load
them by path.

    from rigkit.recipes.test_conditions import load, available
    tl5 = load("TL5CMB-2")            # or load("my_tests/TL4.json")
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from rigkit._json_file import load_json

TESTS = Path(__file__).resolve().parent / "tests"


class TestConditionError(ValueError):
    """A test-conditions file that cannot be used; names the file and the field."""


@dataclass(frozen=True)
class Accelerometer:
    model_id: int
    where: str
    use: str


@dataclass(frozen=True)
class TestConditions:
    name: str
    source: str
    speed_kmh: float
    angle_deg: float
    barrier: dict
    impact_point_from_upstream_m: float | None
    start_upstream_m: float | None
    vehicle_barrier_friction: float
    tire_barrier_friction: float
    vehicle_sheet: str
    total_mass_kg: float
    accelerometers: tuple[Accelerometer, ...]
    notes: dict

    @property
    def speed_mm_s(self) -> float:
        """The impact speed in mm/s (the reference models' units)."""
        return self.speed_kmh * 1e6 / 3600.0


def available() -> list[str]:
    """The names of the tests shipped with rigkit."""
    return sorted(p.stem for p in TESTS.glob("*.json"))


def _number(data: dict, key: str, where: str, low: float, high: float, *, nullable: bool = False,
            closed_low: bool = False) -> float | None:
    if key not in data:
        raise TestConditionError(f"{where}: field '{key}' is missing")
    value = data[key]
    if value is None and nullable:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise TestConditionError(f"{where}: field '{key}' must be a number, not {value!r}")
    ok = (low <= value if closed_low else low < value) and value < high
    if not ok:
        interval = f"{'[' if closed_low else '('}{low:g}, {high:g})"
        raise TestConditionError(f"{where}: field '{key}' = {value:g} is outside {interval}")
    return float(value)


def _text(data: dict, key: str, where: str) -> str:
    value = data.get(key)
    if not isinstance(value, str) or not value.strip():
        raise TestConditionError(f"{where}: field '{key}' must be a non-empty text")
    return value


def parse(data: dict, where: str) -> TestConditions:
    """The conditions of one file's JSON object; TestConditionError names `where` and the field."""
    if not isinstance(data, dict):
        raise TestConditionError(f"{where}: the file must hold one JSON object")
    barrier = data.get("barrier")
    if not isinstance(barrier, dict):
        raise TestConditionError(f"{where}: field 'barrier' must be an object (kind, height_mm, length_m)")
    _text(barrier, "kind", f"{where}: barrier")
    _number(barrier, "height_mm", f"{where}: barrier", 0, 1e4)
    _number(barrier, "length_m", f"{where}: barrier", 0, 1e4)
    friction = data.get("friction")
    if not isinstance(friction, dict):
        raise TestConditionError(f"{where}: field 'friction' must be an object (vehicle_barrier, tire_barrier)")
    accelerometers = data.get("accelerometers")
    if not isinstance(accelerometers, list):
        raise TestConditionError(f"{where}: field 'accelerometers' must be a list")
    found = []
    for k, a in enumerate(accelerometers):
        here = f"{where}: accelerometers[{k}]"
        if not isinstance(a, dict):
            raise TestConditionError(f"{here} must be an object (model_id, where, use)")
        mid = a.get("model_id")
        if isinstance(mid, bool) or not isinstance(mid, int) or mid <= 0:
            raise TestConditionError(f"{here}: field 'model_id' must be a positive integer, not {mid!r}")
        found.append(Accelerometer(mid, _text(a, "where", here), _text(a, "use", here)))
    length = barrier["length_m"]
    impact = _number(data, "impact_point_from_upstream_m", where, 0, 1e4, nullable=True, closed_low=True)
    if impact is not None and impact > length:
        raise TestConditionError(f"{where}: field 'impact_point_from_upstream_m' = {impact:g} is beyond the barrier's "
                                 f"length {length:g} m")
    return TestConditions(
        name=_text(data, "name", where), source=_text(data, "source", where),
        speed_kmh=_number(data, "speed_kmh", where, 0, 300), angle_deg=_number(data, "angle_deg", where, 0, 90),
        barrier=dict(barrier), impact_point_from_upstream_m=impact,
        start_upstream_m=_number(data, "start_upstream_m", where, 0, 1e3, nullable=True, closed_low=True),
        vehicle_barrier_friction=_number(friction, "vehicle_barrier", f"{where}: friction", 0, 2, closed_low=True),
        tire_barrier_friction=_number(friction, "tire_barrier", f"{where}: friction", 0, 2, closed_low=True),
        vehicle_sheet=_text(data, "vehicle_sheet", where), total_mass_kg=_number(data, "total_mass_kg", where, 0, 1e6),
        accelerometers=tuple(found),
        notes={k: v for k, v in data.items() if k.endswith("_note")})


def load(name_or_path: str | Path) -> TestConditions:
    """A shipped test by name (available()), or a user's file by path."""
    path = Path(name_or_path)
    if not path.suffix:
        path = TESTS / f"{name_or_path}.json"
        if not path.is_file():
            raise TestConditionError(f"no test called {name_or_path!r}; rigkit has {', '.join(available())}, "
                                     "or give the path of a file of the same shape")
    return parse(load_json(path, TestConditionError), str(path))
