"""What every function of the public API shares: the parameter-file fields its computation read
(the summary's ``unused_parameters``), and the heat soak after a stop (the fuse plug and the
indicated temperature of the hottest brake)."""
from __future__ import annotations

from typing import Any, Callable

from brake_model.units import ZERO_C

_DEPTH = [0]


def tracked(run: Callable[[], Any]) -> Any:
    """``run()``'s Result with the fields of its parameter files that the computation did not read
    (``unused_parameters``); a call inside another keeps the outer one's record."""
    from brake_model.params import track_use
    if _DEPTH[0]:
        return run()
    _DEPTH[0] += 1
    try:
        with track_use() as use:
            result = run()
            result.summary["unused_parameters"] = use.unused()
            # what the result rests on: the values read that no one published, and the fitted ones
            result.summary["assumed_parameters"] = use.marked("assumed")
            result.summary["calibrated_parameters"] = use.marked("calibrated")
        return result
    finally:
        _DEPTH[0] -= 1


def soak_after(ac: Any, summary: dict[str, Any], start_temp: float, oat: float | None, pressure_altitude: float,
               wear: float, history: bool) -> dict[str, Any]:
    """The heat soak on the ground after a stop (:func:`brake_model.solvers.heat_soak.after_hottest_brake`:
    its hottest brake by the summary's per-brake heat and brake energy), the stacks at ``start_temp``
    [K] at the stop's start (an RTO's brake release, the stacks cooling on the roll; a stop's brakes
    on), at the OAT [K] (None: ISA); with ``history`` its "soak_history" DataFrame."""
    from brake_model.solvers.heat_soak import after_hottest_brake, brakes_on_temp
    return {"brake_temp_at_brakes_on_c": brakes_on_temp(summary, start_temp) - ZERO_C,
            **after_hottest_brake(ac, summary, start_temp, oat, pressure_altitude, wear, history=history)}


def _plain(value: Any) -> Any:
    """An input as the summary records it: numbers, text and switches as given; a dict or a list
    (a sweep config, a grid) as plain JSON of them (numpy's arrays as lists, its numbers as
    Python's); a parameter set by its label; a path as text; a function (a hook, a progress
    callback) not at all."""
    if value is None or isinstance(value, (bool, int, float, str)):
        return value
    if hasattr(value, "tolist") and type(value).__module__ == "numpy":
        return _plain(value.tolist())
    if isinstance(value, range) or hasattr(value, "to_list"):      # (a pandas Series)
        return _plain(list(value))
    if isinstance(value, dict):
        return {str(k): v for k, v in ((k, _plain(x)) for k, x in value.items()) if v is not _SKIP}
    if isinstance(value, (list, tuple)):
        return [v for v in (_plain(x) for x in value) if v is not _SKIP]
    label = getattr(value, "label", None)
    if isinstance(label, str):
        return label
    if callable(value):
        return _SKIP
    return str(value)


_SKIP = object()


def refuse_keyword(function: str, name: str, keywords: Any) -> None:
    """Raise the KeywordError of a keyword ``name`` that ``function`` does not take, with the
    nearest of its ``keywords``."""
    import difflib
    from brake_model.errors import KeywordError
    keywords = list(keywords)
    near = difflib.get_close_matches(name, keywords, n=1)
    raise KeywordError(name, function, "-", near[0] if near else "", f"its keywords: {', '.join(keywords)}")


def _own_physics(aircraft: Any, default: Any) -> Any:
    """The physics set a call runs in when it names none: a parameter set given loaded (its
    ``replace()`` too) runs in the set it was loaded in; an ID in the function's default."""
    from brake_model.params import AircraftParameters
    return aircraft.physics.name if isinstance(aircraft, AircraftParameters) else default


def recorded(fn: Callable[..., Any]) -> Callable[..., Any]:
    """The API function ``fn`` (one positional argument, the rest keywords) whose Result records
    its inputs, given and defaulted, in ``summary["inputs"]`` (and ``Result.inputs``): what a
    report or a pandas table of many runs needs beside the outputs."""
    code = fn.__code__
    order = code.co_varnames[:code.co_argcount + code.co_kwonlyargcount]
    first = order[0]
    defaults = dict(fn.__kwdefaults__ or {})

    import inspect
    open_keywords = bool(code.co_flags & inspect.CO_VARKEYWORDS)      # a **options function checks its own

    # a number or a switch that cannot be None: the required ones and those whose default is not None
    not_none = [n for n in order[1:] if n not in defaults or defaults[n] is not None]

    def wrapper(*args: Any, **kw: Any) -> Any:
        unknown = [] if open_keywords else sorted(set(kw) - set(order))
        if unknown:
            refuse_keyword(fn.__name__, unknown[0], order[1:])
        if "physics" in order and "physics" not in kw:
            kw["physics"] = _own_physics(args[0] if args else kw.get(first), defaults.get("physics"))
        for name in not_none:           # None given for one: refused as any other non-number
            if name in kw and kw[name] is None:
                from brake_model.api._inputs import refuse_none
                refuse_none(name)
        result = fn(*args, **kw)
        given = {first: args[0] if args else kw.get(first), **defaults, **kw}
        names = [n for n in order if n in given] + sorted(set(given) - set(order))
        inputs = {k: v for k, v in ((k, _plain(given[k])) for k in names) if v is not _SKIP}
        result.inputs = inputs
        result.summary["inputs"] = inputs
        from brake_model._version import __version__
        result.summary["brake_model_version"] = __version__       # what made it, beside its inputs and physics
        return result
    for attr in ("__name__", "__qualname__", "__doc__", "__module__"):
        setattr(wrapper, attr, getattr(fn, attr))
    wrapper.__wrapped__ = fn            # type: ignore[attr-defined]
    wrapper.__kwdefaults__ = fn.__kwdefaults__
    return wrapper
