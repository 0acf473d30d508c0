"""A sweep's config (``brake-model sweep CONFIG.toml``): read, checked and turned into its cases.

A config is input like a flag: every value goes through the command line's vocabulary before any
case runs (the numbers' ranges, the text inputs' words, the airplane's own ranges, V_EF <= V1), the
case count follows from the axes' lengths before any case is built, and ``sweep.name`` is a name,
never a path. The models' inputs and outputs (:data:`INPUTS`, :data:`OUTPUTS`) are the sweep's
vocabulary; :mod:`brake_model.apps.sweep` runs the cases and writes the dataset.

Config::

    [sweep]
    model = "analytic"          # analytic | dynamic | jsbsim | jsbsim-vmbe | jsbsim-landing | point-mass-landing | point-mass-rto
    aircraft = "B737-400"
    seed = 1
    outputs = ["vmbe_keas"]     # optional, default: all of the model's outputs
    physics = "paper"           # optional: paper | best-estimate; default paper for the analytic
                                # and dynamic models (the paper's), best-estimate for the JSBSim ones
    invalid_combinations = "skip"   # optional: refuse (default) | skip: a case whose inputs break a rule
                                # between them (vef_kcas above v1_kcas; fuel_kg leaving less than the
                                # airplane's operating empty mass) is left out, its reason counted

    [grid]                      # optional: a list, or {start, stop, num}
    mass_kg = {start = 40000, stop = 68000, num = 8}
    pressure_altitude_ft = [0, 3600, 7500]

    [random]                    # optional: count draws (per grid point), uniform in [lo, hi]
    count = 10
    ranges = {oat_c = [0, 40]}

    [fixed]                     # optional: constant inputs
    wind_kt = 0
"""
from __future__ import annotations

import hashlib
import itertools
import json
import math
import re
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from brake_model.apps.flags import QUANTITIES
from brake_model.errors import DataFileError, ParameterError, Shown
from brake_model.vocabulary import LANDING_BRAKINGS

# ----------------------------------------------------------------------------- the models' inputs
# name -> (unit, lo, hi, default); the numeric inputs are the command line's quantities (one name,
# unit and range: brake_model.apps.flags); text inputs have lo = hi = None and a text default
Spec = dict[str, tuple[str, float | None, float | None, Any]]


def _q(name: str, default: Any) -> tuple[str, float, float, Any]:
    q = QUANTITIES[name]
    return (q.unit, q.lo, q.hi, default)


_NAN = float("nan")
_COMMON: Spec = {"mass_kg": _q("mass_kg", None), "pressure_altitude_ft": _q("pressure_altitude_ft", 0.0),
                 "oat_c": _q("oat_c", _NAN), "wind_kt": _q("wind_kt", 0.0), "slope_pct": _q("slope_pct", 0.0),
                 "wear": _q("wear", 0.0)}
#: a landing's inputs (`brake-model landing`; brake_temp_c nan: the OAT), its braking one of the
#: landing's (the autobrake settings the airplane's file gives)
_LANDING: Spec = {**_COMMON, "touchdown_kias": _q("touchdown_kias", None), "braking": ("text", None, None, "max-manual"),
                  "reverse_thrust": ("text", None, None, "off"), "surface": ("text", None, None, "dry"),
                  "brake_temp_c": _q("brake_temp_c", _NAN)}
