"""The brake cooling schedule made from the model (the layout of a Boeing QRH 'Brake Cooling
Schedule'): the reference brake energy per brake of an RTO by mass, OAT, pressure altitude and
brakes-on speed; the energy of other stops (landings with max manual or autobrake, with or without
reverse) for a given reference energy; the cooling time after an event of a given energy, on the
ground, gear down in flight and with brake fans, with the indicated temperature when it ends; the
zones (no special procedure, caution: the fuse plugs may melt, fuse-plug melt) from the fuse-plug
and heat-stack physics of :mod:`brake_model.solvers.heat_soak`.

The cooling criterion is the physics set's (:func:`criterion`): in the paper set the wait until the
heat stack is back at the MBE reference temperature, where the whole design MBE is available again
(Eq 24: the residual energy is zero); in the best-estimate set the wait until the brake
holds no more heat than an event at the no-special-procedure limit leaves in it (the limit: the
event whose indicated peak reaches the file's dispatch limit).
Energies are the certification basis (the tire-force work on the wheel, as the published schedules
count it), in million ft-lb per brake (the schedule's unit) at the edge, SI inside; the RTO rows
take no reverse credit (14 CFR 25.109(f)).
"""
from __future__ import annotations

import dataclasses
import math
from typing import Any, Callable

import numpy as np

from brake_model.apps.landing import Landing
from brake_model.apps.schedule_stops import Runner, runner, worst_brake, worst_energy
from brake_model.errors import ParameterError
from brake_model.laws import atmosphere
from brake_model.laws.ground_roll import aero_force, residual_thrust, rolling_resistance
from brake_model.paper.vmbe import HEADWIND_FACTOR, TAILWIND_FACTOR
from brake_model.params import AircraftParameters
from brake_model.scenarios import ScheduleGrid, schedule_grid
from brake_model.solvers import heat_soak as hs
from brake_model.units import FT, G0, KT, MFTLB, MILE, ZERO_C

#: the adjusted-energy rows (reverse, braking), strongest braking first: Boeing's autobrake settings, then Airbus'
EVENTS = tuple((rev, b) for rev in (False, True) for b in ("rto-max-manual", "max-manual", "autobrake-max",
                                                          "autobrake-3", "autobrake-2", "autobrake-1",
                                                          "autobrake-med", "autobrake-lo"))


def events(ac: AircraftParameters) -> tuple[tuple[bool, str], ...]:
    """The adjusted-energy rows this airplane has: the autobrake settings its file gives."""
    ab = ac.autobrake

    def has(b: str) -> bool:
        return not b.startswith("autobrake-") or (ab is not None and getattr(ab, f"decel_{b[10:]}") is not None)
    return tuple(e for e in EVENTS if has(e[1]))


def event_name(reverse: bool, braking: str) -> str:
    return f"{'reverse' if reverse else 'no-reverse'}/{braking}"


def masses(ac: AircraftParameters, g: ScheduleGrid) -> list[float]:
    """The schedule's masses [kg]: the grid's own (``mass_kg``, each refused in one line outside
    the airplane's mass range), or from lowest_mass_fraction x MSTOW (not below the operating
    empty mass) to the MSTOW, to 100 kg."""
    if g.mass:
        from brake_model.apps.flags import mass_range
        lo, hi, why = mass_range(ac)
        for m in g.mass:
            if not lo <= m <= hi:
                raise ParameterError(f"{g.where}mass_kg", m, "kg", f"[{lo:.10g}, {hi:.10g}]", why)
        return list(g.mass)
    lowest = max(g.lowest_mass_fraction * ac.airplane.mstow, ac.airplane.operating_empty_mass)
    m = np.linspace(lowest, ac.airplane.mstow, g.mass_points)
    return [float(round(v / 100.0) * 100.0) for v in m]


def _energy(run: Runner, ac: AircraftParameters, **kw: Any) -> float:
    return worst_energy(run, ac, Landing(soak=False, **kw))


def _brake(run: Runner, ac: AircraftParameters, **kw: Any) -> tuple[float, float]:
    return worst_brake(run, ac, Landing(soak=False, **kw))


