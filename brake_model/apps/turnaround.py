"""Multi-event brake thermal history: a landing, taxi-in with stops, a turnaround with cooling (on the
ground, or gear down in the air), taxi-out with stops, then an RTO. It gives the heat-stack
temperature through all of it, the available brake energy at takeoff (Eq 24), the V_MBE it allows, a
cooling schedule (time until the brakes are below a takeoff limit such as 150 C) and whether the
RTO melts the wheels' fuse plugs in the ground soak after it (:mod:`brake_model.solvers.heat_soak`).

Each braking event's heat is the constant-deceleration solution's (C11). The physics set's heat
path (``Turnaround.heat_path``) carries the brake through the sequence: the paper's lumped stack
(C4), each event running C11 with its cooling and cooling by (C12) between them; or the heat
network of :mod:`brake_model.solvers.heat_soak` (stack, housing, wheel, fuse plug, sensor), each
event's heat into its stack and each soak integrated. SI units.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np
import pandas as pd

from brake_model.paper import stop_thermal as thermal
from brake_model._checks import check
from brake_model.paper.analytic import cooling_curve_for, energy_budget, oxidation_margin, vmbe_for
from brake_model.errors import LiftOffError, ParameterError
from brake_model.params import AircraftParameters
from brake_model.solvers.heat_soak import I, S, after_stop
from brake_model.units import KT, MFTLB, ZERO_C


@dataclass(frozen=True)
class Turnaround:
    """Inputs (SI): masses [kg], speeds [m/s] (ground speed at brakes on), decelerations [m/s^2],
    times [s], temperatures [K], cooling coefficients [W/(m^2 K)].

    landing_brake_share : fraction of the landing stop's kinetic energy that goes into the brakes
        (the rest: reversers, drag, rolling, tire slip); ``rto_brake_share`` the RTO's (the paper's
        analytic model puts all of it in; above one where the engines' rundown adds its work). :func:`point_mass_stops` takes both shares and both
        decelerations from the point-mass model's stops (the best-estimate set)
    """

    landing_mass: float
    landing_speed: float
    takeoff_mass: float
    v1: float                           #: V1 ground speed at brakes on for the RTO [m/s]
    landing_decel: float = 2.5
    landing_brake_share: float = 0.8
    taxi_stops_in: int = 3
    taxi_stops_out: int = 3
    taxi_speed: float = 20 * KT
    taxi_decel: float = 1.5
    taxi_gap: float = 60.0              #: time between taxi stops [s]
    turnaround: float = 45 * 60.0
    cooling: str = "ground"             #: "ground" or "airborne" (gear down)
    h_ground: float = 25.0
    h_airborne: float = 100.0
    h_braking: float = 100.0
    ambient: float = 288.15
    initial_temp: float = 288.15 + 50.0
    takeoff_limit: float = 150.0 + ZERO_C
    rto_decel: float = 5.6
    rto_brake_share: float = 1.0
    #: each stop's heat into the stacks over its brake energy (the tire-force work, the certification
    #: basis): below one by the tire's slip; one in the paper's analytic stop, all of it heat
    landing_heat_share: float = 1.0
    rto_heat_share: float = 1.0
    wear: float = 0.0
    pressure_altitude: float = 0.0      #: the airport's [m]: the heat soaks' still air (the lumped stack's h_ground is constant)
    #: the brake's temperatures through the sequence: "lumped" (the paper's lumped stack, C11-C12,
    #: the takeoff limit on its temperature) or "network" (the heat soak's network, the takeoff
    #: limit on its sensor's reading): the physics set's ``turnaround_heat_path``
    heat_path: str = "lumped"


@dataclass
class TurnaroundResult:
    history: pd.DataFrame
    summary: dict = field(default_factory=dict)


def _check_inputs(x: Turnaround) -> None:
    for name, v, lo in (("landing_mass", x.landing_mass, 0.0), ("takeoff_mass", x.takeoff_mass, 0.0),
                        ("landing_speed", x.landing_speed, 0.0), ("v1", x.v1, 0.0), ("turnaround", x.turnaround, -1e-9)):
        check(name, v, "kg" if "mass" in name else ("s" if name == "turnaround" else "m/s"), lo=lo, lo_open=True)
    # a share may pass one where the engines' work adds to the kinetic energy (an RTO's rundown)
    check("landing_brake_share", x.landing_brake_share, "-", lo=0.0, hi=2.0)
    check("rto_brake_share", x.rto_brake_share, "-", lo=0.0, hi=2.0)
    check("landing_heat_share", x.landing_heat_share, "-", lo=0.0, hi=1.0, lo_open=True)
    check("rto_heat_share", x.rto_heat_share, "-", lo=0.0, hi=1.0, lo_open=True)
    from brake_model.apps.flags import QUANTITIES
    q = QUANTITIES["pressure_altitude_ft"]
    check("pressure_altitude", x.pressure_altitude, "m", lo=q.to_si(q.lo), hi=q.to_si(q.hi), why=q.why)
    if x.cooling not in ("ground", "airborne"):
        raise ParameterError("cooling", x.cooling, "-", "ground or airborne")
    if x.heat_path not in ("lumped", "network"):
        raise ParameterError("heat_path", x.heat_path, "-", "lumped or network")


#: the history's columns of the heat network's nodes beyond the stack (the network heat path)
NODE_COLUMNS = ("housing_temp_c", "wheel_temp_c", "fuse_plug_temp_c", "indicated_temp_c")


class _Brake:
    """The brake through the turnaround's sequence on the lumped stack (``x.heat_path`` "lumped"):
    each stop the constant-deceleration solution (C11) with its cooling, each soak (C12) at the
    command's coefficient; ``rows`` its history, ``sequence`` the events the heat network takes
    (("stop", heat per brake [J]) and ("soak", duration [s], airborne)), ``stack`` its temperature [K]."""

    def __init__(self, ac: AircraftParameters, x: Turnaround) -> None:
        self.ac, self.x, self.t, self.stack = ac, x, 0.0, x.initial_temp
        self.gate_stack = x.initial_temp      #: the stack at the gate, after the taxi-in [K]
        self.rows: list[dict] = []
        self.sequence: list[tuple] = []

    def record(self, event: str, dt: float = 0.0, temp: float | None = None) -> None:
        self.rows.append({"time_s": self.t + dt, "event": event,
                          "brake_temp_c": (self.stack if temp is None else temp) - ZERO_C})

    def brake(self, event: str, mass: float, v0: float, decel: float, share: float = 1.0) -> float:
        """One stop; its heat into all the brakes [J]."""
        s = _stop(self.ac, self.x, mass, v0, decel, self.stack, share)
        heat = s.brake_energy * share
        self.sequence.append(("stop", heat / self.ac.airplane.braked_wheels))
        self._stopped(event, s, heat)
        self.t += s.stop_time
        return heat

    def _stopped(self, event: str, s: Any, heat: float) -> None:
        for tt in np.linspace(0.0, s.stop_time, 25)[1:]:
            self.record(event, tt, float(s.temperature(tt)))
        self.stack = float(s.temperature(s.stop_time))

    def cool(self, event: str, duration: float, h: float, airborne: bool = False) -> None:
        self.sequence.append(("soak", duration, airborne))
        times = np.linspace(0.0, duration, 30)[1:]
        temps = cooling_curve_for(self.ac, h, self.x.wear, self.stack, self.x.ambient, times)
        for tt, temp in zip(times, temps):
            self.record(event, tt, float(temp))
        self.stack = float(temps[-1])
        self.t += duration


class _NetworkBrake(_Brake):
    """The brake on the heat network (``x.heat_path`` "network": stack, housing, wheel, fuse plug,
    sensor; :mod:`brake_model.solvers.heat_soak`, the heat path the cooling schedule is made and
    calibrated with): each stop's heat (C11's) into its stack, each soak integrated on the ground
    in the airport's still air or gear down; ``state`` every node's temperature [K], each in the
    history (:data:`NODE_COLUMNS`)."""

    def __init__(self, ac: AircraftParameters, x: Turnaround) -> None:
        super().__init__(ac, x)
        self.state = np.full(5, x.initial_temp)

    def record(self, event: str, dt: float = 0.0, temp: float | None = None, nodes: np.ndarray | None = None) -> None:
        super().record(event, dt, temp)
        self.rows[-1].update(zip(NODE_COLUMNS, (self.state if nodes is None else nodes)[1:] - ZERO_C))

    def _stopped(self, event: str, s: Any, heat: float) -> None:
        from brake_model.solvers import heat_soak as hs
        self.state = hs.stopped_state(self.ac, heat / self.ac.airplane.braked_wheels, self.state, self.x.wear)
        self.stack = float(self.state[hs.S])
        self.record(event, s.stop_time)

    def cool(self, event: str, duration: float, h: float, airborne: bool = False) -> None:
        self.sequence.append(("soak", duration, airborne))
        if duration <= 0.0:
            return
        soak = _soak_through(self.ac, self.x, duration, airborne, self.state)
        for k in range(1, soak.time.size):
            self.record(event, float(soak.time[k]), float(soak.temps[0, k]), soak.temps[:, k])
        self.state = soak.temps[:, -1].copy()
        self.stack = float(self.state[S])
        self.t += duration


def run_turnaround(ac: AircraftParameters, x: Turnaround) -> TurnaroundResult:
    ac.require("heat_stack")
    assert ac.heat_stack is not None
    _check_inputs(x)
    n = ac.airplane.braked_wheels
    b = _NetworkBrake(ac, x) if x.heat_path == "network" else _Brake(ac, x)
    e_land, peak_landing, gate, t_turn_end = _to_the_takeoff(b, x)
    T_takeoff, at_takeoff = b.stack, list(b.sequence)
    # available energy at the takeoff, Eq (24), and the V_MBE it allows
    too_hot = T_takeoff >= ac.max_heat_stack_temp
    budget = None if too_hot else energy_budget(ac, x.wear, T_takeoff)
    vmbe = None if too_hot or budget.abe <= 0 else float(vmbe_for(ac, x.takeoff_mass, brake_temp=T_takeoff,
                                                                  wear=x.wear).result.ground_speed)
    taxi_in = np.full(5, x.initial_temp)        # each node's highest in the taxi-in, for the plugs' check
    at_gate = _network_through(ac, x, at_takeoff[:gate], hottest=taxi_in)
    state = b.state if isinstance(b, _NetworkBrake) else _network_through(ac, x, at_takeoff[gate:], at_gate)
    if x.heat_path == "network":       # the limit as a crew reads it: the sensor, and its peak still to come
        after = _takeoff_after(ac, x, at_gate, at_takeoff[gate + 1:])
        judged, wait = reading_to_its_peak(ac, x, state), _indicated_wait(ac, x, after)
        vmbe_wait = _vmbe_wait(ac, x, lambda w: float(after(w)[S]))
    else:
        judged, wait = T_takeoff, _ground_cooling_needed(ac, x, b.gate_stack)
        vmbe_wait = _vmbe_wait(ac, x, lambda w: _takeoff_temp(ac, x, b.gate_stack, w))
    e_rto = b.brake("RTO", x.takeoff_mass, x.v1, x.rto_decel, x.rto_brake_share)
    plugs = _fuse_plugs(ac, x, e_land / n, e_rto / n, state, at_gate, taxi_in)      # (the stops' heat per brake)
    return TurnaroundResult(pd.DataFrame(b.rows), {
        "fit_for_takeoff": _fit_for_takeoff(plugs, judged <= x.takeoff_limit, vmbe is not None and x.v1 <= vmbe),
        "landing_brake_energy_j": e_land / x.landing_heat_share, "landing_brake_heat_j": e_land,
        "peak_brake_temp_after_landing_c": peak_landing - ZERO_C,
        "brake_temp_at_takeoff_c": T_takeoff - ZERO_C, "available_energy_at_takeoff_j": None if budget is None else budget.abe,
        "vmbe_at_takeoff_gs_kt": None if vmbe is None else vmbe / KT,
        "rto_brakes_on_gs_kt": x.v1 / KT, "v1_within_vmbe": None if vmbe is None else x.v1 <= vmbe,
        "takeoff_limit_c": x.takeoff_limit - ZERO_C,
        "takeoff_limit_on": "indicated" if x.heat_path == "network" else "heat-stack",
        "judged_temp_at_takeoff_c": judged - ZERO_C, "below_limit_at_takeoff": judged <= x.takeoff_limit,
        "ground_cooling_needed_min": None if wait is None else wait / 60.0,
        "ground_cooling_until_fit_min": _until_fit(plugs, (wait, vmbe_wait)), "turnaround_min": x.turnaround / 60.0,
        "rto_brake_energy_j": e_rto / x.rto_heat_share, "rto_brake_heat_j": e_rto,
        "peak_brake_temp_after_rto_c": b.stack - ZERO_C,
        **{f"{k}_{q}": getattr(x, f"{k}_{q.removesuffix('_mps2')}") for k in ("landing", "rto")
           for q in ("brake_share", "decel_mps2", "heat_share")},
        **plugs,
        "turnaround_end_s": t_turn_end,
        "oxidation_margin_c": oxidation_margin(ac, max(peak_landing, b.stack)),
    })


def _to_the_takeoff(b: _Brake, x: Turnaround) -> tuple[float, float, int, float]:
    """The sequence up to the takeoff: the landing, the taxi-in with its stops, the turnaround (on
    the ground or gear down), the taxi-out with its stops. Returns the landing's heat [J, all
    brakes], the stack right after it [K], the index of the turnaround's soak in ``b.sequence``
    (what comes before it brings the brake to the gate) and the time the turnaround ends [s]."""
    b.record("start")
    e_land = b.brake("landing", x.landing_mass, x.landing_speed, x.landing_decel, x.landing_brake_share)
    peak_landing = b.stack
    for i in range(x.taxi_stops_in):
        b.cool("taxi-in", x.taxi_gap, x.h_ground)
        b.brake(f"taxi-in stop {i + 1}", x.landing_mass, x.taxi_speed, x.taxi_decel)
    gate = len(b.sequence)
    b.gate_stack = b.stack
    b.cool("turnaround" + (" (gear-down airborne cooling)" if x.cooling == "airborne" else ""), x.turnaround,
           x.h_airborne if x.cooling == "airborne" else x.h_ground, x.cooling == "airborne")
    t_turn_end = b.t
    for i in range(x.taxi_stops_out):
        b.brake(f"taxi-out stop {i + 1}", x.takeoff_mass, x.taxi_speed, x.taxi_decel)
        b.cool("taxi-out", x.taxi_gap, x.h_ground)
    return e_land, peak_landing, gate, t_turn_end


def reading_to_its_peak(ac: AircraftParameters, x: Turnaround, state: np.ndarray) -> float:
    """The temperature sensor's reading [K] at the brake's ``state`` (every node), or its peak
    still to come on the ground, the higher: a reading that lags the stack is judged by where it
    is going, not only where it is (the ground soak from ``state`` until the reading and the fuse
    plug have passed their peaks)."""
    from brake_model.solvers import heat_soak as hs
    s = hs.soak(hs.network(ac, x.wear), 0.0, 0.0, [hs.ground_phase(4 * 3600.0, x.ambient, x.pressure_altitude)],
                to_peak=True, state=state)
    return float(s.temps[I].max())


def _fit_for_takeoff(plugs: dict, below_limit: bool, within_vmbe: bool) -> bool | None:
    """The verdict: the plugs whole after the landing and its taxi-in, the brake at the limit or
    below (on the heat path ``Turnaround.heat_path``'s basis: the lumped stack, or the sensor's
    reading and its peak to come), V1 within the V_MBE the stack at the takeoff allows (plugs that
    melt after the RTO are that RTO's, not the dispatch's). None where the file has no heat path
    for the plugs."""
    melted = plugs["fuse_plug_melts_after_landing"]
    return None if melted is None else (not melted and below_limit and within_vmbe)


def point_mass_stops(ac: AircraftParameters, x: Turnaround) -> Turnaround:
    """The turnaround with its landing and its RTO taken from the point-mass model (the physics
    set's ``turnaround_stops`` "point-mass"): each event's brake share (the heat into the stacks
    over the kinetic energy at brakes on, the wheels' spin included as in C11), its mean
    deceleration (v0 / t, the stop's own time, which C11 follows) and its heat share (the most
    loaded brake's heat over its brake energy: the certification basis of the plugs' margins), from the max-manual stop without reverse at the same mass, ground
    speed and airport, the brakes at the temperature before the landing. The RTO is the cooling
    schedule's reference stop (its engines' rundown from takeoff thrust), refused as that stop is
    where the airplane would still fly."""
    import dataclasses

    from brake_model.apps.landing import Landing, run_point_mass
    from brake_model.laws import atmosphere

    def stop(mass: float, gs: float, braking: str) -> tuple[float, float, float]:
        cas = float(atmosphere.tas_to_cas(gs, x.pressure_altitude, x.ambient))
        s = run_point_mass(ac, Landing(mass=mass, touchdown_cas=cas, braking=braking, reverse=False,
                                       pressure_altitude=x.pressure_altitude, oat=x.ambient, wear=x.wear,
                                       brake_temp=x.initial_temp, soak=False))
        return (s["energy_brakes_j"] / s["kinetic_energy_at_brakes_on_j"], s["mean_decel_mps2"],
                s["brake_heat_worst_brake_j"] / s["brake_energy_worst_brake_j"])
    land_share, land_decel, land_heat = stop(x.landing_mass, x.landing_speed, "max-manual")
    try:
        rto_share, rto_decel, rto_heat = stop(x.takeoff_mass, x.v1, "rto-max-manual")
    except LiftOffError as exc:
        raise LiftOffError(f"{exc} (the turnaround's RTO from brakes_on_gs_kt = {x.v1 / KT:g} kt)") from None
    except ParameterError as exc:
        if exc.name != "touchdown_cas":
            raise
        lo, hi = (float(atmosphere.cas_to_tas(v, x.pressure_altitude, x.ambient)) / KT for v in (20.0, 120.0))
        raise ParameterError("brakes_on_gs_kt", round(x.v1 / KT, 6), "kt", f"[{lo:.1f}, {hi:.1f}]",
                             "at this airport and OAT, the point-mass RTO's brakes-on speeds, 39-233 KCAS") from None
    return dataclasses.replace(x, landing_brake_share=land_share, landing_decel=land_decel, landing_heat_share=land_heat,
                               rto_brake_share=rto_share, rto_decel=rto_decel, rto_heat_share=rto_heat)


def _stop(ac: AircraftParameters, x: Turnaround, mass: float, v0: float, decel: float, temp: float,
          share: float = 1.0) -> Any:
    """One braking event from the stack at ``temp`` [K]: the constant-deceleration solution (C11)
    with its cooling; the brakes get ``share`` of the energy (a heat capacity cap / share in C11)."""
    hs = ac.heat_stack
    assert hs is not None
    area, k = hs.area(x.wear), ac.airplane.k
    if hs.varying_c:
        cap = hs.capacity_law(x.wear)
        return thermal.enthalpy_decel_stop(mass, v0, decel, lambda T_: cap(T_) / share, area, x.h_braking, temp,
                                           x.ambient, k)
    return thermal.constant_decel_stop(mass, v0, decel, hs.heat_capacity(x.wear) / share, area, x.h_braking, temp,
                                       x.ambient, k)


def _takeoff_temp(ac: AircraftParameters, x: Turnaround, at_gate: float, wait: float) -> float:
    """The stack's temperature [K] at the takeoff after ``wait`` [s] on the ground from ``at_gate``
    [K], then the taxi-out's stops, each followed by its gap (as the turnaround's sequence)."""
    T = float(cooling_curve_for(ac, x.h_ground, x.wear, at_gate, x.ambient, np.array([wait]))[-1])
    for _ in range(x.taxi_stops_out):
        s = _stop(ac, x, x.takeoff_mass, x.taxi_speed, x.taxi_decel, T)
        T = float(s.temperature(s.stop_time))
        T = float(cooling_curve_for(ac, x.h_ground, x.wear, T, x.ambient, np.array([x.taxi_gap]))[-1])
    return T


def _ground_cooling_needed(ac: AircraftParameters, x: Turnaround, at_gate: float) -> float | None:
    """The ground wait [s] after the taxi-in for the brakes to be at the takeoff limit at the
    takeoff, the taxi-out's heat included (the root of the takeoff temperature less the limit,
    which falls with the wait; Brent's method to 1 s): 0 when no wait is needed, None when even
    brakes cooled to the OAT would be above it after the taxi-out."""
    return _first_wait(lambda wait: _takeoff_temp(ac, x, at_gate, wait) - x.takeoff_limit)


#: the longest ground wait the cooling needed looks at [s]
LONGEST_WAIT = 48 * 3600.0


def _first_wait(excess: Callable[[float], float]) -> float | None:
    """The ground wait [s] at which ``excess`` (falling with the wait) reaches zero: 0 when it is
    not above zero without a wait, None when it still is after LONGEST_WAIT; Brent's method to 1 s."""
    from scipy.optimize import brentq
    if excess(0.0) <= 0.0:
        return 0.0
    if excess(LONGEST_WAIT) > 0.0:
        return None
    return float(brentq(excess, 0.0, LONGEST_WAIT, xtol=1.0))


