"""The one vocabulary of the command line and the sweep configs: every input quantity with its name
(the unit in the name), its help text, its unit and its physical validity range, shared by every
command and by ``brake-model sweep`` (a config's ``oat_c`` is the flag ``--oat-c``).

The ranges are those of the airplanes and airports this tool is for (transport-category takeoffs
and landings); a value outside is refused at the edge, in the user's unit, before any
computation: exit status 2 and one line naming the flag, the value as typed, its unit and the
range. The Python API (:mod:`brake_model.api`) takes the same names as keywords, checks them
against the same ranges and converts them to SI; the models keep their own SI checks.
"""
from __future__ import annotations

import argparse
import math
from dataclasses import dataclass
from typing import Any, Callable

from brake_model.units import FT, KT, MJ, ZERO_C


@dataclass(frozen=True)
class Quantity:
    """An input: help text, unit (as typed), range [lo, hi] (``lo_open``: lo excluded), the reason
    for the range, and the conversion of the typed value to SI."""

    help: str
    unit: str
    lo: float
    hi: float
    why: str
    to_si: Callable[[float], float] = float
    lo_open: bool = False
    integer: bool = False

    def range_text(self) -> str:
        return f"{'(' if self.lo_open else '['}{self.lo:g}, {self.hi:g}]{self.suffix()}"

    def suffix(self) -> str:
        return "" if self.unit == "-" else f" {self.unit}"

    def problem(self, v: float) -> str | None:
        """Why ``v`` is refused, or None."""
        if not math.isfinite(v):
            return f"not a finite number: give one in {self.range_text()} ({self.why})"
        if self.integer and not float(v).is_integer():
            return f"not a whole number: give one in {self.range_text()}"
        if v < self.lo or v > self.hi or (self.lo_open and v == self.lo):
            return f"outside {self.range_text()} ({self.why})"
        return None


def _c(v: float) -> float:
    return v + ZERO_C


_MASS = "airplane masses (the heaviest, the An-225, is 640 t)"
_SPEED_GS = ("ground speeds of a transport airplane's stop, a hot and high airport with a tailwind included; "
             "below 1 kt nothing is a stop")
_KCAS = "takeoff decision speeds of transport airplanes"

