"""Brake controllers: the pilot's maximum manual braking, a deceleration-target autobrake, and a
sampled anti-skid.

The anti-skid is a digital controller: it decides only at its sample instants and changes the
pressure-command schedule of its actuator between integrator segments, never inside the
right-hand side. The compiled runner calls :meth:`AntiSkid.decide` at every sample instant; the
solve_ivp runner uses zero-crossing events of the slip only to know at which sample instant the
next decision can change anything, and calls it there.
"""
from __future__ import annotations

import math
from typing import Callable

import numpy as np

from brake_model._jit import jitable
from brake_model.components.base import Component, StateVar
from brake_model.laws.tire_friction import slip
from brake_model.laws.actuation import autobrake_integral_rate, autobrake_raw_command, autobrake_target
from brake_model.components.brake import Actuator, FrictionPair
from brake_model.components.plant import AirplaneMotion, GroundLoads
from brake_model.components.wheel import Wheel


#: anti-skid modes
APPLY, RELEASE = 0, 1


@jitable(hot=True)
def antiskid_decision(mode: int, slip: float, p_now: float, s_hi: float, s_lo: float, release_factor: float,
                      deep_skid: float, dumped: bool) -> tuple[int, float, bool]:
    """One sampled anti-skid decision, shared by the ODE model and the co-simulation kernel.

    Returns (new mode, new pressure-limit level [Pa] or -1 for no change, dumped). In APPLY a slip
    above s_hi releases to release_factor * p_now (to 0 in a deep skid, slip > deep_skid); in
    RELEASE a slip below s_lo reapplies (the caller ramps the limit up); a skid deepening past
    deep_skid during a release dumps the pressure.
    """
    if mode == APPLY and slip > s_hi:
        deep = slip > deep_skid
        return RELEASE, (0.0 if deep else release_factor * p_now), deep
    if mode == RELEASE:
        if slip < s_lo:
            return APPLY, -1.0, False
        if slip > deep_skid and not dumped:
            return RELEASE, 0.0, True
    return mode, -1.0, dumped

