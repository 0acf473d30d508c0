"""Scenario numbers as data: the thermal conditions of the paper's computations and the standard
procedures (``scenarios/paper.toml``, shipped in the wheel as ``brake_model/_scenarios``).

The model classes hold no scenario numbers; the commands and the validation read them here, so
that each has one source. Values are SI after loading.
"""
from __future__ import annotations

import os
import tomllib
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

from brake_model.errors import DataFileError
from brake_model.units import KT, MFTLB, ZERO_C

SCHEMA = "brake-model/scenarios/1"


@dataclass(frozen=True)
class ThermalConditions:
    """Initial heat-stack temperature and enclosure temperature [K], combined cooling coefficient
    [W/(m^2 K)], constant deceleration [m/s^2]."""

    brake_temp: float
    enclosure_temp: float
    alpha: float
    decel: float
    description: str


@dataclass(frozen=True)
class RtoProcedure:
    """The actions after V1 [s from V1], the pedal application time [s], the CAS below which
    reverse returns to idle [m/s], the time limits [s], the stop speed [m/s] and the parking-brake
    hold checked after the stop [s]."""

    delay_throttle: float
    delay_brakes: float
    delay_spoilers: float
    delay_reverse: float
    pedal_time: float
    reverse_cancel_speed: float
    time_limit: float
    stop_speed: float
    hold_time: float
    description: str
    reverse_cancel_band: float = 5.0 * KT      #: the move from the detent to reverse idle, over this CAS [m/s]


def scenarios_dir() -> Path:
    """``$BRAKE_MODEL_SCENARIOS_DIR``, else the wheel's copy, else ``scenarios/`` of a checkout."""
    env = os.environ.get("BRAKE_MODEL_SCENARIOS_DIR")
    if env:
        return Path(env)
    shipped = Path(__file__).resolve().parent / "_scenarios"
    return shipped if shipped.is_dir() else Path(__file__).resolve().parent.parent / "scenarios"


@lru_cache(maxsize=None)
def _document() -> dict[str, Any]:
    path = scenarios_dir() / "paper.toml"
    try:
        raw = tomllib.loads(path.read_text())
    except (OSError, tomllib.TOMLDecodeError) as exc:
        raise DataFileError(f"{path}: cannot read the scenario data ({exc})") from None
    if raw.get("schema") != SCHEMA:
        raise DataFileError(f"{path}: schema = {raw.get('schema')!r}, expected {SCHEMA!r}")
    return raw


def _table(kind: str, name: str, keys: tuple[str, ...], optional: tuple[str, ...] = ()) -> dict[str, Any]:
    doc = _document()
    table = doc.get(kind, {}).get(name)
    if not isinstance(table, dict):
        raise DataFileError(f"scenario data has no [{kind}.{name}]")
    unknown = sorted(set(table) - set(keys) - set(optional) - {"description"})
    missing = [k for k in keys if k not in table]
    if unknown or missing:
        raise DataFileError(f"[{kind}.{name}]: " + (f"unknown key {unknown[0]}" if unknown else f"missing key {missing[0]}"))
    return table


def thermal_conditions(name: str = "figure7") -> ThermalConditions:
    """The named thermal conditions (default: the paper's Figures 7-8 and Table 3)."""
    t = _table("thermal", name, ("brake_temp_c", "enclosure_temp_c", "alpha_w_m2k", "decel_mps2"))
    return ThermalConditions(brake_temp=t["brake_temp_c"] + ZERO_C, enclosure_temp=t["enclosure_temp_c"] + ZERO_C,
                             alpha=float(t["alpha_w_m2k"]), decel=float(t["decel_mps2"]),
                             description=t.get("description", ""))