#: name (as in a sweep config; the flag is "--" + name with hyphens) -> the quantity
QUANTITIES: dict[str, Quantity] = {
    "mass_kg": Quantity("airplane mass", "kg", 1_000.0, 700_000.0, _MASS),
    "landing_mass_kg": Quantity("mass at the landing", "kg", 1_000.0, 700_000.0, _MASS),
    "takeoff_mass_kg": Quantity("mass at the takeoff", "kg", 1_000.0, 700_000.0, _MASS),
    "pressure_altitude_ft": Quantity("airport pressure altitude", "ft", -2_000.0, 15_000.0,
                                     "airport elevations: the highest is 14,472 ft", lambda v: v * FT),
    "oat_c": Quantity("outside air temperature", "C", -60.0, 60.0, "surface air temperatures at airports", _c),
    "brake_ambient_c": Quantity("air around the heat stacks, when not the outside air (the wheel well after a "
                                "stop; the paper's Figure 9 uses 100 C)", "C", -60.0, 300.0,
                                "from the coldest day to a hot wheel well", _c),
    "brake_temp_c": Quantity("heat-stack temperature at brakes on (rto: at brake release)", "C", -60.0, 1_000.0,
                             "from the coldest day to a stack far beyond its limits", _c),
    "takeoff_limit_c": Quantity("highest brake temperature allowed at the takeoff (best-estimate: the sensor's "
                                "reading and its peak to come; paper: the heat stack)", "C", -60.0, 1_000.0,
                                "from the coldest day to a stack far beyond its limits", _c),
    "target_temp_c": Quantity("temperature to cool to", "C", -60.0, 1_000.0,
                              "from the coldest day to a stack far beyond its limits", _c),
    "wind_kt": Quantity("headwind component (negative: tailwind)", "kt", -30.0, 60.0,
                        "takeoffs are not made in stronger winds", lambda v: v * KT),
    "slope_pct": Quantity("runway gradient (positive: uphill)", "%", -3.0, 3.0,
                          "runway gradients; certification allows 2 %", lambda v: v / 100.0),
    "slope_length_ft": Quantity("length the gradient acts over", "ft", 0.0, 20_000.0, "runway lengths",
                                lambda v: v * FT, lo_open=True),
    "wear": Quantity("brake wear fraction (0 new, 1 fully worn)", "-", 0.0, 1.0, "a fraction"),
    "v1_kcas": Quantity("decision speed V1", "KCAS", 60.0, 200.0, _KCAS, lambda v: v * KT),
    "vef_kcas": Quantity("engine-failure speed", "KCAS", 40.0, 200.0, _KCAS, lambda v: v * KT),
    "start_speed_kcas": Quantity("start rolling steadily at this speed (no engine failure)", "KCAS", 10.0, 200.0,
                                 _KCAS, lambda v: v * KT),
    "brakes_on_gs_kt": Quantity("ground speed at brakes on", "kt", 1.0, 250.0, _SPEED_GS, lambda v: v * KT),
    "brakes_on_gs_mps": Quantity("ground speed at brakes on", "m/s", 0.5, 130.0, _SPEED_GS),
    "touchdown_kias": Quantity("indicated airspeed at the touchdown (taken as calibrated: no position error)", "KIAS",
                               60.0, 220.0, "touchdown speeds of transport airplanes, a flapless landing included",
                               lambda v: v * KT),
    "decel_mps2": Quantity("deceleration (autobrake target, or the constant one of the analytic stop)", "m/s^2",
                           0.3, 8.0, "from a gentle taxi stop to about 0.8 g, the most tires give"),
    "h_w_m2k": Quantity("combined convection and radiation coefficient of the heat stack", "W/(m^2 K)", 0.0,
                        2_000.0, "forced air convection stays below this"),
    "sigma": Quantity("density ratio (overrides the atmosphere)", "-", 0.5, 1.5,
                      "airports from -2,000 ft at -60 C to 15,000 ft at +60 C"),
    "taxi_energy_mj": Quantity("energy the brakes took while taxiing", "MJ", 0.0, 200.0,
                               "far beyond any taxi", lambda v: v * MJ),
    "headwind_factor": Quantity("share of a headwind credited (FAR 25.105: 0.5)", "-", 0.0, 1.0, "a share"),
    "tailwind_factor": Quantity("factor on a tailwind (FAR 25.105: 1.5)", "-", 1.0, 3.0, "at least the wind"),
    "fuel_kg": Quantity("fuel on board (part of the mass)", "kg", 0.0, 400_000.0, "fuel capacities"),
    "cg_main_share": Quantity("static share of the weight on the main gear (places the CG)", "-", 0.8, 0.97,
                              "the CG range of transport airplanes"),
    "turnaround_min": Quantity("time on the ground between the stops", "min", 0.0, 1_440.0, "a day",
                               lambda v: v * 60.0),
    "taxi_stops_in": Quantity("taxi stops after the landing", "-", 0.0, 100.0, "taxi stops", int, integer=True),
    "taxi_stops_out": Quantity("taxi stops before the takeoff", "-", 0.0, 100.0, "taxi stops", int, integer=True),
    "d_per_s": Quantity("cooling decay constant D", "1/s", 1e-6, 1.0,
                        "from a time constant of a second to one of eleven days"),
}


def flag_name(name: str) -> str:
    return "--" + name.replace("_", "-")


