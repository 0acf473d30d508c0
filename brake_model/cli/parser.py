"""The command line's parser: every command's flags, named as the Python API's keywords (the unit
in the name: ``--mass-kg`` is ``mass_kg``) with the API's defaults (read from its functions, so
they are stated once) and the quantities' ranges and help (:mod:`brake_model.apps.flags`). Built
without numpy: ``brake-model --help`` starts in a few tens of milliseconds."""
from __future__ import annotations

import argparse
import re
from typing import Any, Callable

from brake_model import api
from brake_model.apps import flags
from brake_model.api.tools import sweep_example_names
from brake_model.cli import commands as cmd
from brake_model.vocabulary import PHYSICS_NAMES


class Parser(argparse.ArgumentParser):
    """An argparse parser whose errors are one line and exit status 2, that takes negative
    numbers in scientific notation and ``-inf``/``-nan`` as values (argparse alone reads ``-1e1``
    as a flag; the value's check then refuses them with the range), and that takes no shortened
    flags (``--mass`` for ``--mass-kg`` would drop the unit from what the user typed)."""

    def __init__(self, *args: Any, **kw: Any) -> None:
        kw.setdefault("allow_abbrev", False)
        super().__init__(*args, **kw)
        self._negative_number_matcher = re.compile(r"^-((\d+\.?\d*|\.\d+)([eE][-+]?\d+)?|inf|infinity|nan)$",
                                                   re.IGNORECASE)

    def error(self, message: str) -> None:  # type: ignore[override]
        # argparse prefixes "argument --flag: " to a message that already starts with the flag
        message = re.sub(r"^argument (\S+): (\1 = )", r"\2", message)
        self.exit(2, f"{self.prog}: error: {message}\n")


class _Help(argparse.HelpFormatter):
    """Every flag's default in its help (the quantities' help states theirs in the flag's unit)."""

    def _get_help_string(self, action: argparse.Action) -> str:
        text = action.help or ""
        if "default" in text or action.default in (None, False, argparse.SUPPRESS) or action.required \
                or not action.option_strings:
            return text
        return f"{text}; default {action.default}"


class _Command:
    """A command's parser, whose flags take their defaults from its API function ``fn``."""

    def __init__(self, sub: Any, name: str, help: str, fn: Callable[..., Any] | None,
                 run: Callable[[argparse.Namespace], None], aircraft: bool | None = True) -> None:
        self.p = sub.add_parser(name, help=help, description=help, formatter_class=_Help)
        self.defaults = dict((fn.__kwdefaults__ or {}) if fn is not None else {})
        self.p.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
        if aircraft is not False:
            self.p.add_argument("--aircraft", required=bool(aircraft), default=None,
                                help="parameter set: an ID (see 'brake-model aircraft'), ID:variant, or a path to a "
                                     "parameters.toml")
        self.p.set_defaults(func=run)

    def q(self, name: str, required: bool = False, help: str | None = None, default_text: str | None = None,
          group: Any = None) -> None:
        """The flag of quantity ``name`` with the API's default."""
        flags.add(group or self.p, name, None if required else self.defaults.get(name), help=help,
                  required=required, default_text=default_text)

    def choice(self, name: str, choices: tuple[str, ...], help: str, group: Any = None) -> None:
        default = self.defaults.get(name)
        (group or self.p).add_argument("--" + name.replace("_", "-"), dest=name, choices=choices, default=default,
                                       help=help + (f"; default {default}" if default is not None else ""))

    def switch(self, name: str, help: str) -> None:
        default = self.defaults.get(name)
        self.p.add_argument("--" + name.replace("_", "-"), dest=name, action=argparse.BooleanOptionalAction,
                            default=default, help=help + ("" if default is None else f"; default {'on' if default else 'off'}"))

    def physics(self, why: str) -> None:
        self.choice("physics", PHYSICS_NAMES, f"the physics set ({why})")

    def files(self, *names: str) -> None:
        texts = {"history": "write the time history to FILE.csv or FILE.parquet (units in the column names and, in "
                            "parquet, the fields' metadata; an existing file is replaced)",
                 "soak_history": "write the heat soak after the stop (stack, housing, wheel, fuse plug, indicated "
                                 "temperature) to FILE.csv or FILE.parquet",
                 "plot": "draw the stop (and the heat soak after it) into FILE.png"}
        for n in names:
            self.p.add_argument("--" + n.replace("_", "-"), dest=n, default=None, metavar="FILE", help=texts[n])