def rto_procedure(name: str = "rto") -> RtoProcedure:
    """The named RTO procedure (default: the standard one)."""
    keys = ("delay_throttle_s", "delay_brakes_s", "delay_spoilers_s", "delay_reverse_s", "pedal_time_s",
            "reverse_cancel_kcas", "reverse_cancel_band_kt", "time_limit_s", "stop_speed_kt", "hold_time_s")
    t = _table("procedure", name, keys)
    return RtoProcedure(delay_throttle=float(t["delay_throttle_s"]), delay_brakes=float(t["delay_brakes_s"]),
                        delay_spoilers=float(t["delay_spoilers_s"]), delay_reverse=float(t["delay_reverse_s"]),
                        pedal_time=float(t["pedal_time_s"]), reverse_cancel_speed=t["reverse_cancel_kcas"] * KT,
                        time_limit=float(t["time_limit_s"]), stop_speed=t["stop_speed_kt"] * KT,
                        hold_time=float(t["hold_time_s"]), description=t.get("description", ""),
                        reverse_cancel_band=t["reverse_cancel_band_kt"] * KT)


def case(name: str) -> dict[str, Any]:
    """The numbers of a named case of the paper (``[case.NAME]``, unit-suffixed keys as in the file)."""
    doc = _document()
    table = doc.get("case", {}).get(name)
    if not isinstance(table, dict):
        raise DataFileError(f"scenario data has no [case.{name}]")
    return {k: v for k, v in table.items() if k != "description"}


@dataclass(frozen=True)
class LandingProcedure:
    """The actions after the touchdown: reverse selected after delay_reverse [s], the pedal
    application time [s], reverse back to idle at reverse_cancel_speed [m/s] over cancel_band [m/s]."""

    delay_reverse: float
    pedal_time: float
    reverse_cancel_speed: float
    cancel_band: float
    description: str


def landing_procedure(name: str = "landing") -> LandingProcedure:
    """The named landing procedure (default: the standard one)."""
    t = _table("procedure", name, ("delay_reverse_s", "pedal_time_s", "reverse_cancel_kias", "reverse_cancel_band_kt"))
    return LandingProcedure(delay_reverse=float(t["delay_reverse_s"]), pedal_time=float(t["pedal_time_s"]),
                            reverse_cancel_speed=t["reverse_cancel_kias"] * KT, cancel_band=t["reverse_cancel_band_kt"] * KT,
                            description=t.get("description", ""))


@dataclass(frozen=True)
class ScheduleGrid:
    """The brake cooling schedule's grid and conditions (SI: K, m, m/s, s; energies [J])."""

    oat: tuple[float, ...]
    pressure_altitude: tuple[float, ...]
    brakes_on_cas: tuple[float, ...]
    lowest_mass_fraction: float
    mass_points: int
    reference_energy: tuple[float, ...]
    cooling_energy: tuple[float, ...]
    ground_oat: float
    ground_pressure_altitude: float
    worst_oat: float
    gear_down_cas: float
    gear_down_pressure_altitude: float
    soak_time: float
    taxi_speed: float
    touchdown_below_vref: tuple[float, ...]
    description: str
    #: the table's masses [kg], in place of lowest_mass_fraction and mass_points (empty: from those)
    mass: tuple[float, ...] = ()
    #: how a refusal of a changed key names it ("grid." for a dict, "FILE: " for a grid file)
    where: str = "grid."
    #: the brakes' wear fraction the schedule is made for [-] (0 new, 1 fully worn): its stops', its
    #: cooling's and its zones' heat sink (the caution zone's is at least the physics set's own)
    wear: float = 0.0


#: the [schedule.NAME] keys that hold a list (an axis); the others hold one number
SCHEDULE_LISTS = ("oat_c", "pressure_altitude_ft", "brakes_on_kias", "reference_energy_mftlb", "cooling_energy_mftlb",
                  "touchdown_below_vref_kt", "mass_kg")


def _form_problem(key: str, v: Any) -> str:
    """What a [schedule.NAME] value should be when it is not ("": it is): a non-empty list of
    finite numbers, a whole number of at least 2 (mass_points) or a finite number (its range
    checked by brake_model.apps.schedule_grid, as a grid file's)."""
    import math

    def number(x: Any) -> bool:
        return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)
    if key in SCHEDULE_LISTS:
        return "" if isinstance(v, list) and v and all(number(x) for x in v) else "a non-empty list of numbers"
    if key == "mass_points":
        return "" if isinstance(v, int) and not isinstance(v, bool) and v >= 2 else "a whole number of at least 2"
    return "" if number(v) else "a number"