def _takeoff_after(ac: AircraftParameters, x: Turnaround, at_gate: np.ndarray,
                   taxi_out: list[tuple]) -> Callable[[float], np.ndarray]:
    """The heat network's state [K] at the takeoff after a ground wait [s] at the gate: the state
    ``at_gate``, one soak of 48 h in the airport's still air read at the wait (linear between its
    steps of at most a minute), then the taxi-out's ``taxi_out`` sequence."""
    from brake_model.solvers import heat_soak as hs
    gate_soak = hs.soak(hs.network(ac, x.wear), 0.0, 0.0, [hs.ground_phase(LONGEST_WAIT, x.ambient, x.pressure_altitude)],
                        state=at_gate)

    def at_takeoff(wait: float) -> np.ndarray:
        state = np.array([np.interp(wait, gate_soak.time, node) for node in gate_soak.temps])
        return _network_through(ac, x, taxi_out, state)
    return at_takeoff


def _indicated_wait(ac: AircraftParameters, x: Turnaround, after: Callable[[float], np.ndarray]) -> float | None:
    """The ground wait [s] at the gate after which the sensor's reading at the takeoff (``after``:
    :func:`_takeoff_after`) and its peak still to come (:func:`reading_to_its_peak`) are at or below
    the takeoff limit, and are for every longer wait: the reading lags the stack and rises for some
    minutes after a landing. The last wait on 120 steps (0 and 1 min to 48 h, evenly in the
    logarithm) whose reading is above the limit, then the root after it by Brent's method to 1 s;
    0 when no wait reads above, None when the longest still does."""
    from scipy.optimize import brentq

    waits = np.concatenate(([0.0], np.geomspace(60.0, LONGEST_WAIT, 119)))

    def excess(wait: float) -> float:
        return reading_to_its_peak(ac, x, after(wait)) - x.takeoff_limit
    over = [k for k, w in enumerate(waits) if excess(w) > 0.0]
    if not over:
        return 0.0
    k = over[-1]
    if k == len(waits) - 1:
        return None
    return float(brentq(excess, waits[k], waits[k + 1], xtol=1.0))


