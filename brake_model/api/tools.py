"""The tools of the public API: :func:`fmu` (an FMI 2.0 co-simulation FMU of one main gear's brake
units) and :func:`aircraft_list` (the shipped parameter sets, their hosts, brakes, variants and
physics sets)."""
from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

from brake_model.api import _inputs as inp
from brake_model.api._common import recorded, tracked
from brake_model.api.results import Result
from brake_model.errors import DataFileError, ParameterError
from brake_model.units import ZERO_C

if TYPE_CHECKING:
    from brake_model.params import AircraftParameters


@recorded
def fmu(aircraft: str | AircraftParameters, *, out: str | Path, variant: str | None = None, surface: str = "dry",
        wear: float = 0.0, cooling: str = "constant", h_w_m2k: float | None = None, brake_temp_c: float = 100.0,
        physics: str = "paper") -> Result:
    """Build the FMU of one main gear's brake units (:mod:`brake_model.hosts.fmu_gear`) into
    ``out`` (FILE.fmu, replaced): the parameter set's values are its start values, ``surface``,
    ``wear``, ``cooling`` ("constant" at ``h_w_m2k``, None: 100 W/(m^2 K), the paper's Figure 7; or
    "correlation", the disc correlation C7 plus radiation, which takes no ``h_w_m2k``) and the
    stack at ``brake_temp_c`` (below the heat-stack limit) its options. ``variant`` names a variant of
    ``aircraft`` (the same as "ID:variant"). The FMU's brake unit is the paper's physics set (a
    constant specific heat, the exponential tire curve): ``physics`` must be "paper". Summary:
    the keys of ``brake-model fmu --json``."""
    from brake_model.apps.fmu import build_fmu

    def run() -> Result:
        if inp.choice("physics", physics, ("paper", "best-estimate")) != "paper":
            raise ParameterError("physics", physics, "-", "paper", "the FMU's brake unit takes a constant specific "
                                 "heat and the exponential tire curve; the best-estimate laws are not in it")
        spec = aircraft
        if variant is not None:
            if not isinstance(aircraft, str) or ":" in aircraft:
                raise ParameterError("variant", variant, "-", "not given with aircraft 'ID:variant' or a loaded set",
                                     "the parameter set names its variant already")
            spec = f"{aircraft}:{variant}"
        try:
            ac = inp.airplane(spec, physics)
        except ParameterError as exc:
            if variant is None or "variants" not in exc.valid:      # (the loader's words for a variant)
                raise
            raise ParameterError("variant", variant, "-", exc.valid.replace("one of its variants:", "one of"), exc.why) from None
        temp = inp.si("brake_temp_c", brake_temp_c)
        inp.check_brakes_on_temp(ac, temp)
        how = inp.choice("cooling", cooling, ("constant", "correlation"))
        path, seconds = build_fmu(ac, Path(out), surface=inp.check_surface(ac, surface), wear=inp.si("wear", wear),
                                  cooling=how, alpha=inp.cooling_coefficient(how, h_w_m2k),
                                  initial_temp=temp)
        summary = {"aircraft": ac.label, "physics": ac.physics.name, "fmu": str(path), "build_time_s": seconds,
                   "size_bytes": path.stat().st_size, "brake_temp_c": temp - ZERO_C}
        return Result("fmu", summary, f"FMI 2.0 co-simulation FMU, one main gear of {ac.display_name}")
    return tracked(run)


def aircraft_list() -> list[dict[str, Any]]:
    """Every shipped parameter set: its ID, name, file, JSBSim host, brake material, variants and
    the physics sets it gives (best-estimate only where the file has the fields that set needs)."""
    import tomllib
    from brake_model.params import available_aircraft, load_aircraft
    out = []
    for ident in available_aircraft():
        ac = load_aircraft(ident)
        with open(ac.path, "rb") as f:
            variants = sorted(tomllib.load(f).get("variant", {}))
        try:
            load_aircraft(ident, physics="best-estimate")
            sets = ["paper", "best-estimate"]
        except DataFileError:
            sets = ["paper"]
        out.append({"id": ident, "name": ac.name, "path": str(ac.path),
                    "host": ac.jsbsim.host if ac.jsbsim is not None else None,
                    "brake_material": ac.heat_stack.material if ac.heat_stack is not None else None,
                    "variants": [f"{ident}:{v}" for v in variants], "physics": sets})
    return out


