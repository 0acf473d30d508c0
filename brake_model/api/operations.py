"""Operations: :func:`turnaround` (the heat stack through a landing, taxiing, the turnaround and an
RTO) and :func:`cooling_schedule` (the brake cooling schedule made from the model)."""
from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable

from brake_model.api import _inputs as inp
from brake_model.api._common import recorded, tracked
from brake_model.api.results import Result
from brake_model.errors import ParameterError, Shown
from brake_model.units import ZERO_C

if TYPE_CHECKING:
    from brake_model.params import AircraftParameters


@recorded
def turnaround(aircraft: str | AircraftParameters, *, landing_mass_kg: float, takeoff_mass_kg: float,
               brakes_on_gs_kt: float, touchdown_kias: float = 135.0, taxi_stops_in: int = 3, taxi_stops_out: int = 3,
               turnaround_min: float = 45.0, turnaround_cooling: str = "ground", oat_c: float | None = None,
               brake_temp_c: float = 65.0, takeoff_limit_c: float | None = None, wear: float = 0.0,
               pressure_altitude_ft: float = 0.0, physics: str = "best-estimate") -> Result:
    """The heat stack through a landing at ``touchdown_kias`` (at the airport's
    ``pressure_altitude_ft`` and the OAT: its ground speed at brakes on), taxi-in with its stops, the turnaround (``turnaround_cooling`` "ground",
    or "gear-down" in the air), taxi-out with its stops, and an RTO from ``brakes_on_gs_kt``, on the
    physics set's heat path (``turnaround_heat_path``: the paper set's lumped stack, C11-C12, the
    best-estimate set's heat network): the brake at the takeoff against ``takeoff_limit_c`` (the
    lumped stack, or the sensor's reading and its peak to come; None: the file's dispatch limit
    where the set has one, a reading, else the A320 FCTM's 150 C), the available energy and V_MBE
    then (Eq 24), and the fuse plugs after the landing and its taxi-in and after the RTO (their
    heat soaks on the ground at the airport). ``oat_c`` None: ISA at the airport. ``brake_temp_c``
    is the stack before the landing (65 C: a warm brake after the taxi-out and the cruise). The
    history (always kept) has the stack and, on the heat network, every node. Summary: the keys of
    ``brake-model turnaround --json``."""
    from brake_model.apps.turnaround import Turnaround, point_mass_stops, run_turnaround
    from brake_model.laws import atmosphere

    def run() -> Result:
        ac = inp.airplane(aircraft, physics)
        masses = {"landing_mass_kg": inp.si("landing_mass_kg", landing_mass_kg),
                  "takeoff_mass_kg": inp.si("takeoff_mass_kg", takeoff_mass_kg)}
        inp.check_masses(ac, **masses)
        temp = inp.si("brake_temp_c", brake_temp_c)
        inp.check_brakes_on_temp(ac, temp)
        alt = inp.si("pressure_altitude_ft", pressure_altitude_ft)
        oat = inp.si("oat_c", oat_c) if oat_c is not None else float(atmosphere.isa_temperature(alt))
        limit = _takeoff_limit(ac) if takeoff_limit_c is None else inp.si("takeoff_limit_c", takeoff_limit_c)
        if limit <= oat:
            raise ParameterError("takeoff_limit_c", round(limit - ZERO_C, 6), "C", f"> oat_c = {oat - ZERO_C:g}",
                                 "the brake never cools below the air")
        cooling = inp.choice("turnaround_cooling", turnaround_cooling, ("ground", "gear-down"))
        touchdown_gs = float(atmosphere.cas_to_tas(inp.si("touchdown_kias", touchdown_kias), alt, oat))
        x = Turnaround(landing_mass=masses["landing_mass_kg"], landing_speed=touchdown_gs,
                       takeoff_mass=masses["takeoff_mass_kg"], v1=inp.si("brakes_on_gs_kt", brakes_on_gs_kt),
                       taxi_stops_in=inp.si("taxi_stops_in", taxi_stops_in),
                       taxi_stops_out=inp.si("taxi_stops_out", taxi_stops_out),
                       turnaround=inp.si("turnaround_min", turnaround_min),
                       cooling="airborne" if cooling == "gear-down" else "ground", ambient=oat, initial_temp=temp,
                       takeoff_limit=limit, wear=inp.si("wear", wear), pressure_altitude=alt,
                       heat_path=ac.physics.turnaround_heat_path)
        if ac.physics.turnaround_stops == "point-mass":
            x = point_mass_stops(ac, x)
        res = run_turnaround(ac, x)
        summary = {"aircraft": ac.label, "physics": ac.physics.name, **res.summary}
        from brake_model.apps.plots import turnaround_figure
        return Result("turnaround", summary, f"Brake thermal history: landing, taxi, turnaround, taxi, RTO; "
                      f"{ac.display_name}", res.history, plotter=turnaround_figure)
    return tracked(run)


#: the takeoff limit where the parameter set gives no dispatch limit: the A320 FCTM's reading [K]
FCTM_TAKEOFF_LIMIT = 150.0 + ZERO_C


