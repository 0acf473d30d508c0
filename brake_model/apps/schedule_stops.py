"""The stops a brake cooling schedule is made of: which model runs them (:func:`runner`: the
point-mass model or JSBSim) and the energy of the worst brake of one (:func:`worst_energy`). The
schedule's tables (:mod:`brake_model.apps.schedule`) and its parallel runs
(:mod:`brake_model.apps.schedule_runs`) both build on them."""
from __future__ import annotations

import math
from typing import Any, Callable

from brake_model.apps.landing import Landing, run_point_mass
from brake_model.errors import LiftOffError, ParameterError
from brake_model.params import AircraftParameters

Runner = Callable[[AircraftParameters, Landing], dict[str, Any]]


def runner(model: str) -> Runner:
    """The stop of a schedule's model: "point-mass" or "jsbsim" (a Landing through JSBSim)."""
    from brake_model.apps.landing import run_jsbsim
    runners = {"point-mass": run_point_mass, "jsbsim": run_jsbsim}
    if model not in runners:
        raise ParameterError("--model", model, "-", "point-mass or jsbsim")
    return runners[model]


def worst_brake(run: Runner, ac: AircraftParameters, x: Landing) -> tuple[float, float]:
    """The most loaded brake's energy (the certification basis) and the heat its stack took [J]
    in the stop ``x``; NaN, NaN where the airplane would fly at that speed and weight (either
    model's LiftOffError: JSBSim cannot hold it on its gear, and the point-mass model's lift with
    the spoilers stowed carries its weight; a light airplane at the table's fastest speeds, which
    no takeoff reaches on the ground)."""
    try:
        s = run(ac, x)
    except LiftOffError:
        return math.nan, math.nan
    energy = s["brake_energy_per_brake_j"]
    i = max(range(len(energy)), key=lambda k: energy[k])
    return float(energy[i]), float(s["brake_heat_per_brake_j"][i])


def worst_energy(run: Runner, ac: AircraftParameters, x: Landing) -> float:
    """The most loaded brake's energy [J] of the stop ``x`` (:func:`worst_brake`)."""
    return worst_brake(run, ac, x)[0]
