"""The pilot in the host loop: the stopping actions after V1 (or from the touchdown) and the engine
failure at VEF (:class:`Sequence`), and the landing's deceleration-target autobrake
(:class:`Autobrake`)."""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

from brake_model.hosts.jsbsim.conditions import HZ, RtoConditions
from brake_model.hosts.jsbsim.derive import HostLayout
from brake_model.hosts.jsbsim.nodes import Nodes
from brake_model.laws import atmosphere
from brake_model.laws.actuation import autobrake_integral_rate, autobrake_raw_command, autobrake_target, ramp_command
from brake_model.laws.brake_friction import brake_torque, clamping_force
from brake_model.laws.ground_roll import reverse_lever_setting, reverser_thrust_factor
from brake_model.scenarios import RtoProcedure
from brake_model.solvers import brake_unit as bu
from brake_model.units import RANKINE_PER_KELVIN


@dataclass
class Events:
    """What happened when, and the state at brakes-on that the books start from."""

    t_fail: float | None = None
    t_v1: float | None = None
    gs_v1: float = 0.0          #: the ground speed at V1 [m/s]
    t_brakes: float | None = None
    x_brakes: float = 0.0
    cas_brakes: float = 0.0
    ke0: dict[str, float] = field(default_factory=dict)
    #: each wheel's books at brakes on: brake heat, slip and bearing energy [J], wheel speed [rad/s]
    books0: list[tuple[float, float, float, float]] = field(default_factory=list)
    #: each wheel's heat-stack temperature at brakes on [K] (the stacks cool on the takeoff roll)
    temps0: list[float] = field(default_factory=list)
    books_fcs0: dict[str, float] | None = None


class Sequence:
    """The stopping actions after V1 (AC 25-7), each after its delay in the procedure; the
    engine failure at VEF. :meth:`update` runs every step until everything is done."""

    def __init__(self, fdm: Any, n: Nodes, c: RtoConditions, proc: RtoProcedure, layout: HostLayout,
                 effectiveness: float, p_max: float, detent: float = 1.0, deploy: float = 0.0,
                 lever: Callable[[float, float, float, float], float] | None = None) -> None:
        self.fdm, self.n, self.c, self.proc, self.layout = fdm, n, c, proc, layout
        self.eff, self.p_max, self.detent, self.deploy = effectiveness, p_max, detent, deploy
        #: the engine laws' detent setting (solvers.engines.unlapsed_lever), None: the lever's own
        self.lever = lever
        self.vef = math.inf if c.vef is None else c.vef
        self.ev = Events()
        self.failed = self.throttles_idle = self.spoilers_out = False
        self.p_cmd = 0.0
        self.autobrake: Autobrake | None = None      #: the landing's deceleration target (set by the run)

    def fail_engine(self, t: float) -> None:
        """The critical engine really stops (a fuel cutoff: a running-flag reset relights it)."""
        self.fdm["propulsion/active_engine"] = self.layout.engines[0]
        self.fdm["propulsion/cutoff_cmd"] = 1
        self.fdm["propulsion/active_engine"] = -1
        self.n.throttle[0].set_double_value(0.0)
        self.n.pilot_on.set_double_value(1.0)     # the asymmetric thrust: the pilot now steers
        self.failed, self.ev.t_fail = True, t

    def update(self, t: float, vg: float, vc: float, E: np.ndarray) -> bool:
        """Take the actions due at t; True once every action is taken (nothing left to do)."""
        c, p, ev = self.c, self.proc, self.ev
        if vc >= self.vef and not self.failed:
            self.fail_engine(t)
        if ev.t_v1 is None:
            if vc < c.v1 and not c.landing:
                return False
            ev.t_v1, ev.gs_v1 = t, vg
            self.n.pilot_on.set_double_value(1.0)
        since = t - ev.t_v1
        if not self.throttles_idle and since >= p.delay_throttle:
            for th in self.n.throttle:
                th.set_double_value(0.0)
            self.throttles_idle = True
        if not self.spoilers_out and since >= p.delay_spoilers:
            for cmd in self.n.spoiler_cmds:
                cmd.set_double_value(1.0)
            self.spoilers_out = True
        done = self.throttles_idle and self.spoilers_out and not c.reverse_thrust
        if c.reverse_thrust and since >= p.delay_reverse:
            self._reverse(since - p.delay_reverse, vc)
        if since < p.delay_brakes:
            return False
        if ev.t_brakes is None:
            ev.t_brakes, ev.x_brakes, ev.cas_brakes = t, self.n.x.get_double_value(), vc
        if self.autobrake is not None:    # the landing's target: commanded every step to the stop
            self.p_cmd = self.autobrake.command(vg)
            return False
        if c.braking == "autobrake" or p.pedal_time <= 0:
            self.p_cmd = self.p_max       # the RTO setting: maximum pressure at once
        else:                             # the pilot's pedal: full pressure in pedal_time
            self.p_cmd = ramp_command(ev.t_brakes, 0.0, self.p_max / p.pedal_time, self.p_max, t)
        return done and self.p_cmd >= self.p_max

    def _reverse(self, since: float, vc: float) -> None:
        """The reversers, ``since`` [s] after the levers were raised: the sleeves turn the operating
        engines' thrust by the reverser angle arccos(k), k = 1 - (1 + effectiveness) d over the
        deployment time (the best-estimate set; the paper set deploys at once), and the levers go to
        the detent once the sleeves are out (the interlock), back to reverse idle over the cancel
        band (the point-mass model's laws, :mod:`brake_model.laws.ground_roll`), at the engine laws'
        detent setting where given (``lever``: the thrust of a day below the flat rating's corner)."""
        p = self.proc
        deployed = self.deploy <= 0.0 or since >= self.deploy
        # the deployed angle once the sleeves are out, and only then (in their travel it stays short
        # of it by more than the engine's test of it, engines.DEPLOYED_MARGIN_RAD: the spool follows
        # the levers from the same step as the levers move)
        k = -self.eff if deployed else max(reverser_thrust_factor(since, 0.0, self.deploy, self.eff),
                                           -self.eff + 1e-6)
        setting = (reverse_lever_setting(self.detent, vc, p.reverse_cancel_speed, p.reverse_cancel_band) if deployed
                   else 0.0)
        if deployed and self.lever is not None:
            n = self.n
            setting = self.lever(setting, n.mach.get_double_value(), n.delta.get_double_value(),
                                 n.temp_r.get_double_value() / (atmosphere.T0 * RANKINE_PER_KELVIN))
        for i, (rev, th) in enumerate(zip(self.n.reverser, self.n.throttle)):
            if i == 0 and self.failed:
                continue
            rev.set_double_value(math.acos(k))
            th.set_double_value(setting)