def _none(x: float) -> float | None:
    return None if math.isnan(x) else x


def reference_energy(ac: AircraftParameters, g: ScheduleGrid, run: Runner) -> dict:
    """The RTO reference energy per brake [million ft-lb], indexed [mass][oat][altitude][speed],
    on the certification basis (the most loaded brake's tire-force work), and ``heat_share``: the
    median over the table's stops of the heat its stack took over that energy (the rest is the
    tire's slip: the cooling and the zones, which the heat drives, convert with it)."""
    ms = masses(ac, g)
    stops = [[[[_brake(run, ac, mass=m, touchdown_cas=v, braking="rto-max-manual", pressure_altitude=alt, oat=oat)
                for v in g.brakes_on_cas] for alt in g.pressure_altitude] for oat in g.oat] for m in ms]
    flat = np.array([s for a in stops for b in a for c in b for s in c])
    ok = ~np.isnan(flat[:, 0])
    share = float(np.median(flat[ok, 1] / flat[ok, 0])) if ok.any() else 1.0
    values = [[[[_none(s[0] / MFTLB) for s in c] for c in b] for b in a] for a in stops]
    # the axes in the table's own units, rounded to a millionth: the SI grid's values converted back
    # (50 kt is 25.72 m/s, 49.99999999999999 kt again)
    return {"mass_kg": ms, "oat_c": [round(t - ZERO_C, 6) for t in g.oat],
            "pressure_altitude_ft": [round(a / FT, 6) for a in g.pressure_altitude],
            "brakes_on_kias": [round(v / KT, 6) for v in g.brakes_on_cas], "energy_mftlb": values, "heat_share": share}


def _isotonic(y: np.ndarray) -> np.ndarray:
    """The non-decreasing least-squares fit of y (scipy's pool-adjacent-violators)."""
    from scipy.optimize import isotonic_regression
    return np.asarray(isotonic_regression(y).x)


def _fit(ref: np.ndarray, ev: np.ndarray, columns: np.ndarray) -> list[float | None]:
    """The event energy at each reference column: the monotone (isotonic) fit of the event energies
    of the stops against their RTO reference energies, interpolated; None outside the stops' range
    (no extrapolation). A larger reference energy never gives a smaller event energy. Rounded to
    a billionth of the unit (the identity row read 49.99999999999999 at 50)."""
    order = np.argsort(ref)
    x, y = ref[order], _isotonic(ev[order])
    return [round(float(np.interp(c, x, y)), 9) if x[0] <= c <= x[-1] else None for c in columns]


def _normal_touchdown(ac: AircraftParameters) -> bool:
    """Whether the adjusted-energy table's landings touch down below the VREF (the physics set's
    ``adjusted_landings``, with the file's VREF table)."""
    return ac.physics.adjusted_landings == "normal-touchdown" and ac.airplane.landing_vref is not None


def landing_speeds(ac: AircraftParameters, g: ScheduleGrid, mass: float) -> tuple[list[float], list[int | None]]:
    """The touchdown speeds [m/s CAS] of the adjusted-energy table's landings at a mass, and each
    one's index in the reference table's brakes-on speeds (None: off that grid). The physics set's
    ``adjusted_landings``: "normal-touchdown" with the file's VREF table, the normal touchdown
    speeds below the VREF at that mass (``g.touchdown_below_vref``; the VREF linear between the
    table's masses and held at its ends: the B737-800's table starts at 40 t, its schedule's
    lightest mass is 39.5 t); otherwise the grid's speeds."""
    a = ac.airplane
    if _normal_touchdown(ac):
        vref = float(np.interp(mass, a.landing_vref_mass, a.landing_vref))  # type: ignore[arg-type]
        return [vref - d for d in g.touchdown_below_vref], [None] * len(g.touchdown_below_vref)
    return list(g.brakes_on_cas), list(range(len(g.brakes_on_cas)))


def landing_speeds_text(ac: AircraftParameters, g: ScheduleGrid) -> str:
    """What :func:`landing_speeds` took, in words (the schedule's output records it)."""
    if _normal_touchdown(ac):
        below = ", ".join(f"{d / KT:g}" for d in g.touchdown_below_vref)
        return f"each mass's normal touchdown: VREF less {below} kt (the file's VREF table)"
    return "every mass at every brakes-on speed of the reference table"


