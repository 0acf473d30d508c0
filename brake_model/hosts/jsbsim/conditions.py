"""What a coupled JSBSim run is asked (:class:`RtoConditions`) and what it returns
(:class:`RtoResult`), and the host's step rate. SI: speeds are CAS [m/s] unless named ground speed."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable

from brake_model.scenarios import RtoProcedure

HZ = 120.0      #: the host's step rate [1/s] (the ground roll converges at 60-240 Hz within 0.4 %)


@dataclass(frozen=True)
class RtoConditions:
    """A rejected takeoff (SI; speeds are CAS [m/s] unless named ground speed).

    mass [kg]; v1 decision speed; brake_temp heat-stack temperature at brake release (the
    start of the roll, or the touchdown) [K], the stacks cooling from it on the roll (the summary's
    brake_temp_at_brakes_on_c); alpha the combined cooling coefficient of the heat stacks [W/(m^2 K)]; vef engine-failure speed (None: a
    non-engine reject at V1); start_speed: start rolling steadily at this CAS instead of from brake
    release; braking "max-manual" or "autobrake" (RTO setting: maximum pressure at once);
    brake_ambient the cooling's ambient [K] (None: the OAT); fuel on board [kg] (None: the host's
    tank contents); main_gear_share places the CG (None: the parameter set's); procedure the pilot's
    actions after V1 (None: the standard one of the scenario data); history: record every step;
    hold: after the stop, hold the airplane on the parking brake for the procedure's hold time (off:
    no hold is simulated and the summary's hold_max_ground_speed_kt is None).
    landing: a landing instead: rolling at start_speed (the touchdown) with the throttles at idle,
    every action of the procedure from the start (give a landing procedure); braking may then also
    be "decel-target", the landing autobrake at ``decel`` [m/s^2] (the file's [autobrake] gains).
    """

    mass: float
    v1: float
    brake_temp: float
    alpha: float
    vef: float | None = None
    start_speed: float | None = None
    pressure_altitude: float = 0.0
    oat: float | None = None
    headwind: float = 0.0
    slope: float = 0.0
    surface: str = "dry"
    wear: float = 0.0
    anti_skid: bool = True
    braking: str = "max-manual"
    brake_ambient: float | None = None
    fuel: float | None = None
    main_gear_share: float | None = None
    reverse_thrust: bool = False
    procedure: RtoProcedure | None = None
    history: bool = True
    hold: bool = True
    landing: bool = False
    decel: float | None = None
    #: (target [m/s^2], switch speed, blend [m/s]): another target below a ground speed (the 737's MAX)
    decel_low_speed: tuple[float, float, float] | None = None
    #: called after every JSBSim step with the FDM (its property tree) and the time [s] from the
    #: run's start: a user's hook into the flight model (None: none, the fastest loop)
    on_step: Callable[[Any, float], None] | None = field(default=None, compare=False)


@dataclass
class RtoResult:
    summary: dict[str, Any]
    history: Any        #: a pandas DataFrame, or None for a summary-only run