def _takeoff_limit(ac: AircraftParameters) -> float:
    """The turnaround's default takeoff limit [K]: the set's dispatch limit (a reading: the 737NG
    display's warm-brake threshold on the B737-800), else the A320 FCTM's 150 C."""
    wt = ac.wheel_thermal
    return wt.dispatch_limit if wt is not None and wt.dispatch_limit is not None else FCTM_TAKEOFF_LIMIT


class ScheduleResult(Result):
    """A brake cooling schedule: ``summary`` is its JSON object; :meth:`tables` its DataFrames,
    :meth:`write` its files (CSV, PNG, HTML, JSON), ``plot()`` its picture."""

    def tables(self) -> dict[str, Any]:
        """The reference energy (long form), the adjusted energy and the cooling table, each with
        its columns' units, the schedule's aircraft, physics and model and the version in ``attrs``."""
        from brake_model.api.results import with_units
        from brake_model.apps.schedule_files import schedule_tables
        return {name: with_units(df) for name, df in schedule_tables(self.summary).items()}   # (their attrs kept)

    def write(self, out: str | Path) -> list[Path]:
        """Write the schedule's files into the folder ``out`` (created); returns their paths."""
        from brake_model.apps.schedule_files import write_schedule
        folder = Path(out)
        folder.mkdir(parents=True, exist_ok=True)
        return write_schedule(self.summary, folder, self.title)

    def write_history(self, path: str | Path) -> Path:
        """A schedule has no history: its tables are :meth:`tables`, its files :meth:`write`."""
        raise ValueError(f"{self.command}: a schedule has no history; its tables: .tables(), its files: .write(out)")

    def write_soak_history(self, path: str | Path) -> Path:
        """A schedule has no soak history (see :meth:`write_history`)."""
        return self.write_history(path)

    def plot(self, path: str | Path | None = None) -> Any:
        """The schedule's chart (cooling_schedule.png's matplotlib Figure); saved to ``path`` (PNG)
        when given."""
        from brake_model.apps.schedule_files import schedule_figure
        fig = schedule_figure(self.summary, self.title)
        if path is not None:
            fig.savefig(path, dpi=100)
        return fig


def _stop_bar(total: int) -> Callable[[], None]:
    """A tqdm bar on stderr of ``total`` stops; returns its one-step update."""
    import sys

    from tqdm import tqdm
    bar = tqdm(total=total, unit="stop", file=sys.stderr, leave=False)
    return lambda: bar.update(1)


@recorded
def cooling_schedule(aircraft: str | AircraftParameters, *, model: str = "point-mass", workers: int = 1,
                     physics: str = "best-estimate", progress: bool | Callable[[int], Callable[[], None]] | None = None,
                     adjusted: bool = True, grid: str | Path | dict | None = None,
                     wear: float = 0.0) -> ScheduleResult:
    """The brake cooling schedule made from the model (the layout of Boeing's QRH schedule): the
    reference energy of the RTO by mass, OAT, altitude and brakes-on speed, the adjusted energy of
    each event, the cooling times, the zones; the stops through the ``model`` ("point-mass" or
    "jsbsim"), on ``workers`` local Dask worker processes (1: in this process). ``progress``: True
    for a tqdm bar on stderr (the command line's), False or None for none, or a function of the
    stop count n that returns a function called once per stop. ``adjusted`` off
    leaves out the adjusted-energy table (its landings: most of the stops). ``grid``: the shipped
    grid (None), or it with some of its keys changed, a dict or a TOML file's path of them
    (``oat_c = [0, 20, 40]``, ``mass_points = 5``: :mod:`brake_model.apps.schedule_grid`; the
    summary's ``conditions.grid`` says what changed). ``wear``: the brakes' wear fraction the
    schedule is made for (0 new, as the manufacturer's tables; the stops, the cooling minutes, the
    no-special-procedure limit and the melt zone take that heat sink, the best-estimate caution
    zone stays the fully worn one's; ``conditions.wear`` records it). Summary:
    ``brake-model cooling-schedule --json``."""
    from brake_model.apps import flags
    from brake_model.apps.schedule import build_schedule

    def run() -> ScheduleResult:
        ac = inp.airplane(aircraft, physics)
        flags.check_workers(workers)
        bar = _stop_bar if progress is True else None if progress is None or progress is False else progress
        if bar is not None and not callable(bar):
            raise ParameterError("progress", Shown(progress), "-", "True, False, None or a function of the stop count "
                                 "that returns a function called once per stop")
        m = inp.choice("model", model, ("point-mass", "jsbsim"))
        spec = aircraft if isinstance(aircraft, str) else None
        if workers > 1 and spec is None:
            raise ParameterError("aircraft", "(a loaded parameter set)", "-", "an ID, ID:variant or a path",
                                 "the worker processes load the parameter set themselves")
        from brake_model.apps.schedule_grid import grid_from
        g = dataclasses.replace(grid_from(grid), wear=inp.si("wear", wear))
        sched = build_schedule(ac, m, grid=g, progress=bar, workers=workers, aircraft=spec,
                               adjusted=inp.switch("adjusted", adjusted))
        worn = f", brakes {100 * g.wear:.3g} % worn" if g.wear else ", new brakes"
        return ScheduleResult("cooling-schedule", sched, f"{ac.display_name} ({m} model, {ac.physics.name} physics{worn})")
    return tracked(run)
