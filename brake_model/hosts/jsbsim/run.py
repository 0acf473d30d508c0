"""One coupled run (a rejected takeoff, or a landing from the touchdown): JSBSim flies the airplane
derived from its host, the brake model (:mod:`brake_model.solvers.cosim`) advances every braked
wheel each step; :func:`run_rto` builds and runs one."""
from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Any

from brake_model._checks import check, check_choice
from brake_model._quiet import QuietStdout
from brake_model.errors import LiftOffError, ParameterError, SolverError
from brake_model.hosts.jsbsim import summary as _summary
from brake_model.hosts.jsbsim.conditions import HZ, RtoConditions, RtoResult
from brake_model.hosts.jsbsim.derive import HostLayout, host_spec, set_mass
from brake_model.hosts.jsbsim.instances import drop, instance, rearm
from brake_model.hosts.jsbsim.loop import FREE_ROLL_STEPS, Loop
from brake_model.hosts.jsbsim.nodes import Nodes
from brake_model.hosts.jsbsim.pilot import Autobrake, Sequence
from brake_model.laws import atmosphere
from brake_model.params import AircraftParameters
from brake_model.scenarios import rto_procedure
from brake_model.solvers import brake_unit as bu
from brake_model.solvers import cosim_kernel as _kernel
from brake_model.solvers.cosim import GearBrakes
from brake_model.solvers.engines import require_reverser_fields, unlapsed_lever
from brake_model.units import FT, G0_FPS2, KT, RANKINE_PER_KELVIN, SLUG

#: the true airspeed of the priming initialisation [ft/s] (see JsbsimRto._initial_conditions)
PRIME_SPEED_FPS = 100.0


#: JSBSim's earth radius in its standard atmosphere's geopotential-to-geometric conversion
#: (FGStandardAtmosphere::EarthRadius, 6,356,766 m) [ft]
JSBSIM_EARTH_RADIUS_FT = 6_356_766.0 / FT


def host_atmosphere(pressure_altitude: float, oat: float | None) -> tuple[float, float]:
    """(terrain elevation [ft], temperature bias [R]) that put JSBSim's runway at the pressure
    altitude [m] with the OAT [K] (None: ISA). JSBSim's standard atmosphere integrates the
    pressure through the biased temperatures, so a bias alone moves the pressure at an elevation
    (10,000 ft on a 50 C day reads about 8,400 ft of pressure altitude): in its troposphere the pressure
    ratio is ((T0 + dT - L h) / (T0 + dT))^(g/RL) at geopotential h, so the runway is where that
    equals ISA's at the pressure altitude with T0 + dT - L h = OAT:
        T0 + dT = OAT T0 / T_ISA(h_p),   h = (T0 + dT - OAT) / L,
    h then made geometric as JSBSim does, r h / (r - h)."""
    t_isa = float(atmosphere.isa_temperature(pressure_altitude))
    t = t_isa if oat is None else oat
    t0_biased = t * atmosphere.T0 / t_isa
    h = (t0_biased - t) / atmosphere.LAPSE / FT
    return JSBSIM_EARTH_RADIUS_FT * h / (JSBSIM_EARTH_RADIUS_FT - h), (t0_biased - atmosphere.T0) * RANKINE_PER_KELVIN


@dataclass
class Prepared:
    """A run prepared up to its takeoff roll (:meth:`JsbsimRto._prepare`)."""

    fdm: Any
    layout: HostLayout
    n: Nodes
    gears: list[GearBrakes]
    loop: Loop
    cg_height: float