INPUTS: dict[str, Spec] = {
    "analytic": {**_COMMON, "slope_length_ft": _q("slope_length_ft", 2250.0), "brake_temp_c": _q("brake_temp_c", _NAN),
                 "taxi_energy_mj": _q("taxi_energy_mj", 0.0)},
    "dynamic": {**_COMMON, "brakes_on_gs_kt": _q("brakes_on_gs_kt", None), "brake_temp_c": _q("brake_temp_c", 126.85),
                "braking": ("text", None, None, "max-manual"), "surface": ("text", None, None, "dry"),
                "anti_skid": ("text", None, None, "on"), "decel_mps2": _q("decel_mps2", 5.6)},
    "jsbsim": {**_COMMON, "v1_kcas": _q("v1_kcas", None), "vef_kcas": _q("vef_kcas", _NAN),
               "brake_temp_c": _q("brake_temp_c", 100.0), "surface": ("text", None, None, "dry"),
               "braking": ("text", None, None, "max-manual"), "anti_skid": ("text", None, None, "on"),
               "reverse_thrust": ("text", None, None, "off"), "fuel_kg": _q("fuel_kg", _NAN),
               "cg_main_share": _q("cg_main_share", _NAN)},
    "jsbsim-vmbe": {**_COMMON, "brake_temp_c": _q("brake_temp_c", _NAN), "taxi_energy_mj": _q("taxi_energy_mj", 0.0)},
    "jsbsim-landing": _LANDING, "point-mass-landing": _LANDING,
    # the point-mass model's reject from V1 (`brake-model rto --model point-mass`)
    "point-mass-rto": {**_COMMON, "v1_kcas": _q("v1_kcas", None), "brake_temp_c": _q("brake_temp_c", 100.0),
                       "surface": ("text", None, None, "dry"), "reverse_thrust": ("text", None, None, "off")},
}
_LANDING_OUT = ("braking_distance_m", "stop_time_s", "mean_decel_mps2", "brake_energy_worst_brake_j",
                "brake_energy_worst_brake_mftlb", "peak_brake_temp_c", "fuse_plug_margin_j", "energy_balance_rel_error")
#: the energy books of a stop, every term (a dataset closes them as the run's summary does)
_BOOKS = ("energy_drag_j", "energy_tire_slip_j", "energy_rolling_j", "energy_bearings_j", "energy_potential_j",
          "work_thrust_j")
_LANDING_MORE = ("brake_heat_worst_brake_j", "brakes_on_gs_kt", "kinetic_energy_at_brakes_on_j", "energy_brakes_j",
                 *_BOOKS, "fuse_plug_lowest_melting_energy_j", "fuse_plug_peak_c",
                 "fuse_plug_peak_min", "fuse_plug_margin_c", "indicated_peak_c", "indicated_peak_min",
                 "indicated_peak_btms")
OUTPUTS: dict[str, tuple[str, ...]] = {
    "analytic": ("vmbe_keas", "vmbe_kcas", "vmbe_ktas", "vmbe_gs_kt", "sigma", "available_energy_j"),
    "dynamic": ("stop_time_s", "braking_distance_m", "peak_brake_temp_c", "energy_brakes_j", "energy_tire_slip_j",
                "mean_decel_mps2", "max_slip", "energy_balance_rel_error"),
    "jsbsim": ("accelerate_stop_distance_m", "braking_distance_m", "stop_time_s", "max_ground_speed_kt",
               "brakes_on_speed_kcas", "peak_brake_temp_c", "brake_energy_worst_brake_j", "energy_balance_rel_error"),
    "jsbsim-vmbe": ("vmbe_kcas", "vmbe_eq18_kcas", "vmbe_eq18_level_still_air_keas", "brake_energy_worst_brake_j",
                    "available_energy_per_brake_j", "iterations", "limited_by"),
    "jsbsim-landing": _LANDING_OUT, "point-mass-landing": _LANDING_OUT,
    "point-mass-rto": ("braking_distance_m", "stop_time_s", "brakes_on_speed_kcas", "peak_brake_temp_c",
                       "brake_energy_worst_brake_j", "energy_balance_rel_error"),
}
#: outputs a sweep may ask for besides the default ones
OPTIONAL_OUTPUTS: dict[str, tuple[str, ...]] = {
    "analytic": (), "dynamic": ("kinetic_energy_at_brakes_on_j",), "jsbsim-vmbe": (),
    "jsbsim-landing": _LANDING_MORE, "point-mass-landing": _LANDING_MORE,
    "point-mass-rto": ("brake_energy_worst_brake_mftlb", "brake_temp_at_brakes_on_c", *_LANDING_MORE,
                       "fuse_plug_margin_j", "available_energy_per_brake_j", "within_available_energy"),
    "jsbsim": ("accelerate_stop_distance_with_allowance_m", "brake_energy_worst_brake_mftlb", "brake_heat_worst_brake_j",
               "brake_temp_at_brakes_on_c", "hold_max_ground_speed_kt", "max_lateral_deviation_m", "engine_failure_time_s",
               "energy_brakes_j", *_BOOKS, "work_slope_force_j", "brakes_on_gs_kt", "kinetic_energy_at_brakes_on_j",
               "available_energy_per_brake_j", "within_available_energy",
               "steps",
               "fuse_plug_margin_j", "fuse_plug_lowest_melting_energy_j", "fuse_plug_peak_c", "fuse_plug_peak_min", "fuse_plug_margin_c",
               "indicated_peak_c", "indicated_peak_min"),
}
#: the text inputs' words, as the command line's choices have them (the surfaces are the airplane's
#: tire curves, checked against it); anything else is refused, "On", "yes" or "true" included
#: a switch's words (TOML's true and false are taken for them)
SWITCH = ("on", "off")
TEXT_CHOICES: dict[str, tuple[str, ...]] = {"braking": ("max-manual", "autobrake"), "anti_skid": SWITCH,
                                            "reverse_thrust": SWITCH}