_PAPER_WHY = "default paper: this is the paper's own relation"
_BEST_WHY = "default best-estimate: a simulated operation, the airplane as it is; paper: Daidzic's assumptions"
_SURFACE = ("runway surface, one of the parameter set's tire curves (the shipped airplanes': dry and wet; the "
            "best-estimate set adds the contaminated runways of FAA AC 25-31, compacted-snow-cold, snow, ice and "
            "water-or-slush)")


def _vmbe(sub: Any) -> None:
    c = _Command(sub, "vmbe", "maximum braking energy speed V_MBE, Eq (18)", api.vmbe, cmd.cmd_vmbe)
    c.q("mass_kg", required=True)
    c.q("pressure_altitude_ft", default_text="0 (not with --sigma)")
    c.q("oat_c", default_text="ISA")
    c.q("sigma", default_text="from the altitude and OAT; given, it replaces them and no KCAS is computed")
    for name in ("wind_kt", "headwind_factor", "tailwind_factor", "slope_pct"):
        c.q(name)
    c.q("slope_length_ft", default_text="none: needed with a slope (the braking length or the ASDA)")
    c.q("wear")
    c.q("brake_temp_c", default_text="the parameter set's MBE reference temperature")
    c.q("taxi_energy_mj")
    c.physics(_PAPER_WHY)


def _stop(sub: Any) -> None:
    c = _Command(sub, "stop", "one stop: the constant-deceleration thermal solution (C11), or the dynamic model",
                 api.stop, cmd.cmd_stop)
    c.q("mass_kg", required=True)
    g = c.p.add_mutually_exclusive_group(required=True)
    c.q("brakes_on_gs_kt", group=g)
    c.q("brakes_on_gs_mps", group=g)
    c.q("decel_mps2", default_text=f"{c.defaults['decel_mps2']:g}, the paper's Figure 7")
    c.q("wear")
    c.q("brake_temp_c", default_text=f"{c.defaults['brake_temp_c']:g}, Figure 7")
    c.q("oat_c", help="outside air temperature (the dynamic model's atmosphere)", default_text="ISA")
    c.q("brake_ambient_c", default_text=f"{c.defaults['brake_ambient_c']:g}, the paper's Figure 7")
    c.q("h_w_m2k", default_text="100, Figure 7; with --cooling constant only")
    c.q("slope_pct")
    c.choice("model", ("analytic", "dynamic"), "the analytic constant-deceleration solution (C11) or the full "
             "nonlinear model")
    c.physics(_PAPER_WHY)
    # the dynamic model's own flags: None until given, so that the analytic stop can refuse them
    d = api.DYNAMIC_KEYWORDS
    p = c.p
    p.add_argument("--braking", choices=("autobrake", "max-manual"), default=None,
                   help=f"dynamic model: the autobrake at --decel-mps2, or maximum manual braking; default {d['braking']}")
    p.add_argument("--anti-skid", action=argparse.BooleanOptionalAction, default=None,
                   help="dynamic model: anti-skid; default on")
    p.add_argument("--surface", default=None, help=f"dynamic model: {_SURFACE}; default {d['surface']}")
    p.add_argument("--thermal", choices=("lumped", "1d"), default=None,
                   help=f"dynamic model: lumped heat stack, or conduction through the disc (1-D); default {d['thermal']}")
    p.add_argument("--cooling", choices=("constant", "correlation"), default=None,
                   help="dynamic model: the constant coefficient --h-w-m2k, or the disc correlation (C7) plus "
                        f"radiation; default {d['cooling']}")
    p.add_argument("--per-wheel", action="store_true", default=None, help="dynamic model: integrate every wheel "
                   "(default: identical wheels integrated once)")
    p.add_argument("--solver", choices=("compiled", "solve_ivp"), default=None,
                   help="dynamic model: the compiled Rosenbrock solver, or the components under solve_ivp; "
                        f"default {d['solver']}")
    c.files("history", "soak_history")