def _base_energies(ac: AircraftParameters, g: ScheduleGrid, ref: dict, run: Runner, cases: list) -> np.ndarray:
    """The RTO reference energy [M ft-lb] of each landing case: the reference table's value where
    the case is one of its cells, else the RTO at the case's mass, speed, altitude and OAT."""
    j_hot = int(np.argmax(g.oat))
    out = []
    for i, m, s, v, k, alt, oat in cases:
        if oat is not None and s is not None:
            hot = ref["energy_mftlb"][i][j_hot][k][s]
            out.append(math.nan if hot is None else hot)
        else:
            kw = {} if oat is None else {"oat": oat}
            out.append(_energy(run, ac, mass=m, touchdown_cas=v, braking="rto-max-manual", pressure_altitude=alt,
                               **kw) / MFTLB)
    return np.array(out)


def adjusted_energy(ac: AircraftParameters, g: ScheduleGrid, ref: dict, run: Runner) -> dict:
    """Each event's energy per brake for the reference columns, from the landings over the
    schedule's masses at the :func:`landing_speeds` and altitudes, on the ISA day and on the hottest
    day of the table (with each landing's RTO reference energy, at the same mass, speed, altitude
    and OAT, the pairs' other half); with each row's fit, its stops' largest deviation from it, how
    many stops it went through (those the airplane makes on its gear) and the landings' speeds."""
    j_hot = int(np.argmax(g.oat))
    cases = []
    for i, m in enumerate(ref["mass_kg"]):
        speeds, index = landing_speeds(ac, g, m)
        cases += [(i, m, s, v, k, alt, oat) for v, s in zip(speeds, index)
                  for k, alt in enumerate(g.pressure_altitude) for oat in (None, g.oat[j_hot])]
    cols = np.array(g.reference_energy) / MFTLB
    base = _base_energies(ac, g, ref, run, cases)
    rows: dict[str, list[float | None]] = {}
    scatter: dict[str, float | None] = {}
    count: dict[str, int] = {}
    for rev, braking in events(ac):
        if braking == "rto-max-manual":
            # the RTO takes no credit for reverse thrust on a dry runway (14 CFR 25.109(f)(1)): with
            # or without, its row is the reference energy (the published schedule's rows)
            ev = base
        else:
            ev = np.array([_energy(run, ac, mass=m, touchdown_cas=v, braking=braking, reverse=rev,
                                   pressure_altitude=alt, oat=oat) for _, m, _, v, _, alt, oat in cases]) / MFTLB
        ok = ~(np.isnan(base) | np.isnan(ev))          # the stops on the ground in both
        count[event_name(rev, braking)] = int(ok.sum())
        if not ok.any():
            rows[event_name(rev, braking)] = [None] * len(cols)
            scatter[event_name(rev, braking)] = None
            continue
        rows[event_name(rev, braking)] = _fit(base[ok], ev[ok], cols)
        fitted = np.array([np.nan if f is None else f for f in _fit(base[ok], ev[ok], base[ok])])
        scatter[event_name(rev, braking)] = float(np.nanmax(np.abs(fitted - ev[ok])))
    # the columns in their own unit, rounded as the cooling energies are (50, not 49.99999999999999)
    return {"reference_energy_mftlb": [round(float(c), 9) for c in cols], "energy_mftlb": rows, "fit_max_deviation_mftlb": scatter,
            "fit_stop_count": count, "landings": landing_speeds_text(ac, g)}


def _air(cas: float, pressure_altitude: float, oat: float) -> tuple[float, float]:
    """(TAS [m/s], density [kg/m^3]) of a CAS at a pressure altitude and OAT."""
    return (float(atmosphere.cas_to_tas(cas, pressure_altitude, oat)),
            float(atmosphere.density(pressure_altitude, oat)))