def _vmbe_wait(ac: AircraftParameters, x: Turnaround, stack_after: Callable[[float], float]) -> float | None:
    """The ground wait [s] at the gate after which V1 is within the V_MBE the stack at the takeoff
    allows (``stack_after``: that stack [K] after a wait [s]; it cools with the wait, so V_MBE only
    rises): 0 when no wait is needed, None when 48 h are not enough (V1 beyond the V_MBE of a cold
    brake) (:func:`_first_wait`)."""
    def short(wait: float) -> float:
        t = stack_after(wait)
        if t >= ac.max_heat_stack_temp or energy_budget(ac, x.wear, t).abe <= 0.0:
            return x.v1                                     # no V_MBE at all
        return x.v1 - float(vmbe_for(ac, x.takeoff_mass, brake_temp=t, wear=x.wear).result.ground_speed)
    return _first_wait(short)


def _until_fit(plugs: dict, waits: tuple[float | None, float | None]) -> float | None:
    """The ground wait [min] until the turnaround is fit for the takeoff: the limit's and V_MBE's
    waits, the longer; None when the plugs melt after the landing (no wait mends them), when
    either wait is None, or without a heat path for the plugs."""
    if plugs["fuse_plug_melts_after_landing"] is not False or None in waits:
        return None
    return max(waits) / 60.0  # type: ignore[type-var]