def parse(name: str) -> Callable[[str], Any]:
    """argparse type for the quantity ``name``: the typed number (in the flag's unit, as the
    Python API takes it), or a one-line refusal that names the value as typed, its unit and the
    range."""
    q, flag = QUANTITIES[name], flag_name(name)

    def conv(text: str) -> Any:
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{flag} = {text!r} is not a number: give one in {q.range_text()}"
                                             f" ({q.why})") from None
        if math.isinf(v) and not any(w in text.lower() for w in ("inf", "nan")):
            # a finite number typed too large for a float (1e400): out of the range, not 'not finite'
            raise argparse.ArgumentTypeError(f"{flag} = {text}{q.suffix()} is outside {q.range_text()} ({q.why})")
        why = q.problem(v)
        if why:
            raise argparse.ArgumentTypeError(f"{flag} = {text}{q.suffix()} is {why}")
        return int(v) if q.integer else v
    conv.__name__ = name       # argparse names the type in some messages
    return conv


def add(parser: Any, name: str, default: Any = None, help: str | None = None,
        required: bool = False, default_text: str | None = None) -> None:
    """Add the flag of quantity ``name`` with its help, unit, range and default (in the flag's
    unit); the parsed value is the number as typed, under the quantity's name (``--oat-c`` gives
    ``args.oat_c``), the Python API's keyword, which converts it to SI."""
    q = QUANTITIES[name]
    text = help or q.help
    shown = default_text if default_text is not None else ("" if default is None else f"{default:g}")
    parts = [f"{text} [{q.unit}], {q.range_text()}"]
    if required:
        parts.append("required")
    elif shown:
        parts.append(f"default {shown}")
    parser.add_argument(flag_name(name), dest=name, type=parse(name), default=default, required=required,
                        help="; ".join(parts).replace("%", "%%"), metavar=_METAVAR.get(q.unit, "X"))  # argparse formats help with %


_METAVAR = {"kg": "KG", "ft": "FT", "C": "C", "kt": "KT", "KCAS": "KCAS", "KIAS": "KIAS", "%": "PCT", "m/s": "MPS",
            "m/s^2": "MPS2", "W/(m^2 K)": "W_M2K", "MJ": "MJ", "min": "MIN", "1/s": "PER_S"}


# ----------------------------------------------------------------------------- column names
#: the unit a result column's name ends in (report columns, history columns, sweep datasets)
COLUMN_UNITS = {"_s": "s", "_m": "m", "_ft": "ft", "_kt": "kt", "_keas": "KEAS", "_kcas": "KCAS", "_ktas": "KTAS",
                "_kias": "KIAS", "_mps": "m/s", "_mps2": "m/s^2", "_n": "N", "_j": "J", "_mj": "MJ", "_mftlb": "Mft-lb",
                "_c": "C", "_k": "K", "_pa": "Pa", "_psi": "psi", "_kg": "kg", "_radps": "rad/s", "_w": "W",
                "_pct": "%", "_min": "min", "_per_s": "1/s", "_m2k": "W/(m^2 K)", "_m2": "m^2", "_j_k": "J/K", "_norm": "-",
                "_ratio": "-", "_coeff": "-", "_mftlb_per_mile": "Mft-lb/mile", "_bytes": "bytes"}
#: result columns without a unit suffix: dimensionless, or text
DIMENSIONLESS = {"sigma", "max_slip", "wear", "slip", "biot", "iterations", "energy_balance_rel_error",
                 "headwind_factor", "tailwind_factor", "cg_main_share", "case_id", "steps", "indicated_peak_btms",
                 "indicated_btms_at_takeoff"}


def unit_of(column: str) -> str:
    """The unit a column's name states ("-" when it states none)."""
    for suffix, unit in sorted(COLUMN_UNITS.items(), key=lambda kv: -len(kv[0])):
        if column.endswith(suffix):
            return unit
    return "-"