def no_special_procedure_heat(ac: AircraftParameters, g: ScheduleGrid) -> float | None:
    """The best-estimate set's no-special-procedure limit, as heat per brake [J]: the lowest
    event whose indicated peak (the sensor's, on the ground in still air at the ISA day's OAT, the
    brake at the OAT before, its heat sink at the grid's wear) reaches the dispatch limit (the 737NG: its display's warm-brake
    threshold; the A320 FCTM's 150 C otherwise), so that the brake is fit for the next takeoff
    without a wait."""
    limit = ac.wheel_thermal.dispatch_limit  # type: ignore[union-attr]
    if limit is None:
        raise ParameterError("aircraft", ac.label, "-", "a set with wheel_thermal.dispatch_limit_c",
                             f"the {ac.physics.name} set's no-special-procedure limit is the dispatch limit")
    ground = [hs.ground_phase(g.soak_time, g.ground_oat, g.ground_pressure_altitude)]
    return hs.lowest_energy_reaching(ac, ground, g.ground_oat, hs.I, limit, wear=g.wear)


def criterion(ac: AircraftParameters, g: ScheduleGrid) -> tuple[int | None, float, str]:
    """The physics set's cooling criterion: (the soak node, or None for the brake's heat; the
    node's temperature [K] or the heat [J] per brake; the words). The paper set: the heat stack
    back at the MBE reference temperature, the whole design MBE available again (Eq 24). The
    best-estimate set: the brake (stack, housing and wheel) holding no more heat above the OAT
    than an event at the no-special-procedure limit leaves in it, a brake as fit for the takeoff
    as one that needed no procedure. That is the cooling the published Boeing schedules' minutes
    follow: each of the four found (737-800 steel and carbon, 747-400, 787) is Newtonian cooling
    of the event's energy back to 14-17 million ft-lb, at or just below its no-special-procedure
    limit (t = tau ln(E/E_end), rms 0.1-2.2 min; notes/research/cooling_criterion.md); no Boeing
    text states it. It is a criterion of the brake's heat, not of its display: when the wait ends
    the sensor may read a little above the dispatch limit (the same heat spread through the brake
    reads above the limit event's peak, which comes before that brake has lost any)."""
    if ac.physics.cooling_criterion == "no-special-procedure-heat":
        heat = no_special_procedure_heat(ac, g)
        if heat is None:
            raise ParameterError("aircraft", ac.label, "-", "a brake whose indicated peak reaches its dispatch limit",
                                 "the cooling criterion is the no-special-procedure limit's heat")
        return None, heat, ("until the brake holds no more heat than an event at the no-special-procedure limit "
                            f"leaves in it ({heat / MFTLB:.1f} million ft-lb of heat per brake; that limit's indicated "
                            f"peak is the {ac.wheel_thermal.dispatch_limit - ZERO_C:.0f} C dispatch limit)")  # type: ignore[union-attr]
    target = ac.airplane.mbe_reference_brake_temp
    if target is None:
        raise ParameterError("aircraft", ac.label, "-", "a set with airplane.mbe_reference_brake_temp_c",
                             "the cooling criterion is the MBE reference temperature")
    return hs.S, target, (f"until the heat stack is back at the MBE reference temperature ({target - ZERO_C:g} C), "
                          "where the whole design MBE is available again (Eq 24)")


def gear_down_phase(net: hs.Network, g: ScheduleGrid, duration: float, isa_deviation: float = 0.0) -> hs.Phase:
    """A soak of ``duration`` [s] gear down in flight: the grid's gear-down CAS and pressure
    altitude on the ISA day (or the day ``isa_deviation`` [K] warmer), the air past the gear at the
    network's share of the true airspeed."""
    gd_alt = g.gear_down_pressure_altitude
    gd_oat = float(atmosphere.isa_temperature(gd_alt)) + isa_deviation
    tas, rho = _air(g.gear_down_cas, gd_alt, gd_oat)
    from brake_model.params.tracking import replay     # the field acts only with air moving: used here
    replay([("wheel_thermal", "gear_down_air_speed_ratio")])
    return hs.Phase(duration, tas * net.gear_down_air_speed_ratio, rho, gd_oat, "gear down in flight")


