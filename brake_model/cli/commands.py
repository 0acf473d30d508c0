"""The commands: each reads its flags (named as the Python API's keywords: ``--mass-kg`` is
``mass_kg``), calls its function of :mod:`brake_model.api`, writes the files its flags name and
prints the summary (:func:`brake_model.cli.output.emit`). The physics, the checks and the
summaries are the API's; the files and the words are the command line's."""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any, Callable

from brake_model import api
from brake_model.cli import rows as R
from brake_model.cli.output import basis_line, distinct_files, emit, out_dir, out_file

#: the flags that name files (their API keywords are switches)
_FILE_FLAGS = ("history", "soak_history", "plot")


def keywords(fn: Callable[..., Any]) -> tuple[str, ...]:
    """The keyword-only parameters of an API function (the names its flags share)."""
    code = getattr(fn, "__wrapped__", fn).__code__
    return code.co_varnames[code.co_argcount:code.co_argcount + code.co_kwonlyargcount]


def given(args: argparse.Namespace, fn: Callable[..., Any], **extra: Any) -> dict[str, Any]:
    """The keywords of ``fn`` that the command's flags give (a flag left at None leaves the API's
    default, which its help states), the file flags left out, ``extra`` over them."""
    kw = {n: getattr(args, n) for n in keywords(fn)
          if n not in _FILE_FLAGS and getattr(args, n, None) is not None}
    kw.update(extra)
    return kw


def _files(args: argparse.Namespace) -> dict[str, Path]:
    """The output files the flags name, checked before the computation (one line if refused)."""
    out = {k: out_file("--" + k.replace("_", "-"), getattr(args, k), (".csv", ".parquet"))
           for k in ("history", "soak_history") if getattr(args, k, None) is not None}
    if getattr(args, "plot", None) is not None:
        out["plot"] = out_file("--plot", args.plot, (".png",))
    return distinct_files(out)


def _write(result: api.Result, args: argparse.Namespace, files: dict[str, Path]) -> None:
    """Write the files the flags name; the summary says where."""
    if "history" in files:
        result.write_history(files["history"])
    if "soak_history" in files:
        result.write_soak_history(files["soak_history"])
    if "plot" in files:
        result.plot(files["plot"])
    for k in files:
        result.summary[k] = getattr(args, k)


# ----------------------------------------------------------------------------- the paper's relations
def cmd_vmbe(args: argparse.Namespace) -> None:
    r = api.vmbe(args.aircraft, **given(args, api.vmbe))
    emit(r.summary, R.VMBE, args.json, r.title)


def cmd_cooling(args: argparse.Namespace) -> None:
    r = api.cooling(args.aircraft, **given(args, api.cooling))
    emit(r.summary, R.cooling(r.summary), args.json, r.title)


#: the entry point a point-mass stop runs (its compile is what a first run would wait for)
_STOP_KERNELS = ("stop_solver.integrate",)


def _first_run_interpreted() -> Any:
    """One stop in the console script's process: if its kernel is not compiled yet, it runs as
    plain Python (about 4 s, the same numbers) instead of waiting 20 s to 2.5 min; returns what
    :func:`_compile_after` needs (None: compiled as usual). brake_model._jit.first_run_uncompiled."""
    from brake_model import _jit
    return _jit.first_run_uncompiled(_STOP_KERNELS) if _jit.is_command_line_process() else None


def _compile_after(pending: Any) -> None:
    """Once the stop has succeeded (a refused input starts nothing and prints its one line only):
    the background compile for the next runs, and its line on stderr."""
    if pending is not None:
        from brake_model import _jit
        _jit.compile_in_background(pending, "dynamic")


def cmd_stop(args: argparse.Namespace) -> None:
    pending = _first_run_interpreted() if args.model == "dynamic" else None
    files = _files(args)
    r = api.stop(args.aircraft, **given(args, api.stop, history="history" in files,
                                        soak_history="soak_history" in files),
                 **{k: getattr(args, k) for k in api.DYNAMIC_KEYWORDS if getattr(args, k) is not None})
    _write(r, args, files)
    emit(r.summary, R.stop(r.summary, args.model), args.json, r.title)
    _compile_after(pending)


