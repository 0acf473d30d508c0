"""Another grid for the brake cooling schedule: a TOML file, or a dict, of some of the shipped
grid's keys (``scenarios/paper.toml [schedule.cooling]``, each name ending in its unit), the rest
kept. Every value is checked in one line naming the key, the value, its unit and the valid range;
a key the grid does not have is refused with the keys it has. A table's axis (the OATs, altitudes,
brakes-on speeds, the reference and cooling energies) rises strictly; a list holds 1 to 16 entries.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from brake_model.units import ZERO_C
from brake_model.errors import KeywordError, ParameterError, Shown
from brake_model.scenarios import ScheduleGrid, schedule_grid


@dataclass(frozen=True)
class _Key:
    what: str                     #: what the key sets
    unit: str
    lo: float
    hi: float
    why: str                      #: what the range covers
    form: str = "number"          #: "number", "whole", "axis" (a rising list) or "list"


def _quantity(what: str, name: str, form: str = "number") -> _Key:
    """A key whose range is the command line's quantity ``name`` (brake_model.apps.flags)."""
    from brake_model.apps.flags import QUANTITIES
    q = QUANTITIES[name]
    return _Key(what, q.unit, q.lo, q.hi, q.why, form)


_ENERGY = "brake energies per brake of transport airplanes"
#: the grid's keys, as the shipped table names them
GRID_KEYS: dict[str, _Key] = {
    "oat_c": _quantity("the reference table's OATs", "oat_c", "axis"),
    "pressure_altitude_ft": _quantity("its airport pressure altitudes", "pressure_altitude_ft", "axis"),
    "brakes_on_kias": _Key("its brakes-on speeds", "KIAS", 40.0, 200.0,
                           "brakes-on speeds of transport RTOs: 200 KIAS at 15,000 ft and 60 C is a 284-kt ground speed",
                           "axis"),
    "lowest_mass_fraction": _Key("the lightest mass, a share of the MSTOW (never below the empty mass)", "-", 0.1, 0.95,
                                 "from a tenth of the MSTOW to near it"),
    "mass_points": _Key("masses from the lightest to the MSTOW", "-", 2.0, 40.0, "a table's rows", "whole"),
    "mass_kg": _quantity("the table's masses, in place of lowest_mass_fraction and mass_points (each from the "
                         "airplane's empty mass to 1.5 x its MSTOW)", "mass_kg", "axis"),
    "reference_energy_mftlb": _Key("the adjusted-energy table's columns", "Mft-lb", 0.5, 300.0, _ENERGY, "axis"),
    "cooling_energy_mftlb": _Key("the cooling table's event energies", "Mft-lb", 0.5, 300.0, _ENERGY, "axis"),
    "ground_oat_c": _quantity("the still air of the ground cooling", "oat_c"),
    "ground_pressure_altitude_ft": _quantity("the airport of the ground cooling and the zones", "pressure_altitude_ft"),
    "worst_oat_c": _quantity("the hottest day (the caution zone's worn brake)", "oat_c"),
    "gear_down_kias": _Key("the gear-down cooling's airspeed", "KIAS", 100.0, 300.0,
                           "gear-down speeds (the 737's gear limit is 270 KIAS)"),
    "gear_down_pressure_altitude_ft": _Key("the gear-down cooling's pressure altitude", "ft", 0.0, 20_000.0,
                                           "a gear-down flight after the takeoff"),
    "soak_time_min": _Key("the heat soak followed for the zones", "min", 30.0, 1_440.0,
                          "from the half hour of a heat soak's peak to a day"),
    "taxi_speed_kt": _Key("the taxi rule's speed", "kt", 5.0, 40.0, "taxi speeds"),
    "touchdown_below_vref_kt": _Key("the landings' touchdowns below VREF", "kt", 0.0, 20.0, "touchdowns below VREF",
                                    "list"),
}
MAX_ENTRIES = 16


def _in(k: _Key) -> str:
    return "" if k.unit == "-" else f" {k.unit}"


def _number(name: str, k: _Key, v: Any) -> float | int:
    rng = f"[{k.lo:g}, {k.hi:g}]"
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise ParameterError(name, Shown(v), "-", f"a number in {rng}{_in(k)}")
    if not math.isfinite(v) or not k.lo <= v <= k.hi:
        raise ParameterError(name, v, k.unit, rng, k.why)
    if k.form == "whole":
        if not float(v).is_integer():
            raise ParameterError(name, Shown(v), "-", f"a whole number in {rng}")
        return int(v)
    return float(v)