class Autobrake(Component):
    """Deceleration-target autobrake: p_cmd = clip(p_ff + I, 0, p_max) for every brake.

    Feed-forward: the brake torque that decelerates the airplane and its spinning wheels at the
    target with no other force, p_ff = (R M k a_t - sum tau_f) / (n tau_cap(1 Pa, mu_BP(T))), with
    k = 1 + sum I / (M R^2) and tau_cap the brake torque per pascal (B1-B3). The integral removes what drag, thrust, rolling friction and slope
    add, with back-calculation anti-windup (Astrom & Hagglund, *Advanced PID Control*, 2006,
    sec. 3.5): dI/dt = K_i (a_t - a) + mean_j(p_cmd,j - p_raw,j) / T_t, where p_raw is the
    command before clipping to [0, p_max]. The right-hand side stays continuous when the command
    saturates (conditional integration would switch dI/dt on and off there, a sliding mode that
    stalls a stiff integrator). Parameters: target a_t [m/s^2], K_i [Pa/(m/s^2)/s], tracking
    time T_t [s], onset time [s]; ``low_speed`` = (target [m/s^2], switch speed, blend [m/s]):
    another target below a ground speed (the 737's MAX), a_t(V) of
    :func:`brake_model.laws.actuation.autobrake_target`, in the feed-forward and the integral.
    """

    def __init__(self, name: str, target: float, loads: GroundLoads, brakes: list[FrictionPair],
                 wheels: list[Wheel], stacks: list[Component], p_max: float, ki: float,
                 tracking_time: float, t_on: float = 0.0,
                 low_speed: tuple[float, float, float] | None = None) -> None:
        super().__init__(name)
        self.target = self.param("target", target, "m/s^2", lo=0.0, lo_open=True, hi=15.0)
        # below a switch speed another target (autobrake_target): (target [m/s^2], speed, blend [m/s])
        low, v_sw, blend = low_speed if low_speed is not None else (target, 0.0, 1.0)
        self.low_target = self.param("low_speed_target", low, "m/s^2", lo=0.0, lo_open=True, hi=15.0)
        self.switch_speed = self.param("switch_speed", v_sw, "m/s", lo=0.0)
        self.blend = self.param("switch_blend", blend, "m/s", lo=0.0, lo_open=True)
        self.a_t = self.target
        self.ki = self.param("ki", ki, "Pa/(m/s^2)/s", lo=0.0)
        self.t_track = self.param("tracking_time", tracking_time, "s", lo=0.0, lo_open=True)
        self.t_on = t_on
        self.loads, self.brakes, self.wheels = loads, brakes, wheels
        self.p_max = p_max
        self.states = (StateVar("integral", "Pa", 0.0),)
        # it needs each stack's temperature (for mu_BP), not the friction pairs' outputs, so that
        # an ideal actuator (p = p_cmd) can depend on it without an algebraic loop
        self.stack_ports = [b.heat.node.ports[0] for b in brakes]  # type: ignore[union-attr]
        self.depends_on = tuple(stacks)
        self.p_cmd = [0.0] * len(brakes)
        self.windup = 0.0          # mean (p_cmd - p_raw) [Pa]
        m = loads.M
        r = sum(w.count * w.R for w in wheels) / loads.n
        # total brake torque that decelerates airplane and wheels at 1 m/s^2, per real brake
        self.torque_ff_per_target = r * (m + loads.I_over_R2) / loads.n
        self.tau_f = sum(w.count * w.tau_f for w in wheels) / loads.n

    def outputs(self, t, y):
        if t < self.t_on:
            self.p_cmd = [0.0] * len(self.brakes)
            self.windup = 0.0
            return
        integ = y[self.offset]
        out = []
        windup = 0.0
        self.a_t = autobrake_target(self.loads.motion.v, self.target, self.low_target, self.switch_speed, self.blend)
        torque_ff = self.torque_ff_per_target * self.a_t
        for b, port in zip(self.brakes, self.stack_ports):
            mu = max(b.friction_mu(port.T), 1e-3)
            p = autobrake_raw_command(torque_ff, self.tau_f, b.torque_capacity(1.0, mu), integ)
            p_sat = min(max(p, 0.0), self.p_max)
            windup += p_sat - p
            out.append(p_sat)
        self.p_cmd = out
        self.windup = windup / len(out)

    def derivatives(self, t, y, dydt):
        if t < self.t_on:
            return
        dydt[self.offset] = autobrake_integral_rate(self.ki, self.a_t, self.loads.accel, self.windup, self.t_track)


class AutobrakeDemand:
    """Adapter: the autobrake's command of one brake as an actuator demand source."""

    def __init__(self, autobrake: Autobrake, index: int) -> None:
        self.ab, self.i = autobrake, index

    def __call__(self, t: float) -> float:
        return self.ab.p_cmd[self.i]