# ----------------------------------------------------------------------------- simulated operations
def cmd_rto(args: argparse.Namespace) -> None:
    from brake_model import _jit
    # one RTO in the console script's process: its brake kernel runs as plain Python in 0.2 s,
    # loading numba and the compiled kernel would cost 0.45 s more than it saves (bench_cli.py);
    # the numbers are the same. A process that calls main() (a test, a notebook) may run more
    # kernels after it: it keeps them compiled
    point_mass = args.model == "point-mass"
    pending = _first_run_interpreted() if point_mass else None
    if not point_mass and _jit.is_command_line_process():
        _jit.run_uncompiled()
    files = _files(args)
    r = api.rto(args.aircraft, **given(args, api.rto, history="history" in files or "plot" in files,
                                       soak_history="soak_history" in files or "plot" in files))
    _write(r, args, files)
    emit(r.summary, R.rto_point_mass(r.summary) if point_mass else R.rto(r.summary), args.json, r.title)
    _compile_after(pending)


def cmd_landing(args: argparse.Namespace) -> None:
    pending = _first_run_interpreted() if args.model == "point-mass" else None
    files = _files(args)
    r = api.landing(args.aircraft, **given(args, api.landing, history="history" in files or "plot" in files,
                                           soak_history="soak_history" in files or "plot" in files))
    _write(r, args, files)
    emit(r.summary, R.landing(r.summary), args.json, r.title)
    _compile_after(pending)


def cmd_turnaround(args: argparse.Namespace) -> None:
    files = _files(args)
    r = api.turnaround(args.aircraft, **given(args, api.turnaround))
    if "history" in files:
        r.write_history(files["history"])
        r.summary["history"] = args.history
    emit(r.summary, R.turnaround(r.summary), args.json, r.title)


def cmd_cooling_schedule(args: argparse.Namespace) -> None:
    ac = api.load_aircraft(args.aircraft, physics=args.physics)     # (the default folder is the airplane's)
    worn = f"-wear-{args.wear:g}" if args.wear else ""        # a worn brakes' schedule beside the new brakes'
    out = out_dir("--out", args.out or f"out/cooling-schedule/{ac.label.replace(':', '_')}{worn}")
    show = sys.stderr.isatty() and not args.no_progress and not args.json
    r = api.cooling_schedule(args.aircraft, **given(args, api.cooling_schedule, progress=show))
    paths = r.write(out)
    if args.json:
        print(r.to_json())
        return
    s = r.summary
    print(f"Brake cooling schedule, {r.title}; energies in million ft-lb per brake")
    z = s["caution_zone_mftlb"]
    print(f"  no special procedure up to {s['no_special_procedure_max_mftlb']:.1f}; caution (fuse plugs may melt) "
          f"{_f(z[0])} to {_f(z[1])}; fuse-plug melt zone from {_f(s['fuse_plug_melt_from_mftlb'])}")
    print(f"  {s['criterion']}")
    print(basis_line(s))
    for p in paths:
        print(f"  wrote {p}")


def _f(x: float | None) -> str:
    return "-" if x is None else f"{x:.1f}"


# ----------------------------------------------------------------------------- tools
def cmd_sweep(args: argparse.Namespace) -> None:
    config = args.config
    if args.example == "list":
        _list_examples(args.json)
        return
    if args.example is not None:
        config = api.sweep_example(args.example)
    out = str(out_dir("--out", args.out)) if args.out else None
    r = api.sweep(config, out=out, workers=args.workers, scheduler=args.scheduler, limit=args.limit,
                  retry_failed=args.retry_failed, max_cases=args.max_cases,
                  allow_many_workers=args.allow_many_workers, dashboard=args.dashboard,
                  progress=sys.stderr.isatty() and not args.json and not args.no_progress, repair=args.repair, tls_ca_file=args.tls_ca_file,
                  tls_cert=args.tls_cert, tls_key=args.tls_key)
    emit(r.summary, R.SWEEP, args.json, r.title)


def _list_examples(as_json: bool) -> None:
    examples = api.sweep_examples()
    if as_json:
        print(json.dumps(examples))
        return
    for name, e in examples.items():
        print(f"  {name:<24} {e['model']:<12} {e['about']}\n  {'':<24} {'':<12} {e['path']}")