_TOP = {"sweep", "grid", "random", "fixed"}
_SWEEP = {"model", "aircraft", "seed", "outputs", "name", "physics", "invalid_combinations"}
#: what a case whose inputs break a rule between them (an engine failure above V1, fuel that leaves
#: less than the operating empty mass) does to the config: refuse it (the default), or skip the case
INVALID_COMBINATIONS = ("refuse", "skip")


@dataclass(frozen=True)
class SweepConfig:
    model: str
    aircraft: str
    seed: int
    outputs: tuple[str, ...]
    cases: pd.DataFrame        #: one row per case, every input column, index = case_id
    digest: str                #: hash of the config (a dataset holds one config only)
    name: str
    physics: str = "best-estimate"     #: the physics set every case runs in (brake_model.params.physics)
    #: the cases left out (``invalid_combinations = "skip"``): their inputs and ``reason``; index = case_id
    skipped: pd.DataFrame | None = None
    #: the config as the digest hashes it (plain JSON: the dataset's _sweep.json keeps it, to say what differs)
    config: dict | None = None


def _err(path: Path, msg: str) -> DataFileError:
    return DataFileError(f"{path}: {msg}")


#: the largest config read [bytes]: a grid is {start, stop, num}, not a list of millions
MAX_CONFIG_BYTES = 1 << 20
#: a sweep's name is a folder name (out/sweeps/NAME), never a path
_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.+-]{0,99}")


def toml_shaped(config: dict, where: str = "config") -> dict[str, Any]:
    """A config given as a dict, as its TOML file would read: tuples and numpy arrays as lists,
    numpy numbers as Python's; a key that is not text is refused in one line."""
    def shaped(v: Any, at: str) -> Any:
        if isinstance(v, dict):
            for k in v:
                if not isinstance(k, str):
                    raise ParameterError(f"{at}[{k!r}]", Shown(k), "-", "a key that is text, as a TOML file's")
            return {k: shaped(x, f"{at}.{k}") for k, x in v.items()}
        if isinstance(v, (np.ndarray, np.generic)) or hasattr(v, "to_list") or isinstance(v, range):
            v = v.tolist() if hasattr(v, "tolist") else list(v)      # a list, or a Python number
        if isinstance(v, (list, tuple)):
            return [shaped(x, at) for x in v]
        return v
    try:
        return shaped(config, where)
    except RecursionError:
        raise ParameterError(where, Shown(config, "(a config that holds itself)"), "-",
                             "a dict of the config's tables, as a TOML file's") from None