def _cooling(sub: Any) -> None:
    c = _Command(sub, "cooling", "brake cooling time, Eq (C12)", api.cooling, cmd.cmd_cooling, aircraft=None)
    c.q("brake_temp_c", required=True, help="heat-stack temperature at the start")
    c.q("oat_c", help="outside air temperature (the cooling ambient)", default_text="none: give it or "
        "--brake-ambient-c")
    c.q("brake_ambient_c", default_text="the outside air")
    c.q("target_temp_c", required=True)
    c.q("d_per_s", default_text="from --aircraft and --h-w-m2k")
    c.q("h_w_m2k", default_text="none: with --aircraft instead of --d-per-s")
    c.q("wear")
    c.physics(_PAPER_WHY)


def _rto(sub: Any) -> None:
    c = _Command(sub, "rto", "rejected takeoff: JSBSim full flight dynamics with the brake model (or the point-mass "
                 "model's reject from V1)", api.rto, cmd.cmd_rto)
    c.q("mass_kg", required=True)
    c.q("v1_kcas", required=True)
    g = c.p.add_mutually_exclusive_group()
    c.q("vef_kcas", default_text="none: a reject at V1 without an engine failure", group=g)
    c.q("start_speed_kcas", default_text="none: from brake release", group=g)
    c.q("pressure_altitude_ft")
    c.q("oat_c", default_text="ISA")
    c.q("wind_kt")
    c.q("slope_pct")
    c.p.add_argument("--surface", default=c.defaults["surface"], help=_SURFACE)
    c.q("wear")
    c.q("brake_temp_c", default_text=f"{c.defaults['brake_temp_c']:g}, a brake warmed by the taxi-out (the paper's "
        "Figure 7 stop starts at 126.85)")
    c.q("brake_ambient_c", default_text="the outside air")
    c.switch("anti_skid", "anti-skid")
    c.choice("braking", ("max-manual", "autobrake"), "maximum manual braking (the pilot's pedal ramp), or the "
             "autobrake's RTO setting")
    c.switch("reverse_thrust", "reversers on the operating engines (off for the AFM dry accelerate-stop distance)")
    c.q("fuel_kg", default_text="the host's tank contents")
    c.q("cg_main_share", default_text="the parameter set's")
    c.choice("model", ("jsbsim", "point-mass"), "JSBSim full dynamics with the brake model, or the point-mass "
             "model's reject from V1 (the cooling schedule's reference stop: no takeoff roll, no engine failure)")
    c.physics(_BEST_WHY)
    c.files("history", "soak_history", "plot")


def _landing(sub: Any) -> None:
    c = _Command(sub, "landing", "a landing from the touchdown to the stop (JSBSim full dynamics, or the point-mass "
                 "model), with the heat soak after it: fuse plug and indicated temperature", api.landing,
                 cmd.cmd_landing)
    c.q("mass_kg", required=True)
    c.q("touchdown_kias", required=True)
    c.choice("braking", api.LANDING_BRAKINGS, "maximum manual braking, or an autobrake setting the parameter file "
             "gives the deceleration of (Boeing's 1, 2, 3, max; Airbus' lo, med)")
    c.switch("reverse_thrust", "reversers of every engine at the detent down to the cancel speed")
    c.choice("model", ("jsbsim", "point-mass"), "JSBSim full dynamics with the brake model, or the point-mass model")
    for name in ("pressure_altitude_ft", "oat_c", "wind_kt", "slope_pct"):
        c.q(name, default_text="ISA" if name == "oat_c" else None)
    c.p.add_argument("--surface", default=c.defaults["surface"], help=_SURFACE)
    c.q("wear")
    c.q("brake_temp_c", default_text="the OAT: a brake cooled in the cruise",
        help="heat-stack (and wheel) temperature before the landing")
    c.physics(_BEST_WHY)
    c.files("history", "soak_history", "plot")


