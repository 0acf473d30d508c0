"""Exceptions of the package.

Every bad input raises :class:`ParameterError`, whose one-line message names the
parameter, its value, its unit and the valid range. The CLI prints that line and exits
with status 2.
"""
from __future__ import annotations

import math
from typing import Any

__all__ = ["BrakeModelError", "ParameterError", "RangeError", "DataFileError", "SolverError", "LiftOffError"]


class BrakeModelError(Exception):
    """Base class of every error this package raises on purpose."""


def _finite(value: Any) -> bool:
    """A finite real number (the range wording fits it; a NaN, an infinity or a text is "invalid")."""
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


class ParameterError(BrakeModelError, ValueError):
    """A parameter is outside its valid range, of the wrong type, or not finite.

    Attributes
    ----------
    name : parameter name as the user gave it (``mass_kg``, ``--wear``, ...)
    value : the offending value
    unit : unit of the value (``"-"`` for dimensionless)
    valid : the valid range in words, e.g. ``"> 0"`` or ``"[0, 1]"``
    """

    def __init__(self, name: str, value: Any, unit: str, valid: str, why: str = "") -> None:
        self.name, self.value, self.unit, self.valid, self.why = name, value, unit, valid, why
        super().__init__(self._message())

    def _message(self) -> str:
        u = "" if self.unit in ("", "-") else f" {self.unit}"
        if isinstance(self.value, str) and self.unit in ("", "-"):     # a path, a name: what was expected, in words
            msg = f"{self.name} = {_fmt(self.value)}: expected {self.valid}"
        elif _finite(self.value) and self.valid[:1] in ("[", "("):   # an interval: the vocabulary's wording
            msg = f"{self.name} = {_fmt(self.value)}{u} is outside {self.valid}{u}"
        elif _finite(self.value) and self.valid[:1] in ("<", ">", "="):     # a bound
            msg = f"{self.name} = {_fmt(self.value)}{u} is not {self.valid}{u}"
        else:
            msg = f"{self.name} = {_fmt(self.value)}{u} is invalid: valid range {self.valid}{u}"
        return msg + (f" ({self.why})" if self.why else "")

    def __reduce__(self) -> tuple:          # picklable (a Dask worker sends it back)
        return self.__class__, (self.name, self.value, self.unit, self.valid, self.why)

    def renamed(self, name: str) -> "ParameterError":
        """The same refusal naming the parameter as ``name`` (the command line names a Python
        keyword ``mass_kg`` as its flag ``--mass-kg``)."""
        out = self.__class__.__new__(self.__class__)
        out.__dict__.update(self.__dict__)
        out.name = name
        Exception.__init__(out, out._message())
        return out


class KeywordError(ParameterError, TypeError):
    """A keyword the API function does not take, with the nearest of its keywords: a
    ParameterError in one line, and the TypeError Python itself would have raised."""

    def _message(self) -> str:
        return f"{self.name} is not a keyword of {self.value}" + (f": did you mean {self.valid}?" if self.valid else
                                                                  f" ({self.why})" if self.why else "")


class RangeError(ParameterError):
    """A value outside a quantity's physical range, in the quantity's own words: "NAME = VALUE UNIT
    is outside RANGE (WHY)" (the vocabulary's wording, :mod:`brake_model.apps.flags`)."""

    def __init__(self, name: str, value: Any, unit: str, valid: str, why: str = "", problem: str = "") -> None:
        self.problem = problem
        super().__init__(name, value, unit, valid, why)

    def __reduce__(self) -> tuple:
        return self.__class__, (self.name, self.value, self.unit, self.valid, self.why, self.problem)

    def _message(self) -> str:
        u = "" if self.unit in ("", "-") else f" {self.unit}"
        return f"{self.name} = {_fmt(self.value)}{u} is {self.problem}"


class DataFileError(BrakeModelError, ValueError):
    """A parameter file is malformed: unknown key, missing key, bad type or value."""


class SolverError(BrakeModelError, RuntimeError):
    """A numerical solution failed; the message says when (simulation time) and why."""

    def __init__(self, message: str, time_s: float | None = None) -> None:
        self.time_s = time_s
        if time_s is not None:
            message = f"{message} (at t = {time_s:.4g} s)"
        super().__init__(message)


class LiftOffError(SolverError):
    """The lift carries the airplane at the speed asked for: no ground roll there (the host cannot
    trim it on its gear, or its mains unloaded before V1)."""


class Shown(str):
    """A refused value that is not text, shown as Python writes it (``True``, ``None``, ``2.0``,
    ``[1]``), not quoted as text."""

    def __new__(cls, value: Any, text: str | None = None) -> "Shown":
        return super().__new__(cls, repr(value) if text is None else text)

    def __repr__(self) -> str:
        return str(self)

    def __reduce__(self) -> tuple:          # (a Dask worker sends a refusal back pickled)
        return Shown, (None, str(self))


def _fmt(value: Any) -> str:
    if isinstance(value, float):
        return f"{value:.10g}"      # enough digits that a value just outside a range does not print as its end
    return repr(value) if isinstance(value, str) else str(value)