def read_toml(path: Path, name: str = "config") -> dict[str, Any]:
    """A TOML input file (a sweep config, a schedule grid) as a dict, or a one-line refusal naming
    the input ``name`` and the path: missing, a folder, unreadable, over 1 MiB, not TOML."""
    try:
        with open(path, "rb") as fh:
            data = fh.read(MAX_CONFIG_BYTES + 1)
        if len(data) > MAX_CONFIG_BYTES:
            raise _err(path, f"larger than {MAX_CONFIG_BYTES:,} bytes, the most an input file may have (give a "
                             f"sweep's grid axis as {{start, stop, num}})")
        text = data.decode("utf-8")
    except FileNotFoundError:
        raise ParameterError(name, str(path), "-", "an existing .toml file", "no such file") from None
    except IsADirectoryError:
        raise ParameterError(name, str(path), "-", "a .toml file", "it is a folder") from None
    except (UnicodeDecodeError, OSError) as exc:
        raise ParameterError(name, str(path), "-", "a readable UTF-8 .toml file", type(exc).__name__) from None
    try:
        return tomllib.loads(text)
    except (tomllib.TOMLDecodeError, RecursionError) as exc:
        raise _err(path, f"not valid TOML: {str(exc)[:200]}") from None


#: a sweep's physics set unless its config names one: the command line's default for that model
#: (the paper's own relations in the paper's set, the simulated operations in the best estimate)
DEFAULT_PHYSICS = {"analytic": "paper", "dynamic": "paper", "jsbsim": "best-estimate", "jsbsim-vmbe": "best-estimate",
                   "jsbsim-landing": "best-estimate", "point-mass-landing": "best-estimate",
                   "point-mass-rto": "best-estimate"}


def _sweep_table(raw: dict[str, Any], path: Path) -> tuple[str, int, tuple[str, ...], str, str, str, str]:
    """[sweep]: the model, seed, outputs, aircraft, name, physics set and what an invalid
    combination does, checked."""
    for k in raw:
        if k not in _TOP:
            raise _err(path, f"unknown key {k} (known: {', '.join(sorted(_TOP))})")
    sw = raw.get("sweep")
    if not isinstance(sw, dict):
        raise _err(path, "missing table [sweep]" if sw is None and "sweep" not in raw else
                   f"sweep = {sw!r} must be a table (model, aircraft, outputs, ...)")
    for k in sw:
        if k not in _SWEEP:
            raise _err(path, f"unknown key sweep.{k} (known: {', '.join(sorted(_SWEEP))})")
    model = sw.get("model")
    if model not in INPUTS:
        raise _err(path, f"sweep.model = {model!r} is not one of {', '.join(INPUTS)}")
    seed = sw.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise _err(path, f"sweep.seed = {seed!r} must be an integer >= 0")
    outputs = sw.get("outputs", list(OUTPUTS[model]))
    if not isinstance(outputs, list) or not outputs or not all(isinstance(o, str) for o in outputs):
        raise _err(path, f"sweep.outputs = {outputs!r} must be a non-empty list of output names")
    known = OUTPUTS[model] + OPTIONAL_OUTPUTS[model]
    for o in outputs:
        if o not in known:
            raise _err(path, f"sweep.outputs has unknown output {o!r} for model {model} (known: {', '.join(known)})")
    aircraft, name = sw.get("aircraft", "B737-400"), sw.get("name", Path(path).stem)
    for key, v in (("aircraft", aircraft), ("name", name)):
        if not isinstance(v, str) or not v:
            raise _err(path, f"sweep.{key} = {v!r} must be text")
    if not _NAME.fullmatch(name) or ".." in name:
        raise _err(path, f"sweep.name = {name!r} must be a name (letters, digits and _ . + -, no '/', '\\' or "
                         f"'..'): the results go where --out says, out/sweeps/NAME by default")
    from brake_model.params.physics import PHYSICS_NAMES
    physics = sw.get("physics", DEFAULT_PHYSICS[model])
    if physics not in PHYSICS_NAMES:
        raise _err(path, f"sweep.physics = {physics!r} is not one of {', '.join(PHYSICS_NAMES)}")
    invalid = sw.get("invalid_combinations", "refuse")
    if invalid not in INVALID_COMBINATIONS:
        raise _err(path, f"sweep.invalid_combinations = {invalid!r} is not one of "
                         f"{', '.join(repr(w) for w in INVALID_COMBINATIONS)}")
    return model, seed, tuple(outputs), aircraft, name, physics, invalid