def cmd_fmu(args: argparse.Namespace) -> None:
    out = out_file("--out", args.out, (".fmu",))
    r = api.fmu(args.aircraft, **given(args, api.fmu, out=out))
    emit(r.summary, R.FMU, args.json, r.title)


def cmd_validate(args: argparse.Namespace) -> None:
    from brake_model.apps.validate import failures, known_deviations, run_validation, select_scripts, variant_of
    from brake_model.errors import ParameterError

    scripts = select_scripts(args.only)
    api.load_aircraft(args.aircraft)      # an unknown --aircraft is refused now, in the flag's name
    try:
        api.load_aircraft(variant_of(args.aircraft, "as-computed"))
    except ParameterError:
        raise ParameterError("--aircraft", args.aircraft, "-", "a parameter set with an as-computed variant "
                             "(B737-400)", "the validation compares the paper's numbers with both") from None
    # a partial or quick run has its own folder unless told: it must not replace the full report
    default = "out/validation" + ("-quick" if args.quick else "") + (f"-{'-'.join(scripts)}" if args.only else "")
    out = out_dir("--out", args.out or default)
    summary, out = run_validation(out, quick=args.quick, aircraft=args.aircraft,
                                  progress=sys.stderr.isatty() and not args.no_progress and not args.json,
                                  scripts=scripts)
    failed, known = failures(summary), known_deviations(summary)
    if args.json:
        print(json.dumps({"rows": len(summary), "passed": int(summary["passed"].sum()), "quick": args.quick,
                          "scripts": list(scripts), "report": str(out / "report.html"),
                          "summary_csv": str(out / "summary.csv"),
                          "known_deviations": [f"{r.figure}: {r.item}" for r in known.itertuples()],
                          "failed": [f"{r.figure}: {r.item}" for r in failed.itertuples()]}))
    else:
        print(f"validation ({'quick' if args.quick else 'full'}): {int(summary['passed'].sum())} of {len(summary)} "
              f"rows pass, {len(known)} known deviations (the report gives their reasons); report: "
              f"{out / 'report.html'}")
        for i, r in enumerate(failed.itertuples()):
            print(("failing rows:\n" if i == 0 else "") + f"  {r.figure}: {r.item}: reference {r.reference_value:.6g}, "
                  f"model {r.model_value:.6g} {r.unit} (criterion: {r.criterion})")
    if len(failed):
        raise SystemExit(1)


def cmd_report(args: argparse.Namespace) -> None:
    from brake_model.apps.report import write_report
    path = write_report(Path(args.results), out_dir("--out", args.out))
    print(json.dumps({"report": str(path)}) if args.json else f"report: {path}")


def cmd_compile(args: argparse.Namespace) -> None:
    r = api.compile(**given(args, api.compile))
    if args.json:
        print(r.to_json())
        return
    s = r.summary
    if not s["jit"]:
        print("the kernels run as plain Python (NUMBA_DISABLE_JIT is set): nothing to compile")
        return
    print(f"Compiled {r.title}")
    for label in s["compiled"]:
        print(f"  {label:<32} compiled in {s['compile_time_s'][label]:.1f} s")
    for label in s["loaded"]:
        print(f"  {label:<32} in the cache already")
    print(f"  cache: {s['cache_folder'] or 'none writable: each process compiles its own'}")


def cmd_aircraft(args: argparse.Namespace) -> None:
    out = api.aircraft_list()
    if args.json:
        print(json.dumps(out))
        return
    print(f"  {'id':<18} {'host':<12} {'brakes':<8} {'physics':<20} name (variants)")
    for a in out:
        more = f" (variants: {', '.join(a['variants'])})" if a["variants"] else ""
        print(f"  {a['id']:<18} {a['host'] or '-':<12} {a['brake_material'] or '-':<8} {', '.join(a['physics']):<20} "
              f"{a['name']}{more}")


def cmd_demo(args: argparse.Namespace) -> None:
    from brake_model.apps.demo import demo_data, print_demo
    data = demo_data()
    if args.json:
        print(json.dumps(data))
    else:
        print_demo(data)