def _network_through(ac: AircraftParameters, x: Turnaround, sequence: list[tuple],
                     state: np.ndarray | None = None, hottest: np.ndarray | None = None) -> np.ndarray:
    """Every node's temperature [K] (stack, housing, wheel, fuse plug, sensor) at the end of
    ``sequence`` (the whole of it: at the takeoff): the heat network taken through the turnaround's
    own sequence from ``x.initial_temp`` (or from every node's ``state``), each stop's heat into
    the stack, each soak as :func:`_soak_through` has it; ``hottest`` (five temperatures) is raised
    in place to each node's highest on the way."""
    from brake_model.solvers import heat_soak as hs
    state = np.full(5, x.initial_temp) if state is None else np.array(state, dtype=float)
    for step in sequence:
        if step[0] == "stop":
            state = hs.stopped_state(ac, step[1], state, x.wear)
        elif step[1] > 0.0:
            temps = _soak_through(ac, x, step[1], step[2], state).temps
            if hottest is not None:
                np.maximum(hottest, temps.max(axis=1), out=hottest)
            state = temps[:, -1].copy()
    return state


def _soak_through(ac: AircraftParameters, x: Turnaround, duration: float, airborne: bool, state: np.ndarray) -> Any:
    """The heat network's soak of ``duration`` [s] from ``state``: on the ground in the airport's
    still air at the OAT or, for the airborne cooling, gear down at the schedule grid's gear-down
    speed and altitude (the airport's where that is higher), in the day's air there (the airport's
    deviation from ISA)."""
    from brake_model.apps.schedule import gear_down_phase
    from brake_model.solvers import heat_soak as hs
    from brake_model.laws import atmosphere
    net = hs.network(ac, x.wear)
    day = x.ambient - float(atmosphere.isa_temperature(x.pressure_altitude))   # the day's ISA deviation aloft too
    phase = (gear_down_phase(net, _gear_down_grid(x), duration, day) if airborne
             else hs.ground_phase(duration, x.ambient, x.pressure_altitude))
    return hs.soak(net, 0.0, 0.0, [phase], state=state)