def _value(path: Path, model: str, key: str, v: Any) -> Any:
    """One input value, checked against the model's inputs (the command line's ranges)."""
    spec = INPUTS[model]
    if key not in spec:
        raise _err(path, f"unknown input {key!r} for model {model} (known: {', '.join(spec)})")
    unit, lo, hi, default = spec[key]
    if unit == "text":
        words = LANDING_BRAKINGS if key == "braking" and model.endswith("-landing") else TEXT_CHOICES.get(key)
        if words == SWITCH and isinstance(v, bool):     # a switch as TOML's true/false, as Python's True/False
            return "on" if v else "off"
        if not isinstance(v, str) or (words is not None and v not in words):
            accepted = f"one of {', '.join(repr(w) for w in words)}" if words else "text"
            raise _err(path, f"{key} = {v!r} is not accepted: give {accepted}")
        return v
    if isinstance(v, float) and v != v and isinstance(default, float) and default != default:
        return v            # nan: "not given", the input's default (no engine failure, the ISA day)
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise _err(path, f"{key} = {v!r} must be a finite number in [{lo:g}, {hi:g}] {unit}"
                   + (" (or nan: not given)" if isinstance(default, float) and default != default else ""))
    why = QUANTITIES[key].problem(float(v))
    if why:
        raise _err(path, f"{key} = {v!r} {unit} is {why}")
    return float(v)


@dataclass(frozen=True)
class _Axis:
    """A grid axis, checked but not built: its values as listed, or num points from start to stop
    (the case count follows from the lengths before any value is made)."""

    values: tuple[Any, ...] = ()
    span: tuple[float, float, int] | None = None

    def __len__(self) -> int:
        return self.span[2] if self.span is not None else len(self.values)

    def points(self) -> list[Any]:
        if self.span is None:
            return list(self.values)
        return [float(x) for x in np.linspace(*self.span)]


def _same(a: Any, b: Any) -> bool:
    """Whether two of an axis's values are one (nan, "not given", is one value)."""
    return a == b or (isinstance(a, float) and isinstance(b, float) and a != a and b != b)


def _grid(raw: dict[str, Any], path: Path, model: str) -> dict[str, _Axis]:
    table = raw.get("grid", {})
    if not isinstance(table, dict):
        raise _err(path, "[grid] must be a table")
    grid: dict[str, _Axis] = {}
    for key, val in table.items():
        if isinstance(val, dict):
            if set(val) != {"start", "stop", "num"}:
                raise _err(path, f"grid.{key} needs exactly start, stop, num")
            n = val["num"]
            if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= HARD_MAX_CASES:
                raise _err(path, f"grid.{key}.num = {n!r} must be an integer in [1, {HARD_MAX_CASES}]")
            start, stop = (_value(path, model, key, val[k]) for k in ("start", "stop"))
            if stop < start:
                raise _err(path, f"grid.{key}: range reversed (start {start} > stop {stop})")
            if stop == start and n > 1:
                raise _err(path, f"grid.{key} = {{start = {start:g}, stop = {stop:g}, num = {n}}} gives one value "
                                 f"{n} times: each case would run {n} times")
            grid[key] = _Axis(span=(start, stop, n))     # every point lies in [start, stop]: in range
        elif isinstance(val, list) and val:
            if any(isinstance(v, (list, dict)) for v in val):
                raise _err(path, f"grid.{key} = {val!r} must be a list of values, not of lists or tables")
            values = tuple(_value(path, model, key, v) for v in val)
            twice = [v for i, v in enumerate(values) if any(_same(v, u) for u in values[:i])]
            if twice:
                raise _err(path, f"grid.{key} gives {twice[0]!r} twice: each case would run twice")
            grid[key] = _Axis(values=values)
        else:
            raise _err(path, f"grid.{key} = {val!r} must be a non-empty list or {{start, stop, num}}")
    return grid


