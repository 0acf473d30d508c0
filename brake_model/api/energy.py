"""The paper's analytic relations: :func:`vmbe` (the maximum braking energy speed, Eq 18, with the
available energy of Eq 24) and :func:`cooling` (the cooling time of a heat stack, C12)."""
from __future__ import annotations

from typing import TYPE_CHECKING, Any

from brake_model.api import _inputs as inp
from brake_model.api._common import recorded, tracked
from brake_model.api.results import Result
from brake_model.errors import ParameterError
from brake_model.units import FT, KT, MJ, ZERO_C

if TYPE_CHECKING:
    from brake_model.params import AircraftParameters


def _check_taxi_energy(ac: AircraftParameters, wear: float, temp: float | None, taxi: float) -> None:
    """The taxi energy below what the brakes have left at their temperature (Eq 24: MBE - RBE)."""
    from brake_model.paper.analytic import energy_budget
    try:
        budget = energy_budget(ac, wear, temp)
    except ParameterError:
        return              # no budget to check against: the computation says why
    left = budget.mbe - budget.rbe
    if taxi >= left:
        raise ParameterError("taxi_energy_mj", round(taxi / MJ, 9), "MJ", f"< {left / MJ:.4g}",
                             "no brake energy is left for a rejected takeoff: the brakes at this temperature and "
                             "wear have only that much")


@recorded
def vmbe(aircraft: str | AircraftParameters, *, mass_kg: float, pressure_altitude_ft: float | None = None,
         oat_c: float | None = None, sigma: float | None = None, wind_kt: float = 0.0, headwind_factor: float = 0.5,
         tailwind_factor: float = 1.5, slope_pct: float = 0.0, slope_length_ft: float | None = None,
         wear: float = 0.0, brake_temp_c: float | None = None, taxi_energy_mj: float = 0.0,
         physics: str = "paper") -> Result:
    """V_MBE, Eq (18): the brakes-on speed whose kinetic energy the brakes can absorb, with density
    altitude, wind (FAR 25.105 factors) and slope (over ``slope_length_ft``), the available energy
    ABE = MBE - RBE - TBE (Eq 24) at the wear and the brakes-on temperature (None: the MBE's
    reference). ``sigma`` replaces the atmosphere (then no KCAS). Summary: the keys of
    ``brake-model vmbe --json``."""
    from brake_model.laws import atmosphere
    from brake_model.paper.analytic import vmbe_for

    def run() -> Result:
        ac = inp.airplane(aircraft, physics)
        mass, temp = inp.si("mass_kg", mass_kg), inp.si("brake_temp_c", brake_temp_c)
        inp.check_masses(ac, mass_kg=mass)
        inp.check_brakes_on_temp(ac, temp)
        slope, length = inp.si("slope_pct", slope_pct), inp.si("slope_length_ft", slope_length_ft)
        if slope != 0.0 and length is None:
            raise ParameterError("slope_length_ft", "(missing)", "ft", "> 0", "a runway slope needs the length it acts over")
        w, taxi = inp.si("wear", wear), inp.si("taxi_energy_mj", taxi_energy_mj)
        _check_taxi_energy(ac, w, temp, taxi)
        alt, oat, sig = inp.si("pressure_altitude_ft", pressure_altitude_ft), inp.si("oat_c", oat_c), inp.si("sigma", sigma)
        if sig is not None and (oat is not None or alt is not None):
            raise ParameterError("sigma", str(sigma), "-", "not given with oat_c or pressure_altitude_ft",
                                 "the density ratio replaces the atmosphere they give; without a pressure there is "
                                 "no KCAS")
        case = vmbe_for(ac, mass, pressure_altitude=0.0 if alt is None else alt, oat=oat, sigma=sig,
                        headwind=inp.si("wind_kt", wind_kt), slope=slope, braking_length=length or 0.0, wear=w,
                        brake_temp=temp, taxi_energy=taxi, headwind_factor=inp.si("headwind_factor", headwind_factor),
                        tailwind_factor=inp.si("tailwind_factor", tailwind_factor))
        r, b = case.result, case.budget
        if not float(r.eas) > 0.0:
            raise ParameterError("mass_kg", mass, "kg", "an energy the brakes can absorb",
                                 "no brakes-on speed meets the available energy: the taxi energy, the wind or the "
                                 "slope leave nothing for the stop")
        s = float(r.sigma)
        summary = {
            "aircraft": ac.label, "physics": ac.physics.name, "mass_kg": mass,
            "vmbe_keas": float(r.eas) / KT, "vmbe_ktas": float(r.tas) / KT, "vmbe_gs_kt": float(r.ground_speed) / KT,
            "vmbe_kcas": None if case.cas is None else case.cas / KT, "sigma": s,
            "density_altitude_ft": float(atmosphere.density_altitude(s)) / FT if 0.297 <= s <= 1.08 else None,
            "design_mbe_j": ac.airplane.design_mbe, "mbe_j": b.mbe, "residual_energy_j": b.rbe, "taxi_energy_j": b.tbe,
            "available_energy_j": b.abe,
            "brake_temp_limit_c": (ac.max_heat_stack_temp - ZERO_C) if ac.heat_stack is not None
            and ac.airplane.mbe_reference_brake_temp is not None else None,
        }
        return Result("vmbe", summary, f"V_MBE, {ac.display_name}, {mass:g} kg (Eq 18)")
    return tracked(run)


