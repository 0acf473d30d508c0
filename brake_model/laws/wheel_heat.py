"""The heat path beyond the heat stack: radiation from the stack through the wheel's heat shield to
the wheel, the convection of the wheel-and-brake assembly in an air stream, and the first-order
lag of a small body (a fuse plug, a thermocouple) behind the part it sits in.

Sign rule of every flow: positive from the first temperature to the second. Conduction through the
torque tube and the drive keys, convection and radiation to the air are the laws of
:mod:`brake_model.laws.heat_transfer`. References: F. P. Incropera, D. P. DeWitt, T. L. Bergman,
A. S. Lavine (2007), Fundamentals of Heat and Mass Transfer, 6th ed., Wiley: Eq (13.23) (two
surfaces), Eq (13.26) (a radiation shield).
"""
from __future__ import annotations

from brake_model.laws._registry import law
from brake_model.units import SIGMA_SB


@law
def shielded_exchange_factor(eps_from: float, eps_shield: float, eps_to: float) -> float:
    """Grey-body exchange factor of two surfaces of (nearly) equal area with one radiation shield
    between them, both faces of the shield of emissivity eps_s (Incropera Eq 13.26 with A1 = A3 = A2):

    F = 1 / [(1/eps_1 + 1/eps_s - 1) + (1/eps_s + 1/eps_2 - 1)]

    so that Q = F sigma A (T_1^4 - T_2^4). Emissivities in (0, 1]. Returns F [-]. Valid for closely
    spaced cylinders (the heat stack's rim, the heat shield, the wheel's inner rim: their radii
    differ by a few per cent); without the shield F is Eq 13.23's 1/(1/eps_1 + 1/eps_2 - 1).
    """
    return 1.0 / ((1.0 / eps_from + 1.0 / eps_shield - 1.0) + (1.0 / eps_shield + 1.0 / eps_to - 1.0))


@law
def exchange_flow(factor: float, area: float, temp_from: float, temp_to: float) -> float:
    """Radiative exchange between two surfaces of exchange factor F (Incropera Eq 13.23):

    Q = F sigma A (T_from^4 - T_to^4)

    factor F [-], area A [m^2] of the emitting surface, temperatures [K] (> 0). Returns Q [W],
    positive from ``temp_from`` to ``temp_to``.
    """
    return factor * SIGMA_SB * area * (temp_from ** 4 - temp_to ** 4)


@law
def lag_rate(driving_temp: float, temp: float, time_constant: float) -> float:
    """Temperature rate of a small body of negligible heat capacity against its host that follows
    the host's temperature through one thermal resistance (a lumped first-order lag):

    dT/dt = (T_host - T) / tau,      tau = m c R

    driving_temp T_host [K], temp T [K], time_constant tau [s] (> 0). Returns dT/dt [K/s]. Used
    for the fuse plug in the wheel (its melt decides) and the thermocouple in the brake housing (it
    decides what the flight deck shows); valid while the body takes a negligible share of the heat.
    """
    return (driving_temp - temp) / time_constant


@law
def btms_reading(indicated_temp: float, scale_low: float, scale_high: float, reading_max: float) -> float:
    """The reading of a BTMS-style brake temperature display (Boeing's 0-9 scale): linear in the
    indicated temperature between the scale's ends, clipped to the display's range,

    B = clip(B_max (T_I - T_lo) / (T_hi - T_lo), 0, B_max)

    indicated_temp T_I, scale_low T_lo and scale_high T_hi [K] (T_lo < T_hi) the temperatures read
    0 and B_max, reading_max B_max [-] (> 0). Returns B [-]. The 757's published scale is 0 to 9
    over 100 to 650 C (757 technical notes, "Brake Units"); linear between its ends is assumed.
    """
    b = reading_max * (indicated_temp - scale_low) / (scale_high - scale_low)
    if b < 0.0:
        return 0.0
    return b if b < reading_max else reading_max