def _random(raw: dict[str, Any], path: Path, model: str) -> tuple[int, dict[str, tuple[float, float]]]:
    rnd = raw.get("random", {})
    if not isinstance(rnd, dict):
        raise _err(path, "[random] must be a table")
    for k in rnd:
        if k not in ("count", "ranges"):
            raise _err(path, f"unknown key random.{k} (known: count, ranges)")
    count = rnd.get("count", 0 if not rnd else None)
    if rnd and (isinstance(count, bool) or not isinstance(count, int) or not 1 <= count <= HARD_MAX_CASES):
        raise _err(path, f"random.count = {count!r} must be an integer in [1, {HARD_MAX_CASES}]")
    ranges = rnd.get("ranges", {})
    if not isinstance(ranges, dict):
        raise _err(path, f"random.ranges = {ranges!r} must be a table of [lo, hi]")
    if rnd and not ranges and count != 1:
        raise _err(path, f"random.count = {count!r} draws nothing without random.ranges: each case would run "
                         f"{count!r} times the same")
    out = {}
    for key, r in ranges.items():
        if not (isinstance(r, list) and len(r) == 2):
            raise _err(path, f"random.ranges.{key} must be [lo, hi]")
        lo, hi = _value(path, model, key, r[0]), _value(path, model, key, r[1])
        if hi < lo:
            raise _err(path, f"random.ranges.{key}: range reversed ({lo} > {hi})")
        out[key] = (lo, hi)
    return count or 0, out


def _cases(path: Path, model: str, grid: dict[str, _Axis], count: int, ranges: dict[str, tuple[float, float]],
           fixed: dict[str, Any], seed: int, max_cases: int) -> pd.DataFrame:
    spec = INPUTS[model]
    named = set(grid) | set(ranges) | set(fixed)
    dup = [k for k in named if sum(k in d for d in (grid, ranges, fixed)) > 1]
    if dup:
        raise _err(path, f"input {dup[0]} is given more than once (grid, random, fixed)")
    missing = [k for k, s in spec.items() if s[3] is None and k not in named]
    if missing:
        raise _err(path, f"input {missing[0]} is required for model {model}")
    n = math.prod(len(v) for v in grid.values()) * max(count, 1)
    if n > max_cases:
        raise _err(path, f"the config defines {n:,} cases, more than {max_cases:,} (--max-cases; a million "
                         f"cases take about 0.6 GB before the first runs): split it, or raise --max-cases")
    rng = np.random.default_rng(seed)
    keys = list(grid)
    rows = []
    for pt in (itertools.product(*(a.points() for a in grid.values())) if grid else [()]):
        base = {**{k: s[3] for k, s in spec.items()}, **fixed, **dict(zip(keys, pt))}
        for _ in range(count or 1):
            r = dict(base)
            for key, (lo, hi) in ranges.items():
                r[key] = float(rng.uniform(lo, hi))
            rows.append(r)
    cases = pd.DataFrame(rows)
    cases.index.name = "case_id"
    return cases


