"""Fixed-step co-simulation of one main gear's wheels and brakes, for a host flight-dynamics
model (the JSBSim adapter calls :meth:`GearBrakes.step` every host step).

Inputs per step: ground speed of the gear [m/s], normal load on the gear [N], pressure command
[Pa] (pedal or autobrake), optionally the ambient temperature [K]. Output: the braking force of
the gear [N], positive retarding. State advanced by dt.

The same physics as the ODE components (Burckhardt tire with regularised slip, Eq 2 wheel spin,
friction pair with fade B1-B4, lumped heat stack C4 with cooling, actuator with dead time, lag
and rate limit, and the same sampled anti-skid decision) with an integration that is stable at
a host step of 8.3 ms: the wheel's spin has a time constant of milliseconds (stiff), so it is
advanced by backward Euler solved with a safeguarded Newton iteration, with an exact
stick (locked-wheel) test; the heat stack by backward Euler; the actuator's lag exactly.
"""
from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

from ._checks import check
from .components.control import antiskid_decision
from .errors import ParameterError
from .params import AircraftParameters
from .tire import fit_burckhardt


@dataclass
class WheelState:
    """State and energy books of one wheel + brake [SI]."""

    w: float            #: wheel speed [rad/s]
    p: float = 0.0      #: brake pressure [Pa]
    T: float = 400.0    #: heat-stack temperature [K]
    mode: str = "APPLY"
    limit: float = math.inf
    limit_rate: float = 0.0
    dumped: bool = False
    slip: float = 0.0
    force: float = 0.0  #: tire braking force [N], retarding
    mu_brake: float = 0.45
    e_brake: float = 0.0   #: friction energy into the stack [J]
    e_slip: float = 0.0    #: tire slip energy [J]
    e_bearing: float = 0.0
    e_cooling: float = 0.0