def _turnaround(sub: Any) -> None:
    c = _Command(sub, "turnaround", "heat-stack temperatures through a landing, taxiing, the turnaround and an RTO",
                 api.turnaround, cmd.cmd_turnaround)
    c.q("landing_mass_kg", required=True)
    c.q("touchdown_kias", help="indicated airspeed at the touchdown (taken as calibrated; at the airport, the OAT)")
    c.q("takeoff_mass_kg", required=True)
    c.q("brakes_on_gs_kt", required=True, help="ground speed at brakes on in an RTO at V1")
    for name in ("taxi_stops_in", "taxi_stops_out", "turnaround_min"):
        c.q(name)
    c.choice("turnaround_cooling", ("ground", "gear-down"), "the turnaround on the ground, or gear-down in the air")
    c.q("pressure_altitude_ft")
    c.q("oat_c", default_text="ISA at the airport")
    c.q("brake_temp_c", help="heat-stack temperature before the landing",
        default_text=f"{c.defaults['brake_temp_c']:g}, a brake after the last taxi-out and the cruise")
    c.q("takeoff_limit_c", default_text="the parameter set's dispatch limit, a reading (the B737-800's 192), where "
        "it has one, else 150, the A320 FCTM's (the brake energy of an RTO kept)")
    c.q("wear")
    c.physics(_BEST_WHY)
    c.files("history")


def _cooling_schedule(sub: Any) -> None:
    c = _Command(sub, "cooling-schedule", "the brake cooling schedule made from the model: reference energy, "
                 "adjusted energy, cooling times, zones (CSV, PNG, HTML; --json prints it)", api.cooling_schedule,
                 cmd.cmd_cooling_schedule)
    c.choice("model", ("point-mass", "jsbsim"), "the stops through the point-mass model (minutes), or through "
             "JSBSim full dynamics (about five times longer)")
    c.p.add_argument("--out", default=None, help="output folder of the CSV, PNG, HTML and JSON files (each file "
                     "replaced, the rest of the folder kept); "
                     "default out/cooling-schedule/ID, or ID-wear-X with --wear X")
    c.p.add_argument("--workers", type=int, default=c.defaults["workers"],
                     help="local worker processes (Dask) for the stops; default 1, in this process: a schedule's "
                          "stops take minutes, and worker processes pay their start-up (the sweep's default is 2)")
    c.p.add_argument("--no-progress", action="store_true", help="no progress bar")
    c.p.add_argument("--grid", default=None, metavar="FILE.toml",
                     help="a TOML file of some of the schedule grid's keys, which replace the shipped grid's (oat_c, "
                          "pressure_altitude_ft, brakes_on_kias, mass_points, cooling_energy_mftlb, ...: the guide "
                          "lists them); default the shipped grid (the QRH's layout)")
    c.q("wear", help="the brakes' wear fraction the schedule is made for (0 new, 1 fully worn): the stops, the cooling "
        "minutes, the no-special-procedure limit and the melt zone take that heat sink (the best-estimate caution "
        "zone is always the fully worn one's)")
    c.physics(_BEST_WHY)


def _sweep(sub: Any) -> None:
    c = _Command(sub, "sweep", "a parameter sweep on Dask (local worker processes or a cluster)", api.sweep,
                 cmd.cmd_sweep, aircraft=False)
    p = c.p
    which = p.add_mutually_exclusive_group(required=True)
    which.add_argument("config", nargs="?", default=None, help="CONFIG.toml (its [sweep] physics key chooses the "
                       "physics set: default paper for the analytic and dynamic models, best-estimate for the JSBSim "
                       "ones)")
    which.add_argument("--example", default=None, metavar="NAME",
                       help="run a config shipped with the package instead: " + ", ".join(sweep_example_names()) + "; "
                            "'--example list' lists them with what each computes and its file (to copy and edit)")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--workers", type=int, default=None, help="local worker processes; default 2")
    g.add_argument("--scheduler", default=None, help="address of an existing Dask scheduler, tcp://HOST:PORT or "
                   "tls://HOST:PORT (mutual TLS: --tls-ca-file, --tls-cert, --tls-key)")
    p.add_argument("--out", default=None, help="results folder (a parquet dataset; a rerun resumes it); "
                   "default out/sweeps/NAME")
    p.add_argument("--limit", type=int, default=None, help="run at most this many new cases; default all")
    p.add_argument("--retry-failed", action="store_true", help="run again the cases whose recorded run failed")
    p.add_argument("--max-cases", type=int, default=None, help="refuse a config of more cases than this; "
                   "default 200,000")
    p.add_argument("--allow-many-workers", action="store_true", help="allow more than 4 local workers per core")
    p.add_argument("--dashboard", nargs="?", const=":8787", default=None, metavar="ADDR",
                   help="serve Dask's dashboard of the local cluster at ADDR (a port alone, or :8787 when given "
                   "alone, on 127.0.0.1 only); default none")
    p.add_argument("--no-progress", action="store_true", help="no progress bar (there is none off a terminal)")
    p.add_argument("--repair", action="store_true", help="set aside the parts of the dataset that cannot be read "
                   "(their cases run again) and write a damaged _sweep.json anew")
    for flag, what in (("--tls-ca-file", "the certificate authority (PEM) that signed the cluster's certificates"),
                       ("--tls-cert", "this client's certificate (PEM)"),
                       ("--tls-key", "this client's private key (PEM; default: in the --tls-cert file)")):
        p.add_argument(flag, default=None, metavar="FILE", help=f"with a tls:// --scheduler: {what}")