class JsbsimRto:
    """One coupled RTO: build with a parameter set and conditions, then :meth:`run`."""

    def __init__(self, ac: AircraftParameters, cond: RtoConditions) -> None:
        self.ac, self.c = ac, self._validated(ac, cond)
        self.proc = cond.procedure or rto_procedure("rto")

    @staticmethod
    def _validated(ac: AircraftParameters, c: RtoConditions) -> RtoConditions:
        host_spec(ac)
        ac.require("heat_stack", "friction", "tire", "wheel", "actuator", "engines")
        ac.airplane.check_mass(c.mass, ac.label)
        check("v1", c.v1, "m/s", lo=20.0, hi=130.0)
        if c.vef is not None:
            check("vef", c.vef, "m/s", lo=10.0, hi=130.0)
            if c.vef > c.v1:
                raise ParameterError("vef", c.vef / KT, "kt", f"<= V1 = {c.v1 / KT:g}", "engine failure after V1")
        if c.start_speed is not None:
            check("start_speed", c.start_speed, "m/s", lo=1.0, hi=c.v1)
        check("wear", c.wear, "-", lo=0.0, hi=1.0)
        check("brake_temp", c.brake_temp, "K", lo=0.0, lo_open=True, why="below absolute zero")
        check("alpha", c.alpha, "W/(m^2 K)", lo=0.0, hi=10_000.0)
        check("slope", c.slope, "rad", lo=-0.05, hi=0.05)
        check("headwind", c.headwind, "m/s", lo=-30.0, hi=50.0)
        if c.fuel is not None and c.fuel >= c.mass:
            raise ParameterError("fuel", c.fuel, "kg", f"< mass = {c.mass:g}")
        check_choice("braking", c.braking, ("max-manual", "autobrake", "decel-target"))
        if c.landing and (c.start_speed is None or c.vef is not None):
            raise ParameterError("start_speed", "(missing)", "m/s", "the touchdown CAS",
                                 "a landing starts rolling at its touchdown speed, without an engine failure")
        if c.braking == "decel-target":
            ac.require("autobrake")
            if not c.landing or c.decel is None:
                raise ParameterError("decel", "(missing)" if c.decel is None else c.decel, "m/s^2", "(0, 15]",
                                     "the deceleration-target autobrake is a landing's, with its target")
            check("decel", c.decel, "m/s^2", lo=0.0, lo_open=True, hi=15.0)
            if c.decel_low_speed is not None:
                low, v_sw, blend = c.decel_low_speed
                check("decel_low_speed target", low, "m/s^2", lo=0.0, lo_open=True, hi=15.0)
                check("decel_low_speed switch speed", v_sw, "m/s", lo=0.0)
                check("decel_low_speed blend", blend, "m/s", lo=0.0, lo_open=True)
        elif c.decel_low_speed is not None:
            raise ParameterError("decel_low_speed", str(c.decel_low_speed), "-", "none",
                                 "only the deceleration-target autobrake uses it")
        return c

    def run(self) -> RtoResult:
        ac, c = self.ac, self.c
        fdm, layout, fresh = instance(ac, c.main_gear_share, c.slope != 0.0)
        try:
            with QuietStdout():
                if not fresh:
                    rearm(fdm, layout)
                return self._simulate(fdm, layout)
        except BaseException:
            drop(ac, c.main_gear_share, c.slope != 0.0)   # a run cut short leaves no instance behind
            raise

    def _initial_conditions(self, fdm: Any, layout: HostLayout) -> None:
        """Standing (or rolling at the start speed) on the runway, trimmed on the ground; the wind
        after the trim (JSBSim's trim resets it)."""
        c = self.c
        set_mass(fdm, layout, c.mass, c.fuel)
        fdm.set_dt(1.0 / HZ)
        elevation_ft, bias_r = host_atmosphere(c.pressure_altitude, c.oat)
        fdm["ic/terrain-elevation-ft"] = elevation_ft
        fdm["atmosphere/delta-T"] = bias_r
        fdm["ic/h-agl-ft"] = layout.spec.initial_height_ft
        fdm["ic/psi-true-deg"] = 0.0
        # JSBSim keeps b/2V and c/2V from the last time V was above 0.1 ft/s: an initialisation at
        # one speed first, so that a run from rest does not depend on what the instance ran before
        fdm["ic/vt-fps"] = PRIME_SPEED_FPS
        fdm.run_ic()
        fdm["ic/vc-kts"] = (0.0 if c.start_speed is None else c.start_speed) / KT
        if c.headwind and c.start_speed is not None:
            # the wind comes after the trim: the ground speed now is the true airspeed less the
            # headwind (from rest it stays zero; JSBSim's ground speed is a magnitude, so a negative
            # one would roll the airplane backwards)
            vg = fdm["ic/vt-kts"] - c.headwind / KT
            if vg <= 0.0:
                raise ParameterError("start_speed", c.start_speed / KT, "kt", f"> the headwind, {c.headwind / KT:g}",
                                     "the airplane would roll backwards")
            fdm["ic/vg-kts"] = vg
        if c.landing:                   # the landing flaps count as used where they act
            from brake_model.params.tracking import replay
            replay([("jsbsim", "landing_flaps_deg")])
        landing_flap = layout.landing_flap_command if c.landing else None
        fdm["fcs/flap-cmd-norm"] = landing_flap if landing_flap is not None else layout.flap_command
        fdm.run_ic()
        fdm.get_propulsion().init_running(-1)
        try:
            fdm.do_trim(2)          # on the ground: the gear's loads balance the weight less the lift
        except Exception as exc:    # jsbsim.TrimFailureError (a RuntimeError): no balance on the gear
            raise LiftOffError(f"JSBSim cannot trim the airplane on its gear at {fdm['ic/vc-kts']:.0f} KCAS and "
                              f"{c.mass:,.0f} kg (at that speed the lift may carry it: start slower or heavier)"
                              ) from exc
        if c.headwind:
            fdm["atmosphere/wind-north-fps"] = -c.headwind / FT

    def _gears(self, layout: HostLayout, v_start: float, ambient: float) -> list[GearBrakes]:
        ac, c = self.ac, self.c
        hs = ac.heat_stack
        assert hs is not None
        U = bu.unit_parameters(ac, bu.UnitOptions(surface=c.surface, wear=c.wear, cooling="constant", alpha=c.alpha,
                                                  air_density=1.0, air_temp=ambient, anti_skid=c.anti_skid))
        return [GearBrakes(U, 1.0 / HZ, v_start, wheels=layout.wheels_per_contact, initial_temp=c.brake_temp)
                for _ in layout.mains]

    def _simulate(self, fdm: Any, layout: HostLayout) -> RtoResult:
        run = self._prepare(fdm, layout)
        self._free_roll(run.loop, self.first_action_kt())
        return self._reject(run)

    def _prepare(self, fdm: Any, layout: HostLayout) -> "Prepared":
        """Everything before the takeoff roll: the initial conditions, the nodes, the brake units'
        bank, the pilot and the loop, the wheels rolling free. Only the pilot (:meth:`_sequence`)
        depends on V1 and VEF: a shared roll (:mod:`~brake_model.hosts.jsbsim.shared`) prepares once."""
        c = self.c
        self._initial_conditions(fdm, layout)
        n = Nodes(fdm, layout)
        n.slope.set_double_value(-n.mass.get_double_value() * G0_FPS2 * math.sin(c.slope))  # downhill pushes
        # the pilot's references: the heading and the centreline at the start
        n.node("bm/psi0-rad").set_double_value(n.node("attitude/psi-rad").get_double_value())
        n.node("bm/lon0-rad").set_double_value(n.node("position/long-gc-rad").get_double_value())
        n.node("bm/r-cos-lat-m").set_double_value(6_378_137.0 * math.cos(fdm["position/lat-gc-rad"]))
        ambient = c.oat if c.oat is not None else float(atmosphere.isa_temperature(c.pressure_altitude))
        if c.brake_ambient is not None:
            ambient = check("brake_ambient", c.brake_ambient, "K", lo=0.0, lo_open=True)
        gears = self._gears(layout, n.vg.get_double_value() * FT, ambient)
        cg_height = n.node("position/h-agl-ft").get_double_value() * FT     # after the ground trim
        max_steps = int((2.0 * self.proc.time_limit + self.proc.delay_brakes + 1.0) * HZ)
        S = GearBrakes.bank(gears, ambient, record_rows=max_steps if c.history else 0)
        E = GearBrakes.inputs(S)
        seq = self._sequence(fdm, n, layout, gears, E)
        for th in n.throttle:          # takeoff thrust from brake release (or from the start speed); idle landing
            th.set_double_value(0.0 if c.landing else 1.0)
        loop = Loop(fdm, n, seq, S, E, c.history, gears[0].P, layout.wheels_per_contact)
        _kernel.warm_up()
        self._t0 = fdm.get_sim_time()
        self._wall0 = time.perf_counter()
        loop.v_prev = n.vg.get_double_value() * FT
        loop.free_roll(0.0)
        return Prepared(fdm, layout, n, gears, loop, cg_height)

    def _sequence(self, fdm: Any, n: Nodes, layout: HostLayout, gears: list[GearBrakes], E: Any) -> Sequence:
        """The pilot of this run (its V1 and VEF; the landing's autobrake)."""
        c, ac = self.c, self.ac
        eng = ac.engines
        assert eng is not None
        # the reversers' fields only where they act (unused_parameters reports the others)
        eff, detent = (eng.reverser_effectiveness, eng.reverse_detent_throttle) if c.reverse_thrust else (0.0, 1.0)
        # the engine laws' sleeves deploy over their time (the host's own engines: at once)
        deploy, lever = 0.0, None
        if c.reverse_thrust and ac.physics.host_engines == "laws":
            require_reverser_fields(ac)
            deploy, lever = eng.reverser_deploy_time, unlapsed_lever(ac, c.pressure_altitude)
        seq = Sequence(fdm, n, c, self.proc, layout, eff, ac.friction.max_pressure, detent, deploy,  # type: ignore
                       lever)
        if c.braking == "decel-target":
            seq.autobrake = Autobrake(c.decel, c.decel_low_speed, ac.autobrake, gears[0].P, c.mass,  # type: ignore
                                       ac.airplane.braked_wheels,
                                       n.vg.get_double_value() * FT, lambda: float(E[_kernel.E_TMAX]))
        return seq

    def first_action_kt(self) -> float:
        """The CAS of the first action (VEF or V1) [kt]: up to it JSBSim rolls alone (0: a landing)."""
        c = self.c
        return 0.0 if c.landing else min(c.v1, math.inf if c.vef is None else c.vef) / KT

    def _reject(self, run: "Prepared") -> RtoResult:
        """From the free roll's end (the first action's speed) to the summary: the actions at VEF
        and V1, brakes on, the stop, the books, the hold."""
        c, ac, loop, n, fdm = self.c, self.ac, run.loop, run.n, run.fdm
        seq, E, gears = loop.seq, loop.E, run.gears
        self._roll_on(loop, self.first_action_kt())
        self._brakes_on(loop, gears)
        v_final = self._stop(loop)
        wall = time.perf_counter() - self._wall0
        books = _summary.books(n, seq.ev, E)
        # the summary of the stop (where it ended, its books), before the hold creeps on the parking brake
        summary = _summary.summary(ac, c, _summary.Record(gears=gears, ev=seq.ev, books=books, t_end=loop.t, wall=wall,
                                        steps=loop.steps, E=E, n=n, v_final=v_final))
        for r, mu in zip(n.roll, loop.mu_roll):
            r.set_double_value(mu)      # the co-simulated brakes let go
        summary["hold_max_ground_speed_kt"] = self._hold(fdm, n) if c.hold else None
        hist = _summary.history(ac, gears, loop.rows, loop.S) if c.history else None
        summary["cg_height_at_rest_m"] = run.cg_height if c.start_speed is None else None
        _laws_that_acted(ac, c, float(E[_kernel.E_TMAX]), self._free_rolled)
        return RtoResult(summary, hist)

    def _free_roll(self, lp: "Loop", first: float) -> None:
        """From brake release (or the start speed) up to the CAS ``first`` [kt], JSBSim alone (the
        tightest loop; nothing when recording a history: :meth:`_roll_on` records every step).
        The wheels roll free: JSBSim carries them, each main contact's friction its rolling
        coefficient plus the free-rolling tire force over its load (the wheels' inertia and
        bearings, :meth:`Loop.free_roll`), renewed every FREE_ROLL_STEPS steps from the start.
        A call with a higher ``first`` goes on as one call would have gone (the renewals and the
        time-limit checks stay on the same steps): a shared roll stops at each case's first action."""
        if lp.rows is not None:
            return
        c, proc, n = self.c, self.proc, lp.n
        get_vg, get_vc, run = n.vg.get_double_value, n.vc.get_double_value, self._stepper(lp.fdm)
        dt = 1.0 / HZ
        while get_vc() < first:
            k = lp.steps % FREE_ROLL_STEPS          # the steps already taken in this renewal's block
            if k == 0 and lp.t > proc.time_limit:
                raise SolverError(f"the airplane did not reach V1 = {c.v1 / KT:.1f} KCAS within "
                                  f"{proc.time_limit:g} s (CAS {get_vc():.1f} kt){_starved(lp.fdm)}", lp.t)
            k0 = k
            while k < FREE_ROLL_STEPS and get_vc() < first:
                run()
                k += 1
            lp.steps += k - k0
            lp.t = lp.steps * dt
            if k == FREE_ROLL_STEPS:
                vg = get_vg() * FT
                lp.free_roll((vg - lp.v_prev) / (FREE_ROLL_STEPS * dt))
                lp.v_prev = vg

    def _roll_on(self, lp: "Loop", first: float) -> None:
        """From the first action's CAS ``first`` [kt] to brakes-on: the pilot's actions at VEF and
        V1, the wheels still free (renewed as in :meth:`_free_roll`). With a history, the whole
        takeoff roll, the brake units advanced at zero pressure to record them."""
        c, proc, seq, n = self.c, self.proc, lp.seq, lp.n
        get_vg, get_vc, run = n.vg.get_double_value, n.vc.get_double_value, self._stepper(lp.fdm)
        dt = 1.0 / HZ
        while True:
            vg = get_vg() * FT
            if lp.steps % FREE_ROLL_STEPS == 0 and lp.steps:
                lp.free_roll((vg - lp.v_prev) / (FREE_ROLL_STEPS * dt))
                lp.v_prev = vg
            # after V1 the actions go on though the speed falls below it (a procedure that brakes
            # after the throttles: without this the brakes never came on)
            if lp.rows is not None or get_vc() >= first or seq.ev.t_v1 is not None:
                seq.update(lp.t, vg, get_vc() * KT, lp.E)
                if seq.ev.t_brakes is not None:
                    return
            if seq.ev.t_v1 is None and lp.t > proc.time_limit:
                raise SolverError(f"the airplane did not reach V1 = {c.v1 / KT:.1f} KCAS within "
                                  f"{proc.time_limit:g} s (CAS {get_vc():.1f} kt){_starved(lp.fdm)}", lp.t)
            if lp.rows is not None:
                lp.load()
                lp.step(lp.S, vg, 0.0)
                lp.rows.append(lp.record())
            run()
            lp.steps += 1
            lp.t += dt

    def _brakes_on(self, lp: "Loop", gears: list[GearBrakes]) -> None:
        """The brakes come on: without a history, the brake units catch up with the takeoff roll
        (they cooled at zero pressure, the wheels roll free); the books start from here (the state
        after the last step, before the next)."""
        n, E, seq = lp.n, lp.E, lp.seq
        self._free_rolled = lp.steps > 0      # a JSBSim step with the wheels rolling free
        vg = n.vg.get_double_value() * FT
        lp.load()
        if lp.rows is None and lp.steps:
            _kernel.idle_steps(lp.S, vg, lp.steps)
        seq.ev.ke0 = dict(m=n.mass.get_double_value() * SLUG, v=vg, v2=n.speed2(), h=n.h.get_double_value() * FT,
                          rot=sum(g.kinetic_energy() for g in gears), t=lp.t)
        seq.ev.books0 = [(ws.e_brake, ws.e_slip, ws.e_bearing, ws.w) for g in gears for ws in g.wheels]
        seq.ev.temps0 = [ws.T for g in gears for ws in g.wheels]
        E[_kernel.E_WORK] = 0.0
        n.books_on.set_double_value(1.0)

    def _stop(self, lp: "Loop") -> float:
        """From brakes-on to the stop, coupled: each step the braked contacts' loads in, every brake
        unit advanced in one compiled call, each contact's force applied through its friction
        (mu_roll + F / N), JSBSim stepped. Returns the ground speed at the stop [m/s]."""
        proc, seq, n, E = self.proc, lp.seq, lp.n, lp.E
        get_vg, get_vc, run, advance = (n.vg.get_double_value, n.vc.get_double_value, self._stepper(lp.fdm),
                                        lp.advance)
        rows, record = lp.rows, lp.record
        dt, t, steps = 1.0 / HZ, lp.t, lp.steps
        t_limit, stop_speed = t + proc.time_limit, proc.stop_speed
        stopping, first = False, True
        try:
            while True:
                vg = get_vg() * FT
                if not stopping:
                    stopping = seq.update(t, vg, get_vc() * KT, E)
                if vg < stop_speed or t > t_limit:
                    if vg < stop_speed:
                        return vg
                    raise SolverError(f"the airplane did not stop within {proc.time_limit:g} s of brakes on", t)
                advance(vg, seq.p_cmd)
                if rows is not None:
                    rows.append(record())
                run()
                steps += 1
                t += dt
                if first:
                    # JSBSim's sums hold, after the first step with brakes on, the work of every step
                    # before it (see add_systems): the stop's books start from here
                    seq.ev.books_fcs0 = {g: nd.get_double_value() for g, nd in n.energy.items()}
                    first = False
        finally:
            lp.t, lp.steps = t, steps


    def _stepper(self, fdm: Any) -> Any:
        """One JSBSim step: fdm.run, and the user's on_step(fdm, t) after it when given (t the
        time [s] from the start of the run)."""
        hook = self.c.on_step
        if hook is None:
            return fdm.run
        t0 = self._t0       # the run's start (the takeoff roll and the stop each make a stepper)

        def step() -> None:
            fdm.run()
            hook(fdm, fdm.get_sim_time() - t0)
        return step

    def _hold(self, fdm: Any, n: Nodes) -> float:
        """Held by the brakes afterwards: below the stop speed the co-simulated tire force vanishes
        with the slip (regularised at standstill), so the parking brake (JSBSim's own brakes, static
        friction) holds the airplane against the idle thrust; the highest ground speed [kt] over
        the procedure's hold time."""
        fdm["fcs/left-brake-cmd-norm"] = 1.0
        fdm["fcs/right-brake-cmd-norm"] = 1.0
        vmax = 0.0
        for _ in range(int(self.proc.hold_time * HZ)):
            fdm.run()
            vmax = max(vmax, n.vg.get_double_value() * FT)
        return vmax / KT