class Autobrake:
    """The landing's deceleration-target autobrake in the host loop: the law of
    :mod:`brake_model.laws.actuation` (feed-forward plus integral with back-calculation), its
    integral advanced by explicit Euler at the host's step from the measured deceleration (the
    ground speed's change over the step), the friction at the hottest brake's temperature."""

    def __init__(self, target: float, low_speed: tuple[float, float, float] | None, gains: Any, unit: np.ndarray,
                 mass: float, brakes: int, v0: float, temp_of: Any) -> None:
        R = unit[bu.U_R]
        self.U, self.target, self.gains, self.temp_of = unit, target, gains, temp_of
        self.low = low_speed if low_speed is not None else (target, 0.0, 1.0)
        self.torque_ff_per_target = R * (mass + brakes * unit[bu.U_I] / (R * R)) / brakes
        self.integral, self.v_prev, self.dt = 0.0, v0, 1.0 / HZ

    def command(self, vg: float) -> float:
        """The pressure command [Pa] of this step, from the ground speed [m/s] now."""
        U = self.U
        accel = (vg - self.v_prev) / self.dt
        self.v_prev = vg
        mu = max(bu.unit_brake_mu(U, 0, self.temp_of()), 1e-3)
        per_pa = brake_torque(mu, U[bu.U_RB], clamping_force(1.0, U[bu.U_AP]), U[bu.U_ROTORS])
        a_t = autobrake_target(vg, self.target, *self.low)
        raw = autobrake_raw_command(self.torque_ff_per_target * a_t, U[bu.U_TAUF], per_pa, self.integral)
        p = min(max(raw, 0.0), U[bu.U_PMAX])
        self.integral += self.dt * autobrake_integral_rate(self.gains.integral_gain, a_t, accel, p - raw,
                                                           self.gains.tracking_time)
        return p