def _relations(path: Path, cases: pd.DataFrame, ac: Any, invalid: str) -> tuple[pd.DataFrame, pd.DataFrame | None]:
    """The rules between inputs that the command line has (the engine fails at or below V1; without
    its fuel the airplane weighs at least its operating empty mass): "refuse" names the first case
    that breaks one, "skip" leaves every such case out. Returns (the cases kept, the cases left out
    with their ``reason``, every rule they break joined by "; "; None when refusing)."""
    from brake_model.apps.flags import mass_range
    rules = []
    if "vef_kcas" in cases and "v1_kcas" in cases:      # (NaN: no engine failure, never broken)
        rules.append((cases["vef_kcas"] > cases["v1_kcas"], "vef_kcas above v1_kcas",
                      lambda r: f"vef_kcas = {r['vef_kcas']:.10g} KCAS (case {r.name}) is not <= v1_kcas = "
                                f"{r['v1_kcas']:.10g} KCAS (the engine fails before the decision speed)"))
    if "fuel_kg" in cases and "mass_kg" in cases:       # (NaN: the host's tanks, never broken)
        lo = mass_range(ac)[0]
        rules.append((cases["mass_kg"] - cases["fuel_kg"] < lo, f"mass_kg - fuel_kg below {lo:.10g} kg",
                      lambda r: f"fuel_kg = {r['fuel_kg']:.10g} kg (case {r.name}) is not <= mass_kg - {lo:.10g} = "
                                f"{r['mass_kg'] - lo:.10g} kg (without its fuel the {ac.label} would weigh less "
                                "than its operating empty mass)"))
    reason = pd.Series("", index=cases.index)
    for bad, words, refusal in rules:
        if bad.any() and invalid == "refuse":
            raise _err(path, refusal(cases[bad].iloc[0]) + " (sweep.invalid_combinations = 'skip' leaves such "
                             "cases out)")
        # a case that breaks both rules names both (the summary counts it under each)
        reason[bad] = reason[bad].where(reason[bad] == "", reason[bad] + "; ") + words
    if invalid == "refuse":
        return cases, None
    out = reason != ""
    return cases[~out], cases[out].assign(reason=reason[out])


def load_config(path: Path | dict, max_cases: int | None = None) -> SweepConfig:
    """Read and validate a sweep config, a TOML file or a dict of its tables (:func:`toml_shaped`;
    its refusals name it "config", its default name too); every problem names the key, before any
    case runs. A config of more than ``max_cases`` cases (default MAX_CASES) is refused."""
    if isinstance(path, dict):
        raw, path = toml_shaped(path), Path("config")
    else:
        raw = read_toml(path)
    model, seed, outputs, aircraft, name, physics, invalid = _sweep_table(raw, path)
    from brake_model.params import load_aircraft
    ac = load_aircraft(aircraft, physics=physics)    # fails now with a clear error for an unknown aircraft
    grid = _grid(raw, path, model)
    count, ranges = _random(raw, path, model)
    fixed_table = raw.get("fixed", {})
    if not isinstance(fixed_table, dict):
        raise _err(path, "[fixed] must be a table")
    fixed = {k: _value(path, model, k, v) for k, v in fixed_table.items()}
    cases = _cases(path, model, grid, count, ranges, fixed, seed, MAX_CASES if max_cases is None else max_cases)
    _check_airplane_cases(path, cases, ranges, ac)
    cases, skipped = _relations(path, cases, ac, invalid)
    if cases.empty:
        raise _err(path, f"every one of the config's {len(skipped):,} cases breaks a rule between its inputs "
                         f"(the first: {skipped['reason'].iloc[0]}): nothing to run")
    # the physics set is part of what the dataset holds, given or by default
    # (and what an invalid combination does: the default said or not, one config)
    normal = {**raw, "physics": physics, "sweep": {**raw["sweep"], "invalid_combinations": invalid}}
    text = json.dumps(_numbers_as_values(normal), sort_keys=True, default=str)
    digest = hashlib.sha256(text.encode()).hexdigest()[:16]
    return SweepConfig(model, aircraft, seed, outputs, cases, digest, name, physics, skipped, json.loads(text))


def _numbers_as_values(v: Any) -> Any:
    """The config with each whole float as its integer (60000.0 and 60000 are one mass: one digest)."""
    if isinstance(v, dict):
        return {k: _numbers_as_values(x) for k, x in v.items()}
    if isinstance(v, list):
        return [_numbers_as_values(x) for x in v]
    return int(v) if isinstance(v, float) and v.is_integer() else v