def _gear_down_grid(x: Turnaround) -> Any:
    """The schedule grid whose gear-down air the turnaround's airborne cooling takes: its altitude,
    or the airport's where that is higher (the gear-down flight is above the airport)."""
    import dataclasses

    from brake_model.scenarios import schedule_grid
    g = schedule_grid()
    return dataclasses.replace(g, gear_down_pressure_altitude=max(g.gear_down_pressure_altitude, x.pressure_altitude))


def _fuse_plugs(ac: AircraftParameters, x: Turnaround, e_land: float, e_rto: float, state: np.ndarray,
                at_gate: np.ndarray, taxi_in: np.ndarray) -> dict:
    # e_land, e_rto: the heat per brake; each stop's energy (and the plugs' margin) on the
    # certification basis is that heat over the stop's heat share
    """The fuse plugs: the ground soak after the landing and its taxi-in, from the brake at the
    gate (``at_gate``, every node: the soak a brake left on the ground would have; a plug or a
    reading that peaked in a long taxi-in, ``taxi_in``, each node's highest there, counts), and after the
    RTO (energies per brake [J]; the certification basis also in million ft-lb, the cooling
    schedule's unit), the RTO's brake as the heat network has it at the takeoff (``state``,
    :func:`_network_through`: its wheel lags the stack by many minutes; its sensor's reading there,
    what a crew reads against a takeoff limit given as a reading). On the lumped heat path the
    network's stack differs from the lumped stack (the paper's C11-C12, for the available energy
    and V_MBE): its heat also goes into the housing and the wheel, and leaves through them."""
    from brake_model.params.tracking import ignoring
    from brake_model.solvers import heat_soak as hs
    # (the soak's BTMS reading is not reported here: its display scale takes no part)
    with ignoring(*(("wheel_thermal", f"btms_scale_{k}") for k in ("low", "high", "max"))):
        land = after_stop(ac, 0.0, float(at_gate[hs.S]), x.ambient, x.pressure_altitude, wear=x.wear, state=at_gate)
        rto = after_stop(ac, e_rto, float(state[hs.S]), x.ambient, x.pressure_altitude, wear=x.wear, state=state,
                         heat_share=x.rto_heat_share)
    if land["fuse_plug_peak_c"] is not None:      # (None: no heat path for the plugs)
        land["fuse_plug_peak_c"] = max(land["fuse_plug_peak_c"], float(taxi_in[hs.P]) - ZERO_C)
        land["fuse_plug_melts"] = land["fuse_plug_melts"] or taxi_in[hs.P] >= land["fuse_plug_melt_c"] + ZERO_C
        land["indicated_peak_c"] = max(land["indicated_peak_c"], float(taxi_in[hs.I]) - ZERO_C)
    return {"fuse_plug_peak_after_landing_c": land["fuse_plug_peak_c"],
            "fuse_plug_melts_after_landing": bool(land["fuse_plug_melts"]) if land["fuse_plug_melts"] is not None
            else None,
            "indicated_peak_after_landing_c": land["indicated_peak_c"],
            "landing_brake_energy_per_brake_j": e_land / x.landing_heat_share, "landing_brake_heat_per_brake_j": e_land,
            "landing_brake_energy_per_brake_mftlb": e_land / x.landing_heat_share / MFTLB,
            "wheel_temp_at_takeoff_c": float(state[hs.W]) - ZERO_C,
            "fuse_plug_temp_at_takeoff_c": float(state[hs.P]) - ZERO_C,
            "indicated_temp_at_takeoff_c": float(state[hs.I]) - ZERO_C,
            # the reading on the airplane's display (a BTMS scale: the B737-800's), None without one
            "indicated_btms_at_takeoff": None if ac.wheel_thermal is None else ac.wheel_thermal.btms(float(state[hs.I])),
            "rto_brake_energy_per_brake_j": e_rto / x.rto_heat_share, "rto_brake_heat_per_brake_j": e_rto,
            "rto_brake_energy_per_brake_mftlb": e_rto / x.rto_heat_share / MFTLB,
            "fuse_plug_peak_after_rto_c": rto["fuse_plug_peak_c"],
            "fuse_plug_peak_after_rto_min": rto["fuse_plug_peak_min"],
            "fuse_plug_melts_after_rto": rto["fuse_plug_melts"],
            "fuse_plug_melt_after_rto_min": rto["fuse_plug_melt_min"],
            "fuse_plug_margin_after_rto_j": rto["fuse_plug_margin_j"]}