def _value(name: str, k: _Key, v: Any) -> Any:
    """A checked value: a number, or a list of 1 to 16 of them (an axis rising strictly)."""
    if k.form in ("number", "whole"):
        return _number(name, k, v)
    if not isinstance(v, (list, tuple)) or not 1 <= len(v) <= MAX_ENTRIES:
        raise ParameterError(name, Shown(v), "-", f"a list of 1 to {MAX_ENTRIES} numbers in [{k.lo:g}, {k.hi:g}]{_in(k)}")
    out = [_number(name, k, x) for x in v]
    if k.form == "axis" and any(b <= a for a, b in zip(out, out[1:])):
        raise ParameterError(name, Shown(v), "-", f"a strictly rising list (a table's axis, in {k.unit})")
    if len(set(out)) < len(out):
        raise ParameterError(name, Shown(v), "-", f"a list of different numbers (in {k.unit})")
    return out


def _changes(raw: Any, where: str) -> dict[str, Any]:
    if not isinstance(raw, dict) or not raw:
        raise ParameterError("grid", Shown(raw), "-", "at least one of the grid's keys: " + ", ".join(GRID_KEYS))
    for key in raw:
        if key not in GRID_KEYS:
            import difflib
            near = difflib.get_close_matches(str(key), list(GRID_KEYS), n=1)
            raise KeywordError(f"{where}{key}", "the schedule grid", "-", near[0] if near else "",
                               "its keys: " + ", ".join(GRID_KEYS))
    both = [k for k in ("lowest_mass_fraction", "mass_points") if k in raw]
    if "mass_kg" in raw and both:
        raise ParameterError(f"{where}{both[0]}", Shown(raw[both[0]]), "-", "not given with mass_kg",
                             "mass_kg names the table's masses itself")
    return {key: _value(f"{where}{key}", GRID_KEYS[key], v) for key, v in raw.items()}


def _check_folder() -> None:
    """The scenario folder's own grid (a copy named by BRAKE_MODEL_SCENARIOS_DIR may change it),
    each value checked as a grid file's, in one line naming the file, the table and the key."""
    from brake_model.scenarios import schedule_table, scenarios_dir
    where = f"{scenarios_dir() / 'paper.toml'}: [schedule.cooling] "
    for key, v in schedule_table().items():
        if key != "description":
            _value(f"{where}{key}", GRID_KEYS[key], v)


def grid_from(spec: Any) -> ScheduleGrid:
    """The schedule's grid: the shipped one (``spec`` None), a ScheduleGrid as it is, or the shipped
    one changed by ``spec``, a dict of its keys or the path of a TOML file of them (str or Path)."""
    if isinstance(spec, ScheduleGrid):
        return spec
    _check_folder()
    if spec is None:
        return schedule_grid()
    if isinstance(spec, (str, Path)):
        from brake_model.apps.sweep_config import read_toml
        path = Path(spec)
        if path.suffix != ".toml":
            raise ParameterError("grid", str(path), "-", "a .toml file of the schedule grid's keys")
        raw = read_toml(path, "grid")
        if set(raw) == {"schedule"} and isinstance(raw["schedule"], dict) and set(raw["schedule"]) == {"cooling"}:
            raw = raw["schedule"]["cooling"]        # the shipped table's header, copied with its keys
            raw.pop("description", None)
        if not raw:
            raise ParameterError("grid", str(path), "-", "a file of at least one of the grid's keys", "it is empty")
        where = f"{path}: "
        changes = _changes(raw, where)
        origin = f"changed by {path.name}"
    elif isinstance(spec, dict):
        where = "grid."
        changes, origin = _changes(spec, where), "changed by the caller"
    else:
        raise ParameterError("grid", Shown(spec), "-", "None, a dict of the schedule grid's keys or a .toml file's path")
    g = schedule_grid(changes=changes, origin=f"{origin}: {', '.join(changes)}", where=where)
    if g.worst_oat < g.ground_oat:      # else the caution zone (worn, hottest day) could start above the melt zone
        name = "worst_oat_c" if "worst_oat_c" in changes else "ground_oat_c"
        other = {"worst_oat_c": "ground_oat_c", "ground_oat_c": "worst_oat_c"}[name]
        value = {"worst_oat_c": g.worst_oat, "ground_oat_c": g.ground_oat}
        raise ParameterError(f"{where}{name}", round(value[name] - ZERO_C, 6), "C",
                             f"{'>=' if name == 'worst_oat_c' else '<='} {other} = {value[other] - ZERO_C:g}",
                             "the caution zone's hottest day is no colder than the melt zone's and the ground "
                             "cooling's day")
    return g