def _laws_that_acted(ac: AircraftParameters, c: RtoConditions, peak: float, free_rolled: bool) -> None:
    """The fields of laws that did not act in this run take no part (params.tracking reports them
    unused): the fade coefficient of stacks that stayed at or below the fade onset [K] (B4); the
    engines' rundown in a landing at idle throughout (no reverse); the smoothing of the wheels'
    bearing friction where they never rolled free (a landing braked from the touchdown: only the
    free roll, :meth:`Loop.free_roll`, smooths it; the brake units' kernel takes the bearing's
    friction as set-valued, with a stick test)."""
    from brake_model.params.tracking import unused_unless
    fr = ac.friction
    if fr is not None and fr.model == "fade":
        unused_unless(peak > fr.fade_onset_temp, ("friction", "fade_coefficient"))
    # the engine laws' landing has no rundown (its reversers spool up from idle, and follow the
    # levers down at once once out); the host's own engines count it in a reverse landing, as the
    # point-mass paper set's reverse ramps over it
    rundown = not c.landing or (c.reverse_thrust and ac.physics.host_engines != "laws")
    if ac.physics.host_engines == "laws":
        # the spool-up and the sleeves act in reverse only (the trim starts the takeoff spooled up);
        # the effectiveness is written into the host's engine (its deployed angle) for every run
        for field in ("spool_up_time", "reverser_deploy_time", "reverser_effectiveness"):
            unused_unless(c.reverse_thrust, ("engines", field))
    unused_unless(rundown, ("engines", "spool_down_time"))
    unused_unless(free_rolled, ("wheel", "friction_smoothing_speed"))


def _starved(fdm: Any) -> str:
    """Why a takeoff roll fell short, when it is the fuel: the tanks ran dry (a run with too little
    fuel on board; JSBSim's engines starve silently)."""
    empty = fdm["propulsion/total-fuel-lbs"] <= 0.01
    return ": the fuel on board ran out and the engines starved (carry more fuel)" if empty else ""


def run_rto(ac: AircraftParameters, cond: RtoConditions) -> RtoResult:
    """Build and run one coupled JSBSim RTO."""
    return JsbsimRto(ac, cond).run()