@recorded
def cooling(aircraft: str | AircraftParameters | None = None, *, brake_temp_c: float, target_temp_c: float,
            oat_c: float | None = None, brake_ambient_c: float | None = None, d_per_s: float | None = None,
            h_w_m2k: float | None = None, wear: float = 0.0, physics: str = "paper") -> Result:
    """The time a heat stack takes to cool from ``brake_temp_c`` to ``target_temp_c`` in air at
    ``brake_ambient_c`` (or the OAT), (C12): with the decay constant ``d_per_s``, or from the
    airplane's heat stack and the combined coefficient ``h_w_m2k`` (the enthalpy form where the
    specific heat varies). Summary: the keys of ``brake-model cooling --json``."""
    def run() -> Result:
        return _cooling(aircraft, inp.si("brake_temp_c", brake_temp_c), inp.si("target_temp_c", target_temp_c),
                        inp.si("oat_c", oat_c), inp.si("brake_ambient_c", brake_ambient_c), inp.si("d_per_s", d_per_s),
                        inp.si("h_w_m2k", h_w_m2k), inp.si("wear", wear), physics)
    return tracked(run)


_WAYS = "d_per_s='D', or aircraft='ID' with h_w_m2k='H' > 0"


def _decay_constant(aircraft: Any, d: float | None, h_w: float | None, wear: float, t0: float,
                    physics: str) -> tuple[Any, float]:
    """(the parameter set or None, the decay constant D [1/s]): given, or from the airplane's heat
    stack and the combined coefficient (at the start temperature: a stack of varying c)."""
    from brake_model.apps import flags
    from brake_model.paper.analytic import decay_constant_for
    if d is not None:
        if aircraft is not None or h_w is not None:
            raise ParameterError("d_per_s", f"{d:g} 1/s", "-", "no d_per_s beside an aircraft or h_w_m2k",
                                 f"give the cooling constant one way: {_WAYS}")
        return None, d
    if aircraft is None:
        q = flags.QUANTITIES["d_per_s"]
        raise ParameterError("d_per_s", "(missing)", q.unit, q.range_text().removesuffix(q.suffix()),
                             f"give the cooling constant one of two ways: {_WAYS}")
    if h_w is None or h_w <= 0:
        q = flags.QUANTITIES["h_w_m2k"]
        raise ParameterError("h_w_m2k", "(missing)" if h_w is None else h_w, q.unit, f"(0, {q.hi:g}]",
                             "with an aircraft the cooling constant comes from its heat stack and this coefficient")
    ac = inp.airplane(aircraft, physics)
    return ac, decay_constant_for(ac, h_w, wear, t0)


def _cooling(aircraft: Any, t0: float, t1: float, oat: float | None, ambient: float | None, d: float | None,
             h_w: float | None, wear: float, physics: str) -> Result:
    from brake_model.paper import stop_thermal as thermal
    from brake_model.paper.analytic import cooling_time_for
    ac, d = _decay_constant(aircraft, d, h_w, wear, t0, physics)
    amb = ambient if ambient is not None else oat
    if amb is None:
        raise ParameterError("oat_c", "(missing)", "C", "[-60, 60]", "give the outside air, or brake_ambient_c")
    if not amb < t1 <= t0:
        raise ParameterError("target_temp_c", t1 - ZERO_C, "C", f"({amb - ZERO_C:g}, {t0 - ZERO_C:g}]",
                             "the target must lie between the ambient and the starting temperature")
    t = (float(thermal.cooling_time(t0, t1, amb, d)) if ac is None
         else cooling_time_for(ac, h_w, wear, t0, t1, amb))  # type: ignore[arg-type]
    c0, ca = t0 - ZERO_C, amb - ZERO_C
    half = float(thermal.half_time(c0, ca, d)) if c0 / 2 > ca else None      # (C14) halves the Celsius temperature
    summary = {"aircraft": None if ac is None else ac.label, "physics": physics, "time_min": t / 60.0, "time_s": t,
               "d_per_s": d, "half_time_min": None if half is None else half / 60.0, "brake_temp_c": c0,
               "target_temp_c": t1 - ZERO_C, "ambient_c": ca, "d_source": "given" if ac is None else ac.label}
    return Result("cooling", summary, f"Brake cooling, ambient {ca:g} C (Eq C12)")