class AntiSkid:
    """Sampled anti-skid of one wheel (threshold logic with hysteresis, as in Mark II-type systems).

    Modes: APPLY (the pressure limit ramps up from the last release level at
    ``reapply_rate`` [Pa/s]; no limit before the first skid) and RELEASE (the limit drops to
    ``release_factor`` times the pressure at detection). At each sample instant
    (``sample_time`` [s]): in APPLY, slip > s_hi -> RELEASE; in RELEASE, slip < s_lo -> APPLY; a
    slip above ``deep_skid`` dumps the pressure. Below ``min_speed`` [m/s] the limit is lifted.
    """

    def __init__(self, name: str, wheel: Wheel, actuator: Actuator, motion: AirplaneMotion, s_hi: float,
                 s_lo: float, sample_time: float, release_factor: float, reapply_rate: float, min_speed: float,
                 deep_skid: float, v_eps: float) -> None:
        if not 0.0 < s_lo < s_hi < 1.0:
            from brake_model.errors import ParameterError
            raise ParameterError(f"{name}.slip_limits", (s_lo, s_hi), "-", "0 < reapply < release < 1",
                                 "slip limits reversed")
        self.name, self.wheel, self.actuator, self.motion = name, wheel, actuator, motion
        self.s_hi, self.s_lo = s_hi, s_lo
        self.Ts, self.release_factor, self.reapply_rate = sample_time, release_factor, reapply_rate
        self.min_speed, self.v_eps = min_speed, v_eps
        self.mode = APPLY
        self.pending: float = math.inf
        self.DEEP_SKID = deep_skid
        self.dumped = False
        self.active = True
        self.cycles = 0

    def slip_of(self, y: np.ndarray) -> float:
        v = y[self.motion.offset + 1]
        return slip(v, y[self.wheel.offset], self.wheel.R, self.v_eps)

    def events(self) -> list[Callable[[float, np.ndarray], float]]:
        """Continuous zero-crossing functions of the thresholds that matter now (slip thresholds
        of the current mode, and the speed below which the anti-skid stops modulating)."""
        if not self.active:
            return []
        thresholds = [(self.s_hi, 1.0)] if self.mode == APPLY else [(self.s_lo, -1.0)]
        if self.mode == RELEASE and not self.dumped:
            thresholds.append((self.DEEP_SKID, 1.0))
        out = []
        for thr, direction in thresholds:
            def crossing(t: float, y: np.ndarray, thr=thr) -> float:
                return self.slip_of(y) - thr
            crossing.terminal = True  # type: ignore[attr-defined]
            crossing.direction = direction  # type: ignore[attr-defined]
            out.append(crossing)

        def slow(t: float, y: np.ndarray) -> float:
            return y[self.motion.offset + 1] - self.min_speed
        slow.terminal = True  # type: ignore[attr-defined]
        slow.direction = -1.0  # type: ignore[attr-defined]
        out.append(slow)
        return out

    def on_crossing(self, t: float) -> None:
        """The slip crossed the threshold at t: decide at the next sample instant."""
        k = math.ceil(t / self.Ts - 1e-9)
        self.pending = max(k * self.Ts, t)

    def wants_switch(self, y: np.ndarray) -> bool:
        """Would a decision now change the mode? (used to schedule a sampled check)"""
        if not self.active:
            return False
        if y[self.motion.offset + 1] < self.min_speed:
            return True
        s = self.slip_of(y)
        return (self.mode == APPLY and s > self.s_hi) or (self.mode == RELEASE and (
            s < self.s_lo or (s > self.DEEP_SKID and not self.dumped)))

    def schedule_check(self, t: float) -> None:
        """Decide at the first sample instant at or after t (if nothing is pending already)."""
        if self.pending == math.inf:
            self.on_crossing(t)

    def decide(self, t: float, y: np.ndarray, p_now: float) -> None:
        """Sampled decision at t (between integrator segments), from the state y and the brake
        pressure p_now [Pa] there (an output of the actuator, which the runner evaluates)."""
        self.pending = math.inf
        v = y[self.motion.offset + 1]
        lim = self.actuator.limit
        if v < self.min_speed:
            # below its minimum speed the anti-skid stops modulating: the pilot's pressure acts
            lim.set(t, self.actuator.pmax)
            self.mode, self.active = APPLY, False
            return
        s = self.slip_of(y)
        old = self.mode
        self.mode, level, self.dumped = antiskid_decision(self.mode, s, p_now, self.s_hi, self.s_lo,
                                                          self.release_factor, self.DEEP_SKID, self.dumped)
        if level >= 0.0:
            lim.set(t, level)
            self.cycles += old == APPLY
        elif old == RELEASE and self.mode == APPLY:
            lim.set(t, max(lim(t), 0.0), self.reapply_rate)

    def next_time(self) -> float:
        return self.pending