def _phases(net: hs.Network, g: ScheduleGrid) -> dict[str, list[hs.Phase]]:
    """The soaks of the cooling table: on the ground, gear down in flight, with the brake fans."""
    start = g.ground_oat
    from brake_model.params.tracking import replay     # the fans' field acts only with air moving: used here
    replay([("wheel_thermal", "fan_air_speed")])
    phases = {"ground": [hs.ground_phase(g.soak_time, start, g.ground_pressure_altitude)],
              "inflight_gear_down": [gear_down_phase(net, g, g.soak_time)]}
    if net.fan_speed is not None:
        phases["fans"] = [hs.Phase(g.soak_time, net.fan_speed, float(atmosphere.density(g.ground_pressure_altitude, start)),
                                  start, "fans")]
    return phases


def cooling_times(ac: AircraftParameters, g: ScheduleGrid, melt_from_j: float | None, heat_share: float = 1.0,
                  crit: tuple[int | None, float, str] | None = None) -> dict:
    """Cooling time [min] after an event of each energy (the certification basis; its heat is
    ``heat_share`` of it) until the physics set's criterion holds (:func:`criterion`): on the
    ground, gear down in flight (from right after the event), on the ground with the brake fans
    (when the airplane has them); the indicated temperature when the ground wait ends, its peak in
    the soak after the event (it may come after the wait ends, as a BTMS reading does) and the
    BTMS reading of that peak (None without a display scale). None at and above the fuse-plug melt
    energy ``melt_from_j`` [J, certification basis] (the melt zone has no cooling time: clear the
    runway, stay away from the gear), and for an energy beyond the heat sink's specific-heat law
    (a stack far hotter than any melt zone). ``crit``: :func:`criterion`'s answer, when the caller has it."""
    net = hs.network(ac, g.wear)
    node, target, _ = crit or criterion(ac, g)
    start = g.ground_oat
    phases = _phases(net, g)
    out: dict[str, list] = {"energy_mftlb": [round(e / MFTLB, 9) for e in g.cooling_energy], "indicated_temp_when_cooled_c": [],
                            "indicated_peak_c": [], "btms_peak": []}
    for key in phases:
        out[f"{key}_min"] = []
    for e in g.cooling_energy:
        melts = melt_from_j is not None and e >= melt_from_j
        try:
            ts = None if melts else hs.stack_temp_after(ac, e * heat_share, start, g.wear)
        except ValueError:          # beyond the heat sink's specific-heat law: far past any melt zone
            ts, melts = None, True
        for key, ph in phases.items():
            if melts:
                out[f"{key}_min"].append(None)
                continue
            s = hs.soak(net, ts, start, ph)
            if node is None:          # the best-estimate criterion: the heat back at the limit's
                t = hs.time_until_heat(net, s, target, start)
            else:
                t = 0.0 if float(s.temps[node].max()) <= target else s.time_to(node, target)
            out[f"{key}_min"].append(None if t is None else t / 60.0)
            if key == "ground":
                out["indicated_temp_when_cooled_c"].append(None if t is None else s.at(hs.I, t) - ZERO_C)
                peak = float(s.temps[hs.I].max())
                out["indicated_peak_c"].append(peak - ZERO_C)
                out["btms_peak"].append(ac.wheel_thermal.btms(peak))  # type: ignore[union-attr]
        if melts:
            out["indicated_temp_when_cooled_c"].append(None)
            out["indicated_peak_c"].append(None)
            out["btms_peak"].append(None)
    return out


