"""brake-model: maximum braking energy speed (V_MBE), brake heat-stack temperatures and fade,
rejected takeoffs and landings in full flight dynamics, and brake cooling schedules for
transport-category airplanes.

Implements N. E. Daidzic (2017), "Modeling and Computation of the Maximum Braking Energy Speed
for Transport Category Airplanes", Journal of Aviation Technology and Engineering 6(2), 2-25, and
a best-estimate physics set beside it. SI units inside every computation; aviation units only at
the edges. The front door is :mod:`brake_model.api`, whose names are the package's own::

    import brake_model as bm
    bm.vmbe("B737-400", mass_kg=60000, pressure_altitude_ft=3600, oat_c=30).summary["vmbe_kcas"]
"""
from __future__ import annotations

from brake_model._version import __version__  # noqa: F401 - the package's own

from typing import Any

from brake_model.errors import BrakeModelError, DataFileError, ParameterError, SolverError  # noqa: F401

#: the public API (brake_model.api), imported on first use: `brake-model --help` starts without numpy
_API = ("vmbe", "stop", "rto", "landing", "turnaround", "cooling", "cooling_schedule", "sweep", "fmu",
        "compile", "sweep_examples", "sweep_example", "aircraft_list", "load_aircraft", "available_aircraft", "AircraftParameters", "Result", "ScheduleResult",
        "SweepResult")
__all__ = ["BrakeModelError", "DataFileError", "ParameterError", "SolverError", *_API]


def __dir__() -> list[str]:
    """The package's names with the API's (imported on first use, so that completion sees them)."""
    return sorted({*globals(), *_API})


def __getattr__(name: str) -> Any:
    if name in _API:
        from brake_model import api
        return getattr(api, name)
    raise AttributeError(f"module 'brake_model' has no attribute {name!r}")
