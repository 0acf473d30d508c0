"""Lumped heat-stack thermal model and its analytic solutions: Appendix C of Daidzic (2017),
with the braking distance of Eqs (21)-(22).

SI units: temperature [K], time [s], speed [m/s], deceleration [m/s^2] (positive when
slowing), heat capacity [J/K], area [m^2], heat-transfer coefficient [W/(m^2 K)], slope [rad].
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from brake_model._checks import check
from brake_model.errors import ParameterError, SolverError
from brake_model.laws import heat_transfer as law
from brake_model.laws import vectorized
from brake_model.laws.heat_transfer import RE_DISC_TURBULENT  # noqa: F401 - part of this module's API
from brake_model.units import G0, Num

_mass = vectorized(law.disc_stack_mass)
_area = vectorized(law.disc_stack_area)
_combined = vectorized(law.combined_coefficient)
_decay = vectorized(law.decay_constant)
_viscosity = vectorized(law.air_viscosity)
_conductivity = vectorized(law.air_conductivity)
_reynolds = vectorized(law.reynolds_number)
_nusselt = vectorized(law.flat_plate_nusselt)
_disc_alpha = vectorized(law.disc_convection_coefficient)


# ---------------------------------------------------------------- geometry, (C4) text
def heat_stack_mass(n_brakes: int, discs_per_brake: int, radius: Num, thickness: Num, density: Num) -> Num:
    """Mass of all brake discs M_B = n_W n_D (pi R_D^2 delta_D) rho_D [kg] (Appendix C, after C4)."""
    return _mass(n_brakes * discs_per_brake, radius, thickness, density)


def heat_stack_area(n_brakes: int, discs_per_brake: int, radius: Num, thickness: Num) -> Num:
    """Cooled area of all discs A_B = n_W n_D 2 pi R_D^2 (1 + delta_D/R_D) [m^2] (after C4)."""
    return _area(n_brakes * discs_per_brake, radius, thickness)


def volume_to_area(radius: Num, thickness: Num) -> Num:
    """V_B / A_B = (delta_D/2) / (1 + delta_D/R_D) [m], the Biot length of a disc (after C4)."""
    return _mass(1.0, radius, thickness, 1.0) / _area(1.0, radius, thickness)


# ---------------------------------------------------------------- heat transfer, (C3)-(C7)
def combined_coefficient(alpha_conv: Num, emissivity: Num, temp: Num, ambient: Num) -> Num:
    """Combined convection + radiation coefficient alpha_comb(T) [W/(m^2 K)], Eq (C5).

    alpha_comb = alpha_conv + eps sigma (T^2 + T_inf^2)(T + T_inf), so that
    Q = alpha_comb A (T - T_inf) equals Eq (C3) exactly.
    """
    return _combined(alpha_conv, emissivity, temp, ambient)


def decay_constant(alpha: Num, area: Num, heat_capacity: Num) -> Num:
    """D = alpha A / (M_B c_B) [1/s], Eq (C8)."""
    return _decay(check("alpha", alpha, "W/(m^2 K)", lo=0.0), area,
                  check("heat_capacity", heat_capacity, "J/K", lo=0.0, lo_open=True))


def biot_number(alpha: Num, conductivity: Num, volume_to_area_m: Num) -> Num:
    """Bi = alpha/lambda (V/A) [-], Eq (C13); lumped analysis holds for Bi < 0.1."""
    return alpha / check("conductivity", conductivity, "W/(m K)", lo=0.0, lo_open=True) * volume_to_area_m


def fourier_number(diffusivity: Num, time: Num, volume_to_area_m: Num) -> Num:
    """Fo = a t / (V/A)^2 [-], Eq (C13), with a = lambda / (rho c_p) [m^2/s]."""
    return diffusivity * time / volume_to_area_m ** 2


def air_properties(temp: Num) -> tuple[Num, Num, Num]:
    """Dry air at ~1 atm: dynamic viscosity [Pa s], conductivity [W/(m K)], Prandtl [-].

    Sutherland's laws (White, *Viscous Fluid Flow*, Table 1-2): mu0 = 1.716e-5 Pa s,
    S = 110.4 K; k0 = 0.0241 W/(m K), S = 194 K, both at 273.15 K; Pr = mu cp / k with
    cp = 1005 J/(kg K).
    """
    t = check("temp", temp, "K", lo=150.0, hi=2000.0)
    mu, k = _viscosity(t), _conductivity(t)
    return mu, k, mu * law.CP_AIR / k


def reynolds(speed: Num, length: Num, air_density: Num, viscosity: Num) -> Num:
    """Re = v rho D / mu [-], Eq (C7)."""
    return _reynolds(speed, length, air_density, viscosity)


def flat_plate_nusselt(re: Num, pr: Num) -> Num:
    """Average Nusselt number of a flat plate, mixed laminar/turbulent, Eq (C6) [-].

    Nu = 0.036 Pr^0.43 (Re^0.8 - 9,200) (Whitaker's correlation, 2e5 < Re < 5.5e6); below
    the Reynolds number where the bracket vanishes (about 9.1e4) it is clipped at 0.
    """
    return _nusselt(re, pr)


#: Coefficients of the solid-disc correlation (C7): (laminar, turbulent).
#: ``limpert``: Limpert (2011) h = 0.70 (k/D) Re^0.55 and 0.04 (k/D) Re^0.8 [W/(m^2 K)].
#: ``as_printed``: the paper's 1.944e-4 and 1.111e-4, which are 0.70/3600 and 0.04/360;
#: they give well under 1 W/(m^2 K) and a 12x jump at Re = 2.4e5, so they are kept only to
#: show the inconsistency (see README, known deviations).
DISC_CORRELATIONS = {"limpert": (0.70, 0.04), "as_printed": (1.944e-4, 1.111e-4)}


def disc_convection_coefficient(speed: Num, diameter: Num, air_density: Num = 1.225,
                                air_temp: Num = 288.15, correlation: str = "limpert") -> Num:
    """Convective coefficient of a solid (non-ventilated) rotating disc [W/(m^2 K)], Eq (C7).

    alpha = c_lam (lambda_air/D) Re^0.55 for Re <= 2.4e5, c_turb (lambda_air/D) Re^0.8 above,
    with Re = v rho D / mu from the airplane speed [m/s] and the disc diameter D [m].
    """
    if correlation not in DISC_CORRELATIONS:
        raise ParameterError("correlation", correlation, "-", "one of " + ", ".join(DISC_CORRELATIONS))
    c_lam, c_turb = DISC_CORRELATIONS[correlation]
    mu, k_air, _ = air_properties(air_temp)
    re = reynolds(check("speed", speed, "m/s", lo=0.0), diameter, air_density, mu)
    return _disc_alpha(re, k_air / diameter, c_lam, c_turb)


# ---------------------------------------------------------------- braking distance, (21)-(22)
def stop_time(v0: Num, decel: Num) -> Num:
    """Time to stop at constant deceleration t_B = v0 / a [s]."""
    return check("v0", v0, "m/s", lo=0.0) / check("decel", decel, "m/s^2", lo=0.0, lo_open=True)


def braking_distance(v0: Num, decel: Num) -> Num:
    """Braking distance at constant deceleration L_B = v0^2 / (2 a) = v0 t_B / 2 [m], Eq (22)."""
    return check("v0", v0, "m/s", lo=0.0) ** 2 / (2.0 * check("decel", decel, "m/s^2", lo=0.0, lo_open=True))


def braking_distance_from_history(time: np.ndarray, speed: np.ndarray) -> float:
    """Braking distance from a speed history L_B = integral v dt [m], Eq (21) (trapezoidal)."""
    return float(np.trapezoid(speed, time))


# ---------------------------------------------------------------- constant deceleration, (C10)-(C11)
def _phi1(u: np.ndarray) -> np.ndarray:
    """(1 - e^{-u}) / u, = 1 at u = 0 (stable for small u)."""
    u = np.asarray(u, dtype=float)
    small = np.abs(u) < 1e-4
    safe = np.where(small, 1.0, u)
    return np.where(small, 1.0 - u / 2.0 + u ** 2 / 6.0, -np.expm1(-safe) / safe)


def _phi2(u: np.ndarray) -> np.ndarray:
    """(u - 1 + e^{-u}) / u^2, = 1/2 at u = 0 (stable for small u)."""
    u = np.asarray(u, dtype=float)
    small = np.abs(u) < 1e-3
    safe = np.where(small, 1.0, u)
    return np.where(small, 0.5 - u / 6.0 + u ** 2 / 24.0 - u ** 3 / 120.0, (safe + np.expm1(-safe)) / safe ** 2)


@dataclass(frozen=True)
class ConstantDecelStop:
    """Analytic lumped heat-stack temperature during a constant-deceleration stop, (C10)-(C11).

    dT/dt + D (T - T_inf) = R - X t with R = v0 (G a - H phi), X = a (G a - H phi),
    G = M_A k / (M_B c_B), H = M_A g / (M_B c_B) and D = alpha A / (M_B c_B).

    Attributes are SI: v0 [m/s], decel a [m/s^2], temperatures [K], D [1/s], R [K/s], X [K/s^2].
    """

    v0: float
    decel: float
    temp0: float
    ambient: float
    D: float
    R: float
    X: float
    brake_energy: float   #: energy into the heat stack over the stop [J]

    @property
    def stop_time(self) -> float:
        """t_B = v0 / a [s]."""
        return self.v0 / self.decel

    @property
    def stop_distance(self) -> float:
        """L_B = v0^2 / (2 a) [m], Eq (22)."""
        return self.v0 ** 2 / (2.0 * self.decel)

    def temperature(self, t: Num) -> Num:
        """Heat-stack temperature T(t) [K], Eq (C11); valid for 0 <= t <= stop_time.

        Evaluated as T_inf + (T0 - T_inf) e^{-u} + R t phi1(u) - X t^2 phi2(u) with u = D t,
        phi1 = (1 - e^{-u})/u and phi2 = (u - 1 + e^{-u})/u^2: algebraically (C11), but free of
        the cancellation that (C11) as printed suffers when D t is small (weak cooling).
        """
        t = np.asarray(t, dtype=float)
        u = self.D * t
        out = (self.ambient + (self.temp0 - self.ambient) * np.exp(-u)
               + self.R * t * _phi1(u) - self.X * t ** 2 * _phi2(u))
        return out if out.ndim else float(out)

    def speed(self, t: Num) -> Num:
        """v(t) = v0 - a t [m/s] (clipped at 0 after the stop)."""
        return np.maximum(self.v0 - self.decel * np.asarray(t, dtype=float), 0.0)

    @property
    def peak_time(self) -> float:
        """Time of the peak temperature [s]: where dT/dt = 0 in (C11), within [0, t_B]."""
        d, x, tb = self.D, self.X, self.stop_time
        heating0 = self.R - d * (self.temp0 - self.ambient)   # dT/dt at t = 0
        if heating0 <= 0.0:
            return 0.0
        if x <= 0.0:
            return tb
        # dT/dt = e^{-Dt} (R + X/D - D (T0 - Tinf)) - X/D = 0  ->  t* = ln(1 + D h0 / X) / D,
        # written with log1p so that D -> 0 tends to h0 / X = v0 / a without cancellation.
        t_star = float(np.log1p(d * heating0 / x) / d) if d > 0.0 else heating0 / x
        return float(min(t_star, tb))

    @property
    def peak_temperature(self) -> float:
        """Peak heat-stack temperature over the stop [K]."""
        return float(self.temperature(self.peak_time))


def constant_decel_stop(mass: float, v0: float, decel: float, heat_capacity: float, area: float,
                        alpha: float, temp0: float, ambient: float, k: float = 1.0,
                        slope: float = 0.0) -> ConstantDecelStop:
    """Set up the analytic constant-deceleration stop of Appendix C, Eqs (C10)-(C11).

    Parameters
    ----------
    mass : airplane mass M_A [kg]
    v0 : ground speed at brakes on [m/s]
    decel : constant deceleration a [m/s^2], > 0
    heat_capacity : M_B c_B of all heat stacks [J/K]
    area : cooled area A_B of all heat stacks [m^2]
    alpha : combined convection + radiation coefficient, taken constant [W/(m^2 K)]
    temp0 : initial heat-stack temperature [K]
    ambient : enclosure (ambient) temperature T_inf [K]
    k : added-mass coefficient [-]
    slope : runway gradient phi [rad], positive uphill

    All of the airplane's mechanical energy goes into the brakes (the paper's assumption).
    """
    m = check("mass", mass, "kg", lo=0.0, lo_open=True)
    v = check("v0", v0, "m/s", lo=0.0)
    a = check("decel", decel, "m/s^2", lo=0.0, hi=15.0, lo_open=True)
    c = check("heat_capacity", heat_capacity, "J/K", lo=0.0, lo_open=True)
    area = check("area", area, "m^2", lo=0.0)
    alpha = check("alpha", alpha, "W/(m^2 K)", lo=0.0, hi=10_000.0)
    t0 = check("temp0", temp0, "K", lo=0.0, lo_open=True, why="below absolute zero")
    tinf = check("ambient", ambient, "K", lo=0.0, lo_open=True, why="below absolute zero")
    kk = check("k", k, "-", lo=1.0, hi=2.0)
    phi = check("slope", slope, "rad", lo=-0.2, hi=0.2)
    g_coef, h_coef = m * kk / c, m * G0 / c
    if g_coef * a - h_coef * phi <= 0.0:
        raise ParameterError("decel", a, "m/s^2", f"> {G0 * phi / kk:.3g}",
                             "on this upslope gravity alone gives that deceleration; the brakes would not work")
    forcing = g_coef * a - h_coef * phi
    energy = (m * kk * a - m * G0 * phi) * v ** 2 / (2.0 * a)
    return ConstantDecelStop(v0=v, decel=a, temp0=t0, ambient=tinf, D=alpha * area / c,
                             R=v * forcing, X=a * forcing, brake_energy=energy)


def lumped_constant_decel_numeric(stop: ConstantDecelStop, heat_capacity: float, area: float,
                                  alpha_conv: float, emissivity: float = 0.0, n_out: int = 201):
    """Integrate the lumped ODE (C4) with the temperature-dependent alpha_comb(T) of (C5).

    The same stop as ``stop`` but convection ``alpha_conv`` [W/(m^2 K)] plus grey-body
    radiation of ``emissivity`` [-], instead of a constant combined coefficient. Returns
    (time [s], temperature [K]) arrays. With emissivity 0 it reproduces (C11) exactly.
    """
    forcing = stop.R / stop.v0 if stop.v0 > 0 else 0.0   # (G a - H phi) [K/m]

    def rhs(t, y):
        v = max(stop.v0 - stop.decel * t, 0.0)
        q = combined_coefficient(alpha_conv, emissivity, y[0], stop.ambient) * area * (y[0] - stop.ambient)
        return [forcing * v - q / heat_capacity]

    t_eval = np.linspace(0.0, stop.stop_time, n_out)
    from scipy.integrate import solve_ivp  # noqa: PLC0415 - 0.5 s to import; only this path needs it
    sol = solve_ivp(rhs, (0.0, stop.stop_time), [stop.temp0], t_eval=t_eval, rtol=1e-10, atol=1e-8)
    if not sol.success:
        raise SolverError(f"lumped thermal ODE failed: {sol.message}", float(sol.t[-1]) if sol.t.size else 0.0)
    return sol.t, sol.y[0]


# ------------------------------------------------- the enthalpy form, for a heat sink of varying c
@dataclass(frozen=True)
class EnthalpyDecelStop:
    """The constant-deceleration stop of (C10) with a heat sink whose specific heat varies with
    temperature (carbon): M_B c(T) dT/dt = F_B v(t) - alpha A (T - T_inf), integrated (classical
    Runge-Kutta on a fine grid; the forcing is smooth). Same attributes as ConstantDecelStop; D is
    the cooling constant at the initial temperature."""

    v0: float
    decel: float
    temp0: float
    ambient: float
    D: float
    brake_energy: float
    times: np.ndarray
    temps: np.ndarray

    @property
    def stop_time(self) -> float:
        return self.v0 / self.decel

    @property
    def stop_distance(self) -> float:
        return self.v0 ** 2 / (2.0 * self.decel)

    def temperature(self, t: Num) -> Num:
        out = np.interp(np.asarray(t, dtype=float), self.times, self.temps)
        return out if np.ndim(out) else float(out)

    def speed(self, t: Num) -> Num:
        return np.maximum(self.v0 - self.decel * np.asarray(t, dtype=float), 0.0)

    @property
    def peak_time(self) -> float:
        return float(self.times[int(np.argmax(self.temps))])

    @property
    def peak_temperature(self) -> float:
        return float(self.temps.max())


def _rk4(rhs, y0: float, t_end: float, n: int) -> tuple[np.ndarray, np.ndarray]:
    h = t_end / n
    ts, ys = np.linspace(0.0, t_end, n + 1), np.empty(n + 1)
    y = ys[0] = y0
    for i in range(n):
        t = ts[i]
        k1 = rhs(t, y)
        k2 = rhs(t + h / 2, y + h / 2 * k1)
        k3 = rhs(t + h / 2, y + h / 2 * k2)
        k4 = rhs(t + h, y + h * k3)
        y = ys[i + 1] = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return ts, ys


def enthalpy_decel_stop(mass: float, v0: float, decel: float, capacity_of, area: float, alpha: float,
                        temp0: float, ambient: float, k: float = 1.0, slope: float = 0.0,
                        steps: int = 2000) -> EnthalpyDecelStop:
    """The stop of :func:`constant_decel_stop` with ``capacity_of(T)`` [J/K] the heat sink's
    capacity at its temperature (M_B c(T), the enthalpy form of C4); other arguments as there."""
    m = check("mass", mass, "kg", lo=0.0, lo_open=True)
    v = check("v0", v0, "m/s", lo=0.0)
    a = check("decel", decel, "m/s^2", lo=0.0, hi=15.0, lo_open=True)
    alpha = check("alpha", alpha, "W/(m^2 K)", lo=0.0, hi=10_000.0)
    t0 = check("temp0", temp0, "K", lo=0.0, lo_open=True, why="below absolute zero")
    tinf = check("ambient", ambient, "K", lo=0.0, lo_open=True, why="below absolute zero")
    kk, phi = check("k", k, "-", lo=1.0, hi=2.0), check("slope", slope, "rad", lo=-0.2, hi=0.2)
    force = m * kk * a - m * G0 * phi               # the braking force the brakes take [N]
    if force <= 0.0:
        raise ParameterError("decel", a, "m/s^2", f"> {G0 * phi / kk:.3g}",
                             "on this upslope gravity alone gives that deceleration; the brakes would not work")

    def rhs(t: float, temp: float) -> float:
        return (force * max(v - a * t, 0.0) - alpha * area * (temp - tinf)) / capacity_of(temp)
    ts, temps = _rk4(rhs, t0, v / a, steps)
    return EnthalpyDecelStop(v0=v, decel=a, temp0=t0, ambient=tinf, D=alpha * area / capacity_of(t0),
                             brake_energy=force * v ** 2 / (2.0 * a), times=ts, temps=temps)


def enthalpy_cooling_curve(temp0: float, ambient: float, duration: float, alpha: float, area: float, capacity_of,
                           steps: int = 400) -> tuple[np.ndarray, np.ndarray]:
    """Cooling for ``duration`` [s] from ``temp0`` [K], the law of C12 with the capacity
    ``capacity_of(T)`` [J/K] varying, M c(T) dT/dt = -alpha A (T - T_inf), by RK4: times [s]
    (``steps`` + 1 from 0 to ``duration``) and temperatures [K]."""
    return _rk4(lambda t, T: -alpha * area * (T - ambient) / capacity_of(T), temp0, duration, steps)


def enthalpy_cooling_time(temp_from: float, temp_to: float, ambient: float, alpha: float, area: float, capacity_of,
                          nodes: int = 400) -> float:
    """Time [s] to cool from ``temp_from`` to ``temp_to`` [K]: the integral of M c(T) / (alpha A
    (T - T_inf)) dT over [temp_to, temp_from] (Gauss-Legendre), C12 inverted for a varying c."""
    if not ambient < temp_to <= temp_from:
        raise ParameterError("temp_to", temp_to, "K", f"({ambient:g}, {temp_from:g}]")
    # in u = ln(T - T_inf) the integrand is smooth: dt = M c(T) du / (alpha A)
    x, w = np.polynomial.legendre.leggauss(nodes)
    u0, u1 = np.log(temp_to - ambient), np.log(temp_from - ambient)
    u = 0.5 * (u1 - u0) * x + 0.5 * (u1 + u0)
    caps = np.array([capacity_of(ambient + math.exp(ui)) for ui in u])
    return float(0.5 * (u1 - u0) * np.sum(w * caps) / (alpha * area))


# ---------------------------------------------------------------- cooling, (C12)-(C14)
def cooling_temperature(t: Num, temp_max: Num, ambient: Num, D: Num) -> Num:
    """Temperature [K or C, as given] after cooling for t [s], Eq (C12): T_inf + (T_max - T_inf) e^{-D t}."""
    return ambient + (temp_max - ambient) * np.exp(-D * t)


def cooling_time(temp_from: Num, temp_to: Num, ambient: Num, D: Num) -> Num:
    """Time [s] to cool from ``temp_from`` to ``temp_to`` with Eq (C12) inverted.

    Temperatures in any one scale (only differences enter); requires
    ambient < temp_to <= temp_from and D > 0 [1/s].
    """
    tf = check("temp_from", temp_from, "K")
    ta = check("ambient", ambient, "K")
    tt = check("temp_to", temp_to, "K")
    d = check("D", D, "1/s", lo=0.0, lo_open=True)
    if np.any(np.asarray(tt) <= np.asarray(ta)) or np.any(np.asarray(tt) > np.asarray(tf)):
        raise ParameterError("temp_to", float(np.min(tt)), "(same scale as the others)",
                             f"({float(np.max(ta)):g}, {float(np.min(tf)):g}]",
                             "the target must lie between the ambient and the starting temperature")
    return -np.log((tt - ta) / (tf - ta)) / d


def half_time(temp0_c: Num, ambient_c: Num, D: Num) -> Num:
    """Time to cool to half the initial temperature [s], Eq (C14).

    As the paper's Figure 9 does, temperatures are in degrees Celsius [C]: "half of 800 C" is
    400 C (in kelvin the half-temperature would be a different state). Requires
    T0/2 > T_inf.
    """
    t0 = check("temp0_c", temp0_c, "C", lo=-273.15, lo_open=True, why="below absolute zero")
    ta = check("ambient_c", ambient_c, "C", lo=-273.15, lo_open=True, why="below absolute zero")
    if np.any(np.asarray(t0) / 2.0 <= np.asarray(ta)):
        raise ParameterError("temp0_c", float(np.min(t0)), "C", f"> 2 x ambient = {2 * float(np.max(ta)):g}")
    return -np.log((t0 / 2.0 - ta) / (t0 - ta)) / check("D", D, "1/s", lo=0.0, lo_open=True)