def _tools(sub: Any) -> None:
    va = _Command(sub, "validate", "reproduce the paper's figures and Table 3 and the published operational data; "
                  "write a report", None, cmd.cmd_validate, aircraft=None).p
    va.set_defaults(aircraft="B737-400")
    for action in va._actions:      # the paper's rows run on the paper's airplane: not any parameter set
        if "--aircraft" in action.option_strings:
            action.help = ("the airplane of the paper's rows: a parameter set with an as-computed variant (the "
                           "paper's printed values); default B737-400, the only shipped one")
    va.add_argument("--out", default=None, help="output folder (its report files are replaced); default "
                    "out/validation, out/validation-quick with --quick, and the scripts' names appended with --only")
    va.add_argument("--quick", action="store_true",
                    help="fewer full-dynamics runs and a coarse cooling schedule (under a minute instead of a few)")
    va.add_argument("--only", default=None, metavar="NAMES",
                    help="run only these scripts, comma-separated names or their unique beginnings "
                         "(table3,fig07); default all")
    va.add_argument("--no-progress", action="store_true", help="no progress bar")
    rp = _Command(sub, "report", "summary tables and plots of a history or results file", None, cmd.cmd_report,
                  aircraft=False).p
    rp.add_argument("results", help="RESULTS.parquet, RESULTS.csv, or a sweep's parquet folder")
    rp.add_argument("--out", required=True, help="output folder (its report files are replaced)")
    f = _Command(sub, "fmu", "an FMI 2.0 co-simulation FMU of one main gear's brake units (for Modelica tools)",
                 api.fmu, cmd.cmd_fmu)
    f.p.add_argument("--variant", default=None, help="a variant of the parameter set (the same as --aircraft ID:V)")
    f.p.add_argument("--out", required=True, help="FILE.fmu (an existing file is replaced)")
    f.p.add_argument("--surface", default=f.defaults["surface"], help=_SURFACE)
    f.q("wear")
    f.choice("cooling", ("constant", "correlation"), "the constant coefficient --h-w-m2k, or the disc correlation "
             "(C7) plus radiation")
    f.q("h_w_m2k", default_text="100, Figure 7; with --cooling constant only")
    f.q("brake_temp_c", help="heat-stack temperature at the start (a parameter of the FMU; below the heat-stack limit)")
    f.physics("the FMU's brake unit has the paper's physics only")
    _Command(sub, "aircraft", "list the shipped parameter sets and the physics sets each gives", None,
             cmd.cmd_aircraft, aircraft=False)
    co = _Command(sub, "compile", "compile the numerical kernels ahead into their cache (the first run after an "
                  "install does it otherwise, once: 20 s to 2.5 min)", api.compile, cmd.cmd_compile, aircraft=False)
    co.choice("model", ("all", "dynamic", "jsbsim"), "the kernels of the dynamic stop (stop --model dynamic, the "
              "point-mass landing), of the brake units in JSBSim (rto, landing), or both")
    _Command(sub, "demo", "a short demonstration of the analytic model", None, cmd.cmd_demo, aircraft=False)


def build_parser() -> argparse.ArgumentParser:
    from brake_model._version import __version__
    p = Parser(prog="brake-model", description="Airplane brake energy: V_MBE, heat-stack temperatures, RTOs, "
               "landings, brake cooling schedules (after Daidzic 2017). Knots are international knots (1852 m/h). "
               "Every command is a function of the Python API (import brake_model) with the same names.")
    p.add_argument("--version", action="version", version=f"brake-model {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=Parser)
    for add in (_vmbe, _stop, _cooling, _rto, _landing, _turnaround, _cooling_schedule, _sweep, _tools):
        add(sub)
    return p
