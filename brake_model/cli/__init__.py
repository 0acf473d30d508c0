"""The command line, ``brake-model COMMAND ...``: a thin layer over the Python API
(:mod:`brake_model.api`). Every flag is an API keyword (``--mass-kg`` is ``mass_kg``), every
command's ``--json`` is its Result's summary; the parser is :mod:`brake_model.cli.parser`, the
commands :mod:`brake_model.cli.commands`. Aviation units at this edge only (flags and columns say
their unit). Bad input prints one line naming the flag and exits with status 2.
"""
from __future__ import annotations

import argparse
import gc
import re
import sys
import warnings
from typing import Any, Sequence

from brake_model.apps.flags import flag_name
from brake_model.cli.output import forget_created_folders, remove_created_folders
from brake_model.cli.parser import build_parser
from brake_model.errors import BrakeModelError, ParameterError, SolverError

__all__ = ["build_parser", "main", "run"]

#: a keyword named in a refusal's text: an identifier with an underscore (v1_kcas), or name='value'
_IDENT = re.compile(r"\b[a-z][a-z0-9]*(?:_[a-z0-9]+)+\b")
_KEYWORD_VALUE = re.compile(r"\b([a-z][a-z0-9_]*)='([^']*)'")


def flag_words(text: str, args: argparse.Namespace) -> str:
    """``text`` with the command's keywords it names as their flags (``brakes_on_gs_kt`` as
    ``--brakes-on-gs-kt``, ``model='dynamic'`` as ``--model dynamic``); other words kept."""
    dests = set(vars(args))
    text = _KEYWORD_VALUE.sub(lambda m: f"{flag_name(m[1])} {m[2]}" if m[1] in dests else m[0], text)
    return _IDENT.sub(lambda m: flag_name(m[0]) if m[0] in dests else m[0], text)


def _command_parser(parser: Any, args: Any) -> Any:
    """The parser of the command ``args`` ran (``brake-model sweep``'s, ...)."""
    import argparse
    return next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction)).choices[args.command]


def in_flag_words(exc: ParameterError, args: argparse.Namespace, positionals: dict[str, str] | None = None
                  ) -> ParameterError:
    """The API's refusal in the command line's words: the keyword it names, and those its text
    names, as the flags (``mass_kg`` as ``--mass-kg``, ``model='dynamic'`` as ``--model dynamic``);
    a switch as the flag typed (``--no-anti-skid``); an argument without a flag as its usage line
    names it (``positionals``: ``config`` as ``CONFIG``)."""
    dests = set(vars(args))
    if exc.name in (positionals or {}):
        return exc.renamed((positionals or {})[exc.name])
    if exc.name.startswith("-") or exc.name not in dests:
        return exc

    def words(text: str) -> str:
        return flag_words(text, args)
    out = exc.renamed(flag_name(exc.name))
    typed = getattr(args, exc.name)
    if isinstance(typed, bool):
        out = exc.renamed(flag_name(exc.name) if typed else "--no-" + exc.name.replace("_", "-"))
        out.value = "(given)"
    out.valid, out.why = words(exc.valid), words(exc.why)
    Exception.__init__(out, out._message())
    return out


def _given_once(parser: Any, args: Any, argv: list[str]) -> None:
    """Refuse a flag given twice (``--mass-kg 60000 ... --mass-kg 65000``: argparse would take the
    last without a word), or a switch given both ways, in one line."""
    import argparse
    seen: dict[str, str] = {}
    for tok in argv:
        if tok == "--":
            break
        if not tok.startswith("--"):
            continue
        flag = tok.split("=")[0]
        key = flag.removeprefix("--no-") if flag.startswith("--no-") else flag.removeprefix("--")
        if key in seen:
            sub = _command_parser(parser, args)
            twice = "twice" if seen[key] == flag else f"as {seen[key]} and as {flag}"
            sub.error(f"{flag} is given {twice}: give it once")
        seen[key] = flag


def _unknown(parser: Any, args: Any, extra: list[str]) -> None:
    """Refuse what the command does not know in one line, in the command's name, with the nearest
    of its flags (argparse says only "unrecognized arguments", in the program's name)."""
    import argparse
    import difflib
    sub = _command_parser(parser, args)
    flags = sorted(o for a in sub._actions for o in a.option_strings if o.startswith("--"))
    first = next((x for x in extra if x.startswith("-")), extra[0])
    if not first.startswith("-"):
        sub.error(f"unexpected argument {first!r} (brake-model {args.command} --help)")
    near = difflib.get_close_matches(first.split("=")[0], flags, n=1)
    hint = f": did you mean {near[0]}?" if near else ""
    sub.error(f"{first} is not a flag of {args.command}{hint} (its flags: brake-model {args.command} --help)")


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``brake-model`` console script."""
    parser = build_parser()
    try:
        args, extra = parser.parse_known_args(argv)
        if extra:
            _unknown(parser, args, extra)
        _given_once(parser, args, sys.argv[1:] if argv is None else list(argv))
    except SystemExit as exc:       # --help (0) or a refused flag (2, its one line printed)
        return int(exc.code or 0)
    forget_created_folders()
    try:
        with warnings.catch_warnings():
            # numpy's overflow warnings would add lines to the one-line contract; a non-finite
            # result is refused by the Result instead
            warnings.simplefilter("ignore", RuntimeWarning)
            try:
                args.func(args)
            except ParameterError as exc:
                bare = {a.dest: a.metavar or a.dest.upper() for a in _command_parser(parser, args)._actions
                        if not a.option_strings}
                raise in_flag_words(exc, args, bare) from None
    except BrakeModelError as exc:
        if type(exc).__name__ == "SweepInterrupted":       # Ctrl-C: what was saved, how to resume
            print(f"brake-model {args.command}: {exc}", file=sys.stderr)
            return 130
        remove_created_folders()            # a refusal leaves no empty output folder behind
        # a solver's refusal (the airplane would fly) may name the keyword of the input behind it; a
        # data file's names the file's own keys, which are not flags
        text = flag_words(str(exc), args) if isinstance(exc, SolverError) else str(exc)
        print(f"brake-model {args.command}: error: {text}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"brake-model {args.command}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0
    except OSError as exc:      # a file that could not be written after all (a disk full, a folder gone)
        remove_created_folders()
        where = f" ({exc.filename})" if exc.filename else ""
        print(f"brake-model {args.command}: error: {exc.strerror or exc}{where}", file=sys.stderr)
        return 1
    return 0


#: the commands that run one computation of seconds (not sweeps, validations or schedules)
_ONE_COMPUTATION = frozenset({"vmbe", "stop", "cooling", "rto", "landing", "turnaround", "aircraft", "demo", "fmu"})


def run() -> None:
    """The console script (and ``python -m brake_model``): :func:`main` in a process marked as the
    command line's own (numba, if a command needs it, is imported without the probes this package
    does not need: :func:`brake_model._jit.command_line_process`; a command of one computation
    runs without the cyclic garbage collector), then the exit. Every object alive is frozen out of
    the garbage collector first: the interpreter's collections at shutdown would walk numba's
    compiler objects for 0.3-0.5 s to free memory the exit frees anyway (the objects are still
    finalized as usual)."""
    from brake_model import _jit
    _jit.command_line_process()
    if len(sys.argv) > 1 and sys.argv[1] in _ONE_COMPUTATION:
        # one computation of a few seconds: its cyclic garbage is small, and the collector's passes
        # over the objects numba and pandas create as they import cost 5-10 % of the run
        gc.disable()
    code = main()
    gc.freeze()
    sys.exit(code)