#: the models whose numerical kernels :func:`compile` compiles, and the commands that use them
COMPILE_MODELS = {"dynamic": "the dynamic stop (stop --model dynamic, landing and cooling-schedule --model point-mass, "
                             "dynamic sweeps)",
                  "jsbsim": "the brake units in JSBSim (rto, landing, cooling-schedule --model jsbsim, JSBSim sweeps)"}


def compile(*, model: str = "all") -> Result:      # the command's name, as each API function has
    """Compile the numerical kernels of ``model`` ("dynamic", "jsbsim" or "all") ahead, into the
    cache the commands load them from (``brake-model compile``): the first run after an install
    compiles them otherwise, 20 s to 2.5 min. Each model's kernels are compiled by one short
    computation of its own (a dynamic B737-400 stop from 150 kt, a JSBSim B737-400 RTO at 100
    KCAS), so they get the types the commands call them with. Kernels found in the cache are
    loaded, not compiled again. Summary: ``compiled`` (the kernels compiled now, with their
    seconds in ``compile_time_s``), ``loaded`` (those the cache held), ``cache_folder`` (None when
    no folder is writable: then every process compiles its own), ``jit`` (False when
    ``NUMBA_DISABLE_JIT=1``: the kernels run as plain Python and nothing is compiled)."""
    import time
    from brake_model import _jit
    from brake_model.api.stops import rto, stop
    names = tuple(COMPILE_MODELS) if inp.choice("model", model, ("all", *COMPILE_MODELS)) == "all" else (model,)
    runs = {"dynamic": lambda: stop("B737-400", mass_kg=60000.0, brakes_on_gs_kt=150.0, model="dynamic"),
            "jsbsim": lambda: rto("B737-400", mass_kg=60000.0, v1_kcas=100.0)}
    wall0 = time.perf_counter()
    with _jit.precompiling() as compiled:
        for name in names:
            runs[name]()
    done = [label for label, _ in compiled]
    summary = {"model": model, "models": list(names), "jit": _jit.enabled(),
               "cache_folder": None if _jit.cache_folder() is None else str(_jit.cache_folder()),
               "compiled": done, "compile_time_s": {label: s for label, s in compiled},
               "loaded": [k for k in _jit.kernels_ready() if k not in done],
               "wall_time_s": time.perf_counter() - wall0}
    return Result("compile", summary, "numerical kernels of " + ", ".join(COMPILE_MODELS[n] for n in names))


def _examples_folder() -> Path:
    """The shipped example sweep configs: ``brake_model/_sweeps`` in an installed wheel (pyproject's
    force-include), else ``scripts/sweeps/`` of the source checkout beside the package."""
    package = Path(__file__).resolve().parents[1]
    shipped = package / "_sweeps"
    return shipped if shipped.is_dir() else package.parent / "scripts" / "sweeps"


def sweep_example_names() -> list[str]:
    """The names of the shipped example sweep configs (their files' names, without reading them:
    the command line's --help lists them)."""
    return sorted(p.stem.replace("_", "-") for p in _examples_folder().glob("*.toml"))


def sweep_examples() -> dict[str, dict[str, Any]]:
    """The example sweep configs shipped with the package, by name (``brake-model sweep --example
    NAME``; the name is the config's [sweep] name): the file (``path``, to copy and edit), its
    ``model`` and what it computes (``about``, its opening comment)."""
    import tomllib
    out = {}
    for path in sorted(_examples_folder().glob("*.toml")):
        text = path.read_text(encoding="utf-8")
        head = []
        for line in text.splitlines():
            if not line.startswith("#"):
                break
            head.append(line[1:].strip())
        about = " ".join(head).split(" Run:")[0].strip()     # the comment up to how to run it
        sweep = tomllib.loads(text)["sweep"]
        out[sweep["name"]] = {"path": str(path), "model": sweep["model"], "about": about}
    return out


def sweep_example(name: str) -> Path:
    """The file of the shipped example sweep config ``name`` (see :func:`sweep_examples`)."""
    examples = sweep_examples()
    if name not in examples:
        raise ParameterError("example", name, "-", "one of " + ", ".join(examples))
    return Path(examples[name]["path"])