def schedule_table(name: str = "cooling") -> dict[str, Any]:
    """The named [schedule.NAME] table of the scenario data as it is written (its values unchecked)."""
    return dict(_table("schedule", name, SCHEDULE_KEYS, SCHEDULE_OPTIONAL))


#: the keys of a [schedule.NAME] table (brake_model.apps.schedule_grid checks a change of each)
SCHEDULE_KEYS = ("oat_c", "pressure_altitude_ft", "brakes_on_kias", "lowest_mass_fraction", "mass_points",
                 "reference_energy_mftlb", "cooling_energy_mftlb", "ground_oat_c", "worst_oat_c", "gear_down_kias",
                 "gear_down_pressure_altitude_ft", "soak_time_min", "taxi_speed_kt", "touchdown_below_vref_kt")
#: the keys a [schedule.NAME] table may leave out (the shipped one leaves out mass_kg; a scenario
#: folder from before 0.5.0 has no ground_pressure_altitude_ft: sea level)
SCHEDULE_OPTIONAL = ("mass_kg", "ground_pressure_altitude_ft")


def schedule_grid(name: str = "cooling", changes: dict[str, Any] | None = None, origin: str = "",
                  where: str = "grid.") -> ScheduleGrid:
    """The named cooling-schedule grid (default: the QRH layout), with ``changes`` (checked values
    of its keys, in their units: :func:`brake_model.apps.schedule_grid.grid_from`) over it and
    ``origin`` (where they come from) added to its description."""
    from brake_model.units import FT
    t = schedule_table(name)
    for key, v in t.items():
        want = "" if key == "description" else _form_problem(key, v)
        if want:
            raise DataFileError(f"{scenarios_dir() / 'paper.toml'}: [schedule.{name}] {key} = {v!r} is not {want}")
    if t["worst_oat_c"] < t["ground_oat_c"]:     # the folder's own table (grid_from checks the changes)
        raise DataFileError(f"{scenarios_dir() / 'paper.toml'}: [schedule.{name}] worst_oat_c = {t['worst_oat_c']:g} C "
                            f"is below ground_oat_c = {t['ground_oat_c']:g} C: the caution zone's hottest day is no "
                            "colder than the melt zone's and the ground cooling's day")
    if changes:
        t.update(changes)
        t["description"] = f"{t.get('description', '')} ({origin})" if origin else t.get("description", "")
    mftlb = MFTLB
    return ScheduleGrid(oat=tuple(v + ZERO_C for v in t["oat_c"]), pressure_altitude=tuple(v * FT for v in t["pressure_altitude_ft"]),
                        brakes_on_cas=tuple(v * KT for v in t["brakes_on_kias"]),
                        lowest_mass_fraction=float(t["lowest_mass_fraction"]), mass_points=int(t["mass_points"]),
                        reference_energy=tuple(v * mftlb for v in t["reference_energy_mftlb"]),
                        cooling_energy=tuple(v * mftlb for v in t["cooling_energy_mftlb"]),
                        ground_oat=t["ground_oat_c"] + ZERO_C,
                        ground_pressure_altitude=t.get("ground_pressure_altitude_ft", 0.0) * FT,
                        worst_oat=t["worst_oat_c"] + ZERO_C,
                        gear_down_cas=t["gear_down_kias"] * KT, gear_down_pressure_altitude=t["gear_down_pressure_altitude_ft"] * FT,
                        soak_time=t["soak_time_min"] * 60.0, taxi_speed=t["taxi_speed_kt"] * KT,
                        touchdown_below_vref=tuple(v * KT for v in t["touchdown_below_vref_kt"]),
                        description=t.get("description", ""), mass=tuple(float(v) for v in t.get("mass_kg", ())),
                        where=where)