def _check_airplane_cases(path: Path, cases: pd.DataFrame, ranges: dict[str, tuple[float, float]], ac: Any) -> None:
    """The inputs whose range depends on the airplane (the command line's rules,
    :func:`brake_model.apps.flags.check_airplane`), in every case and in the random ranges as
    written: masses in its mass range, the heat stacks at brakes-on below their limit, the surfaces
    among its tire curves."""
    from brake_model.apps.flags import brakes_on_temp_limit, mass_range
    from brake_model.units import ZERO_C
    if "mass_kg" in cases:
        lo, hi, why = mass_range(ac)
        if "mass_kg" in ranges and not (lo <= ranges["mass_kg"][0] and ranges["mass_kg"][1] <= hi):
            raise _err(path, f"random.ranges.mass_kg = [{ranges['mass_kg'][0]:g}, {ranges['mass_kg'][1]:g}] kg "
                             f"leaves [{lo:.10g}, {hi:.10g}] kg ({why})")
        bad = cases["mass_kg"][(cases["mass_kg"] < lo) | (cases["mass_kg"] > hi)]
        if len(bad):
            raise _err(path, f"mass_kg = {bad.iloc[0]:.10g} kg (case {bad.index[0]}) is outside "
                             f"[{lo:.10g}, {hi:.10g}] kg ({why})")
    limit = brakes_on_temp_limit(ac) if "brake_temp_c" in cases else None
    if limit is not None:
        limit_c, why = limit - ZERO_C, f"below the {ac.label}'s heat-stack temperature limit"
        if "brake_temp_c" in ranges and ranges["brake_temp_c"][1] >= limit_c:
            raise _err(path, f"random.ranges.brake_temp_c = [{ranges['brake_temp_c'][0]:g}, "
                             f"{ranges['brake_temp_c'][1]:g}] C leaves < {limit_c:.1f} C ({why})")
        bad = cases["brake_temp_c"][cases["brake_temp_c"] >= limit_c]
        if len(bad):
            raise _err(path, f"brake_temp_c = {bad.iloc[0]:.10g} C (case {bad.index[0]}) is not "
                             f"< {limit_c:.1f} C ({why})")
    if "touchdown_kias" in cases:       # a landing's braking: a setting whose deceleration the file gives
        from brake_model.apps.landing import check_braking
        for braking in sorted(set(cases["braking"])):
            try:
                check_braking(ac, braking)
            except ParameterError as exc:
                raise _err(path, f"braking = {braking!r} is not {exc.valid} ({exc.why})") from None
    for surface in sorted(set(cases["surface"])) if "surface" in cases else []:
        try:
            ac.tire.surface(surface)
        except ParameterError as exc:
            from brake_model.apps.flags import surface_sets_text
            raise _err(path, f"surface = {surface!r} is not {exc.valid} ({surface_sets_text(ac)})") from None
    if "surface" in cases:
        _check_surface_oats(path, cases, ac)


def _check_surface_oats(path: Path, cases: pd.DataFrame, ac: Any) -> None:
    """A surface defined only in cold air (compacted snow at -15 C and colder) with each case's OAT
    (NaN: the ISA day at its pressure altitude)."""
    from brake_model.apps.flags import surface_oat_problem
    from brake_model.units import FT, ZERO_C
    limited = [s for s in set(cases["surface"]) if ac.tire.surface(s).highest_oat is not None]
    for i, row in cases[cases["surface"].isin(limited)].iterrows():
        oat = row.get("oat_c", float("nan"))
        why = surface_oat_problem(ac.tire.surface(row["surface"]), row["surface"],
                                  None if pd.isna(oat) else float(oat) + ZERO_C,
                                  float(row.get("pressure_altitude_ft", 0.0)) * FT)
        if why:
            raise _err(path, f"oat_c = {why[0]:.10g} C (case {i}) is not {why[2]} C ({why[3]})")


#: the most cases one config may define unless --max-cases says more (a grid of a million cases
#: takes about 0.6 GB before the first runs), and the most it may ever define
MAX_CASES = 200_000
HARD_MAX_CASES = 20_000_000