def check_workers(workers: int | None, allow_many: bool = False, many_flag: bool = False) -> None:
    """``workers``: local worker processes, a whole number from 1 to 4 per core of this machine (up
    to 256 with ``allow_many``); ``many_flag`` names allow_many_workers in the refusal (the
    functions that have it). In the API's keywords: the command line names its flags."""
    import numbers
    import os
    from brake_model.errors import ParameterError, Shown
    cores = os.cpu_count() or 1
    top = 256 if allow_many else 4 * cores
    if workers is None:
        return
    if isinstance(workers, bool) or not isinstance(workers, numbers.Integral):
        raise ParameterError("workers", workers if isinstance(workers, str) else Shown(workers), "-",
                             f"a whole number in [1, {top}]")
    if not 1 <= workers <= top:
        raise ParameterError("workers", int(workers), "-", f"[1, {top}]", f"4 per core on this machine "
                             f"({cores} cores)" + ("; allow_many_workers allows up to 256" if many_flag else ""))


def mass_range(ac: Any) -> tuple[float, float, str]:
    """The masses [kg] the airplane can have, from its operating empty mass to 1.5 x its MSTOW,
    and that rule in words (a check of the inputs: not a use of the fields, params.tracking)."""
    from brake_model.params.sections import MASS_OVER_MSTOW
    from brake_model.params.tracking import unrecorded
    with unrecorded():
        a = ac.airplane
        return (a.operating_empty_mass, MASS_OVER_MSTOW * a.mstow,
                f"from the {ac.label}'s operating empty mass to {MASS_OVER_MSTOW:g} x its MSTOW")


def brakes_on_temp_limit(ac: Any) -> float | None:
    """The heat-stack temperature [K] the brakes must be below at brakes-on: the limit V_MBE is
    derived from (brakes that hot have no energy left to absorb); None without heat-stack data or
    design MBE. A check of the inputs: not a use of the fields (params.tracking)."""
    from brake_model.errors import DataFileError
    from brake_model.params.tracking import unrecorded
    if ac.heat_stack is None:
        return None
    try:
        with unrecorded():
            return float(ac.max_heat_stack_temp)
    except DataFileError:
        return None


def surface_oat_problem(surf: Any, name: str, oat: float | None, pressure_altitude: float) -> tuple | None:
    """(value [C], unit, valid, why) of an OAT [K] (None: ISA at ``pressure_altitude`` [m]) warmer
    than the surface's ``highest_oat``, or None: a compacted snow cannot lie on a runway in that air."""
    if surf.highest_oat is None:
        return None
    from brake_model.laws.atmosphere import isa_temperature
    t = float(isa_temperature(pressure_altitude)) if oat is None else oat
    if t <= surf.highest_oat:
        return None
    return (round(t - ZERO_C, 6), "C", f"<= {surf.highest_oat - ZERO_C:g}",
            f"the surface {name} is defined at {surf.highest_oat - ZERO_C:g} C and colder"
            + ("; none given: the ISA day there" if oat is None else "")
            + ("; warmer compacted snow is the surface snow" if name == "compacted-snow-cold" else ""))


def surface_sets_text(ac: Any) -> str:
    """Whose tire curves these are, and what the other physics set adds (a refusal's reason)."""
    from brake_model.errors import BrakeModelError
    from brake_model.params import load_aircraft
    text = f"the {ac.label}'s tire curves in the {ac.physics.name} set"
    if ac.physics.name != "paper":
        return text
    try:
        other = load_aircraft(str(ac.path), physics="best-estimate")     # (its variants share the curves)
    except BrakeModelError:
        return text
    more = sorted(set(other.tire.surfaces) - set(ac.tire.surfaces))     # type: ignore[union-attr]
    return text + (f"; the best-estimate set adds {', '.join(more)}" if more else "")


def surface_note(ac: Any, surface: str) -> str | None:
    """What a result on a contaminated runway leaves out, in words (None on a dry or wet one)."""
    law = ac.tire.surface(surface).speed_law
    if law not in ("wheel-braking", "deep-contaminant"):
        return None
    return (f"on a contaminated runway, {surface}: FAA AC 25-31's wheel braking coefficients; the contaminant's "
            "displacement and spray drag are not modelled, so an acceleration is optimistic and the brakes take "
            "more of a stop")