def zones(ac: AircraftParameters, g: ScheduleGrid, heat_share: float = 1.0,
          nsp_heat: float | None = None) -> dict:
    """The schedule's zones [million ft-lb per brake, the certification basis: the heat the
    physics finds over ``heat_share``], for brakes at the grid's wear (new in the shipped grid). The
    fuse-plug melt zone from the lowest energy that melts the plug on the ISA day. No special procedure up to: the paper set, the energy
    that takes the stack from the OAT to the MBE reference temperature (Eq 24's residual zero);
    the best-estimate set, the energy whose indicated peak reaches the dispatch limit (no wait:
    :func:`criterion`). The caution zone (the plugs may melt) from: the paper set, the lowest melt
    energy on the table's hottest day; the best-estimate set, that of a fully worn heat sink on the
    hottest day, whatever the grid's wear (worn brakes run up to 30 % hotter: Boeing Aero, 'Managing uneven brake
    temperatures'). ``nsp_heat``: the best-estimate limit's heat [J], when the caller has it."""
    hsk = ac.heat_stack
    assert hsk is not None
    n = ac.airplane.braked_wheels
    ground = [hs.ground_phase(g.soak_time, g.ground_oat, g.ground_pressure_altitude)]
    melt = hs.lowest_melting_energy(ac, ground, g.ground_oat, wear=g.wear)
    hot = caution_heat(ac, g)
    if ac.physics.cooling_criterion == "no-special-procedure-heat":
        nsp = nsp_heat if nsp_heat is not None else no_special_procedure_heat(ac, g)
    else:
        assert ac.airplane.mbe_reference_brake_temp is not None
        nsp = hsk.stored_heat(g.wear, g.ground_oat, ac.airplane.mbe_reference_brake_temp) / n

    def cert(x: float | None) -> float | None:
        return None if x is None else x / heat_share / MFTLB
    return {"no_special_procedure_max_mftlb": cert(nsp), "caution_zone_mftlb": [cert(hot), cert(melt)],
            "fuse_plug_melt_from_mftlb": cert(melt)}


def taxi_energy(ac: AircraftParameters, g: ScheduleGrid, mass: float | None = None) -> dict:
    """Energy per brake per statute mile of taxi [million ft-lb]: the brakes hold a steady taxi
    speed against the idle thrust of every engine, less the rolling resistance and the drag, on a
    level runway at sea level ISA, at the lightest mass of the schedule: one rule for every mass
    must hold the light airplane's, whose idle thrust exceeds its rolling resistance most (a heavy
    one may need no brake at all); the idle thrust of the physics set (Eq 9's, or the engine's
    idle table at the taxi speed). Over a level mile the brakes take that net work whatever the
    stops: each stop's energy is the idle thrust's work again. ``mass`` [kg]: at that mass instead."""
    aero, eng, a = ac.aero, ac.engines, ac.airplane
    assert aero is not None and eng is not None
    m = masses(ac, g)[0] if mass is None else a.check_mass(mass, ac.label)
    if ac.physics.engines == "engine-laws":
        from brake_model.solvers.engines import engine_laws, engine_thrust_at
        laws = engine_laws(ac, a.engines, 0.0, float(atmosphere.isa_temperature(0.0)), False)
        thrust = engine_thrust_at(laws, 0.0, g.taxi_speed, idle=True)
    else:
        thrust = residual_thrust(a.engines, eng.idle_thrust_fraction, 1.0, eng.max_thrust_per_engine)
    resist = (rolling_resistance(aero.rolling_friction, m * G0, g.taxi_speed, aero.rolling_smoothing_speed)
              + aero_force(atmosphere.RHO0, g.taxi_speed, aero.wing_area, aero.cd_ground))
    per_mile = max(thrust - resist, 0.0) * MILE / a.braked_wheels
    which = " (the schedule's lightest)" if mass is None else ""
    return {"taxi_mftlb_per_mile": per_mile / MFTLB,
            "taxi_profile": f"steady {g.taxi_speed / KT:g} kt on a level runway, idle thrust on all engines, "
                            f"{m:,.0f} kg{which}, sea level ISA"}