class GearBrakes:
    """The braked wheels of one main gear, advanced with a fixed step ``dt`` [s].

    Parameters: a parameter set; wheels on this gear; wear [-]; initial_temp, ambient [K];
    alpha combined cooling coefficient [W/(m^2 K)]; surface; anti_skid on/off; grouped: the
    wheels of the gear get identical inputs (one host contact per gear, the load split evenly),
    so they evolve identically and one is integrated for all of them (exact). ``wheels`` always
    lists one state per real wheel (the same object repeated when grouped).
    """

    def __init__(self, ac: AircraftParameters, dt: float, v0: float, wheels: int = 2, wear: float = 0.0,
                 initial_temp: float = 400.0, ambient: float = 350.0, alpha: float = 100.0,
                 surface: str = "dry", anti_skid: bool = True, grouped: bool = True) -> None:
        ac.require("heat_stack", "friction", "tire", "wheel", "actuator")
        self.dt = check("dt", dt, "s", lo=0.0, hi=0.1, lo_open=True)
        check("v0", v0, "m/s", lo=0.0)
        self.n = int(check("wheels", wheels, "-", lo=1, hi=8))
        hs, fr, ti, wh, act = ac.heat_stack, ac.friction, ac.tire, ac.wheel, ac.actuator
        assert hs and fr and ti and wh and act
        n_brakes = ac.airplane.braked_wheels
        self.C = hs.heat_capacity(wear) / n_brakes
        self.hA = check("alpha", alpha, "W/(m^2 K)", lo=0.0) * hs.area(wear) / n_brakes
        self.Tinf = check("ambient", ambient, "K", lo=0.0, lo_open=True)
        t0 = check("initial_temp", initial_temp, "K", lo=0.0, lo_open=True)
        curve = fit_burckhardt(ti.peak_slip, ti.sliding_ratio)
        self.c1, self.c2, self.c3 = curve.c1, curve.c2, curve.c3
        sf = ti.surface(surface)
        self.peak_mu, self.c4 = sf.peak_mu, sf.speed_decay
        self.R, self.I, self.tau_f = ti.dynamic_radius, wh.inertia, wh.bearing_torque
        self.k_tau = 2.0 * fr.rotors_per_brake * fr.friction_radius * fr.piston_area
        self.mu0, self.Tstar, self.xi = fr.mu_cold, fr.fade_onset_temp, fr.fade_coefficient
        self.pmax = fr.max_pressure
        self.lag = 1.0 - math.exp(-self.dt / act.time_constant)
        self.dp_max = act.max_rate * self.dt
        self.delay: deque[float] = deque([0.0] * max(int(round(act.dead_time / self.dt)), 0))
        self.v_eps = 1.0
        self.anti_skid = anti_skid and ac.anti_skid is not None
        if self.anti_skid:
            a = ac.anti_skid
            assert a is not None
            self.s_hi, self.s_lo = a.target_slip + a.slip_band, a.target_slip - a.slip_band
            self.release_factor, self.reapply_rate, self.min_speed = a.release_factor, a.reapply_rate, a.min_speed
            self.sample_every = max(int(round(a.sample_time / self.dt)), 1)
        if grouped:
            one = WheelState(w=v0 / self.R, T=t0)
            self._distinct, self._count = [one], self.n
            self.wheels = [one] * self.n
        else:
            self._distinct, self._count = [WheelState(w=v0 / self.R, T=t0) for _ in range(self.n)], 1
            self.wheels = list(self._distinct)
        self.k = 0

    # ------------------------------------------------------------------ physics
    def _tire_mu(self, s: float, v: float) -> tuple[float, float]:
        """mu and d(mu)/ds at slip s (>= 0) and speed v."""
        e = math.exp(-self.c2 * s)
        scale = self.peak_mu * math.exp(-self.c4 * v)
        return scale * (self.c1 * (1.0 - e) - self.c3 * s), scale * (self.c1 * self.c2 * e - self.c3)

    def step(self, v: float, normal_load: float, p_cmd: float, ambient: float | None = None) -> float:
        """Advance by dt; return the gear's braking force [N] (positive retarding)."""
        if not (v == v and normal_load == normal_load and p_cmd == p_cmd):
            raise ParameterError("co-simulation input", "nan", "-", "finite values")
        dt, R, I = self.dt, self.R, self.I
        v = v if v > 0.0 else 0.0
        N = (normal_load if normal_load > 0.0 else 0.0) / self.n
        tinf = self.Tinf if ambient is None else ambient
        # actuator: dead time, then lag and rate limit (same command for every wheel of the gear)
        if self.delay:
            self.delay.append(p_cmd)
            cmd = self.delay.popleft()
        else:
            cmd = p_cmd
        sample = self.anti_skid and self.k % self.sample_every == 0
        self.k += 1
        v_ref = v if v > self.v_eps else self.v_eps
        total = 0.0
        for ws in self._distinct:
            c = min(max(cmd, 0.0), self.pmax)
            if self.anti_skid:
                if ws.limit_rate:
                    ws.limit = min(ws.limit + ws.limit_rate * dt, self.pmax)
                c = min(c, ws.limit)
            dp = (c - ws.p) * self.lag
            dp = self.dp_max if dp > self.dp_max else (-self.dp_max if dp < -self.dp_max else dp)
            ws.p += dp
            over = ws.T - self.Tstar
            mu_b = self.mu0 - self.xi * over * over if over > 0.0 else self.mu0
            mu_b = mu_b if mu_b > 0.0 else 0.0
            ws.mu_brake = mu_b
            tau = self.k_tau * mu_b * ws.p + self.tau_f
            w0 = ws.w
            # locked-wheel (stick) test at w1 = 0: sliding tire, brake able to hold? It needs at
            # least tau >= I w0 / dt (the tire force only helps the wheel turn), so the tire is
            # evaluated at lock only when the brake could stop the wheel within this step.
            s_lock = v / v_ref
            if tau >= I * w0 / dt:
                mu_lock, _ = self._tire_mu(min(s_lock, 1.0), v)
                g0 = -I * w0 / dt - mu_lock * N * R + tau
            else:
                g0 = -1.0
            if g0 >= 0.0:
                w1, s, mu_t = 0.0, min(s_lock, 1.0), mu_lock
            else:
                # backward Euler: I (w1 - w0)/dt = mu(s(w1)) N R - tau, safeguarded Newton on [0, hi]
                lo, hi = 0.0, max(v / R, w0) + tau * dt / I + 1e-9
                w1 = min(max(w0, lo), hi)
                for _ in range(30):
                    s = (v - R * w1) / v_ref
                    s = 1.0 if s > 1.0 else s
                    sa = s if s >= 0.0 else -s
                    mu_t, dmu = self._tire_mu(sa, v)
                    if s < 0.0:
                        mu_t = -mu_t
                    g = I * (w1 - w0) / dt - mu_t * N * R + tau
                    if g > 0.0:
                        hi = w1
                    else:
                        lo = w1
                    dg = I / dt + dmu * N * R * R / v_ref
                    step = g / dg if dg > 0.0 else 0.0
                    w_new = w1 - step
                    if not (lo < w_new < hi) or dg <= 0.0:
                        w_new = 0.5 * (lo + hi)
                    if abs(w_new - w1) < 1e-10 * (1.0 + abs(w1)):
                        w1 = w_new
                        break
                    w1 = w_new
                s = (v - R * w1) / v_ref
                s = 1.0 if s > 1.0 else s
                mu_t, _ = self._tire_mu(abs(s), v)
                mu_t = mu_t if s >= 0.0 else -mu_t
            ws.w, ws.slip = w1, s
            force = mu_t * N
            ws.force = force
            p_brake = (tau - self.tau_f) * w1
            ws.e_brake += p_brake * dt
            ws.e_bearing += self.tau_f * w1 * dt
            ws.e_slip += force * (v - R * w1) * dt
            # heat stack: backward Euler with the combined coefficient
            T1 = (ws.T + dt / self.C * (p_brake + self.hA * tinf)) / (1.0 + dt * self.hA / self.C)
            ws.e_cooling += self.hA * (T1 - tinf) * dt
            ws.T = T1
            if sample:
                self._decide(ws, v)
            total += force
        return total * self._count

    def _decide(self, ws: WheelState, v: float) -> None:
        if v < self.min_speed:
            ws.mode, ws.limit, ws.limit_rate, ws.dumped = "APPLY", math.inf, 0.0, False
            return
        old = ws.mode
        ws.mode, level, ws.dumped = antiskid_decision(ws.mode, ws.slip, ws.p, self.s_hi, self.s_lo,
                                                      self.release_factor, ws.dumped)
        if level is not None:
            ws.limit, ws.limit_rate = level, 0.0
        elif old == "RELEASE" and ws.mode == "APPLY":
            ws.limit_rate = self.reapply_rate

    # ------------------------------------------------------------------ outputs
    @property
    def temperatures(self) -> list[float]:
        return [ws.T for ws in self.wheels]

    def kinetic_energy(self) -> float:
        """Rotary kinetic energy of the gear's wheels [J]."""
        return sum(0.5 * self.I * ws.w ** 2 for ws in self.wheels)   # one entry per real wheel
