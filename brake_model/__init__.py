"""brake-model: maximum braking energy speed (V_MBE), brake heat-stack temperatures and fade,
and rejected-takeoff simulation for transport-category airplanes.

Implements N. E. Daidzic (2017), "Modeling and Computation of the Maximum Braking Energy Speed
for Transport Category Airplanes", Journal of Aviation Technology and Engineering 6(2), 2-25.
SI units inside every computation; aviation units only at the edges.
"""
from __future__ import annotations

__version__ = "0.1.0"

from typing import Any

from brake_model.errors import BrakeModelError, DataFileError, ParameterError, SolverError  # noqa: F401

_FROM_PARAMS = ("AircraftParameters", "available_aircraft", "load_aircraft")
__all__ = ["BrakeModelError", "DataFileError", "ParameterError", "SolverError", *_FROM_PARAMS]


def __getattr__(name: str) -> Any:
    # the parameter-set names on first use: `brake-model --help` starts without numpy (PEP 562)
    if name in _FROM_PARAMS:
        from brake_model import params
        return getattr(params, name)
    raise AttributeError(f"module 'brake_model' has no attribute {name!r}")