def wind_rule(ac: AircraftParameters, g: ScheduleGrid, run: Runner) -> dict:
    """How to enter the table with a wind: the change of the brakes-on speed [kt per kt of wind]
    that gives the same energy with no wind (``headwind_ratio``, ``tailwind_ratio``), and the rule
    with the wind credited as in the takeoff data (``credited_*``: 50 % of a headwind, 150 % of a
    tailwind, 14 CFR 25.105(d)(1)), at sea level ISA for three of the schedule's masses
    and each of its speeds, with 10 kt of headwind and of tailwind: the no-wind speed of that
    energy from the parabola, in the energy's square root, through the no-wind energies at the
    speed and 12 kt either side of it (at the table's ends, two steps inward: no stop above its
    fastest speed, where a light airplane may fly)."""
    ms = masses(ac, g)
    lo, hi = min(g.brakes_on_cas), max(g.brakes_on_cas)
    k: dict[str, list[float]] = {"headwind": [], "tailwind": []}
    for m in (ms[0], ms[len(ms) // 2], ms[-1]):
        for v in g.brakes_on_cas:
            step = 12 * KT
            centre = min(max(v, lo + step), hi - step) if hi - lo >= 2 * step else v
            near = np.array([centre - step, centre, centre + step])
            e0 = np.array([_energy(run, ac, mass=m, touchdown_cas=float(u), braking="rto-max-manual") for u in near])
            # the energy goes nearly as the speed squared: the speed is nearly linear in its root
            if np.isnan(e0).any():
                continue                       # the airplane flies at one of them
            speed_of = np.polynomial.Polynomial.fit(np.sqrt(e0), near, 2)
            for key, w in (("headwind", 10 * KT), ("tailwind", -10 * KT)):
                e = _energy(run, ac, mass=m, touchdown_cas=v, braking="rto-max-manual", headwind=w)
                if not math.isnan(e):
                    k[key].append((v - float(speed_of(math.sqrt(e)))) / w)
    if not (k["headwind"] and k["tailwind"]):        # every stop near the table flies: no rule
        return {"headwind_ratio": None, "tailwind_ratio": None, "credited_headwind_ratio": None,
                "credited_tailwind_ratio": None, "text": "no wind rule (the airplane flies at the table's speeds)"}
    kh, kt = float(np.mean(k["headwind"])), float(np.mean(k["tailwind"]))
    # the rule the table is entered with credits a wind as the takeoff data do, 14 CFR 25.105(d)(1):
    # half the headwind, one and a half times the tailwind (the published 737-800 schedule's rule)
    ch, ct = HEADWIND_FACTOR * kh, TAILWIND_FACTOR * kt
    return {"headwind_ratio": kh, "tailwind_ratio": kt, "credited_headwind_ratio": ch, "credited_tailwind_ratio": ct,
            "text": f"enter the table with the brakes-on KIAS less {ch:.2f} x the headwind component, or plus "
                    f"{ct:.2f} x the tailwind component: {HEADWIND_FACTOR:g} and {TAILWIND_FACTOR:g} x the "
                    f"{kh:.2f} and {kt:.2f} kt of brakes-on speed that a knot of headwind and of tailwind is worth "
                    "in the energy (a wind credited as in the takeoff data, 14 CFR 25.105(d)(1))"}


def _worn(run: Runner, wear: float) -> Runner:
    """``run`` with every stop's brakes at ``wear``."""
    def worn(a: AircraftParameters, x: Landing) -> dict[str, Any]:
        return run(a, dataclasses.replace(x, wear=wear))
    return worn


def _stop_tables(ac: AircraftParameters, g: ScheduleGrid, run: Runner, adjusted: bool) -> tuple[dict, dict, dict]:
    """The tables made of stops: the reference energy, the wind rule, the adjusted energy; every
    stop with the grid's wear (its heat sink's temperature, which the friction's fade follows)."""
    if g.wear:
        run = _worn(run, g.wear)
    ref = reference_energy(ac, g, run)
    adj = adjusted_energy(ac, g, ref, run) if adjusted else {
        "reference_energy_mftlb": [round(e / MFTLB, 9) for e in g.reference_energy], "energy_mftlb": {}, "fit_max_deviation_mftlb": {},
        "fit_stop_count": {}, "landings": None}
    return ref, wind_rule(ac, g, run), adj


def build_schedule(ac: AircraftParameters, model: str = "point-mass", grid: ScheduleGrid | None = None,
                   progress: Callable[[int], Callable[[], None]] | None = None,
                   adjusted: bool = True, workers: int = 1, aircraft: str | None = None) -> dict[str, Any]:
    """The whole schedule as one JSON-ready object (see the module docstring); ``adjusted`` off
    leaves the adjusted-energy table out (its rows empty: a quick look at the rest). ``workers``
    above 1 runs the stops on that many local Dask workers (:mod:`brake_model.apps.schedule_runs`),
    which load the parameter set ``aircraft`` (an ID, ID:variant or path; default the set's label)."""
    stop = runner(model)
    g = grid or schedule_grid()
    ac.require("heat_stack", "wheel_thermal", "engines", "aero")
    if workers > 1:
        from brake_model.apps import schedule_runs
        cases = schedule_runs.planned(ac, lambda r: _stop_tables(ac, g, r, adjusted))
        tick = progress(len(cases)) if progress else (lambda: None)
        run = schedule_runs.parallel_runner(aircraft or ac.label, model, cases, workers, tick, ac.physics.name)
    else:
        n_ref = len(masses(ac, g)) * len(g.oat) * len(g.pressure_altitude) * len(g.brakes_on_cas)
        n_adj = 2 * adjusted * len(events(ac)) * len(masses(ac, g)) * len(g.brakes_on_cas) * len(g.pressure_altitude)
        count = progress(n_ref + n_adj + 3 * 5 * len(g.brakes_on_cas)) if progress else (lambda: None)

        def run(a: AircraftParameters, x: Landing) -> dict[str, Any]:
            count()
            return stop(a, x)
    ref, wind, adj = _stop_tables(ac, g, run, adjusted)
    share = ref["heat_share"]
    crit = criterion(ac, g)
    z = zones(ac, g, share, crit[1] if crit[0] is None else None)
    melt = None if z["fuse_plug_melt_from_mftlb"] is None else z["fuse_plug_melt_from_mftlb"] * MFTLB
    return {"aircraft": ac.label, "physics": ac.physics.name, "model": model,
            "reference_energy": {**ref, "wind_rule": wind, **taxi_energy(ac, g)},
            "adjusted_energy": adj, "cooling": cooling_times(ac, g, melt, share, crit), **z,
            "criterion": "cooling time: " + crit[2],
            "energy_basis": "certification: the most loaded brake's tire-force work (14 CFR 25.735(f)); the cooling and "
                            f"the zones convert to its heat with the reference stops' median heat share, {share:.3f}",
            "energy_unit": "million ft-lb per brake", "conditions": conditions(g)}


def caution_heat(ac: AircraftParameters, g: ScheduleGrid) -> float | None:
    """The start of the caution zone as heat per brake [J] (:func:`zones`): the lowest heat that
    melts a fuse plug on the grid's hottest day, the brake at that OAT before the event; a fully
    worn heat sink in the best-estimate set (the zone covers every brake the schedule may be used
    for), one at the grid's wear in the paper set (None: none melts)."""
    hot_day = [hs.ground_phase(g.soak_time, g.worst_oat, g.ground_pressure_altitude)]
    worn = 1.0 if ac.physics.cooling_criterion == "no-special-procedure-heat" else g.wear
    return hs.lowest_melting_energy(ac, hot_day, g.worst_oat, wear=worn)


def airport_words(pressure_altitude_ft: float) -> str:
    """'sea level' or the airport's pressure altitude in feet, for a title or a condition."""
    return "sea level" if pressure_altitude_ft == 0.0 else f"{pressure_altitude_ft:,.0f} ft"


def conditions(g: ScheduleGrid) -> dict[str, Any]:
    """The conditions the schedule's minutes and zones are made for (the grid's, in their units):
    the ground soak's still air, the gear-down air, the soak's length, the hottest day of the
    caution zone, the brakes' wear, the grid's own description."""
    return {"ground_cooling": f"still air at {g.ground_oat - ZERO_C:g} C, {airport_words(g.ground_pressure_altitude / FT)}",
            "gear_down_cooling": f"{g.gear_down_cas / KT:g} KIAS at {g.gear_down_pressure_altitude / FT:,.0f} ft",
            "soak_time_min": g.soak_time / 60.0, "hottest_day_c": g.worst_oat - ZERO_C, "wear": g.wear,
            "grid": g.description}


def finite(x: Any) -> bool:
    return x is None or (isinstance(x, (int, float)) and math.isfinite(x))
