"""Parameter sweeps on Dask: :func:`sweep` runs a config's cases (locally or on a cluster) into a
parquet dataset and returns its summary; ``SweepResult.dataset()`` reads the rows back."""
from __future__ import annotations

from pathlib import Path
from typing import Any

from brake_model.api._common import recorded
from brake_model.api.results import Result
from brake_model.errors import ParameterError, Shown


class SweepResult(Result):
    """A sweep's run: ``summary`` (the folder, the cases, how many ran and failed, the rate) and
    :meth:`dataset`, the rows of every case (pandas, sorted by case_id, units in ``attrs``)."""

    def dataset(self) -> Any:
        from brake_model.api.results import with_units
        from brake_model.apps.sweep import read_dataset
        return with_units(read_dataset(Path(self.summary["out"])),
                          **{k: self.summary.get(k) for k in ("aircraft", "physics", "model", "brake_model_version")})


def _not_in_a_worker_import() -> None:
    """Stop a worker process that is importing the script which calls :func:`sweep` at its top
    level: Dask starts its local workers by spawning Python anew, which imports the script again
    (as ``__mp_main__``) and would run the sweep once more in every worker. The worker exits with
    one line saying how to guard the call; the sweep itself then says its workers did not start."""
    import sys
    frame = sys._getframe(1)
    while frame is not None:
        if frame.f_code.co_name == "<module>" and frame.f_globals.get("__name__") == "__mp_main__":
            raise SystemExit("brake-model: bm.sweep() runs at the top level of the script each worker process "
                             "imports: put the call under  if __name__ == \"__main__\":")
        frame = frame.f_back


@recorded
def sweep(config: str | Path | dict, *, out: str | Path | None = None, workers: int | None = None,
          scheduler: str | None = None, limit: int | None = None, retry_failed: bool = False,
          max_cases: int | None = None, allow_many_workers: bool = False, dashboard: str | None = None,
          progress: bool = False, repair: bool = False, tls_ca_file: str | None = None, tls_cert: str | None = None,
          tls_key: str | None = None) -> SweepResult:
    """Run the cases of the sweep ``config`` (a TOML file: its model, aircraft, physics set, grid,
    random ranges and outputs; or a dict of the same tables, ``{"sweep": {...}, "grid": {...}}``,
    whose grid axes may be tuples, ranges, numpy arrays or pandas Series, named ``config`` by default) that the dataset ``out`` (default out/sweeps/NAME) does not hold
    yet, on ``workers`` local worker processes (default 2: a sweep is parallel by nature) or on the
    Dask cluster at ``scheduler``; a rerun resumes. ``repair`` sets aside the parts that cannot be
    read (their cases run again) and writes a damaged _sweep.json anew. A ``tls://`` scheduler
    takes Dask's mutual TLS: ``tls_ca_file``, ``tls_cert`` and ``tls_key`` (PEM files; or Dask's
    distributed.comm.tls config). Summary: the keys of ``brake-model sweep --json``."""
    _not_in_a_worker_import()
    from brake_model.apps import flags
    from brake_model.apps.sweep import run_sweep
    from brake_model.apps.sweep_config import load_config
    from brake_model.apps.sweep_cluster import check_scheduler, security
    if max_cases is not None and not 1 <= max_cases <= 20_000_000:
        raise ParameterError("max_cases", max_cases, "-", "[1, 20000000]")
    if not isinstance(config, (str, Path, dict)):
        raise ParameterError("config", Shown(config, f"(a {type(config).__name__})"), "-",
                             "a .toml file's path or a dict of its tables")
    cfg = load_config(config if isinstance(config, dict) else Path(config), max_cases=max_cases)
    flags.check_workers(workers, allow_many_workers, many_flag=True)
    if workers is not None and scheduler is not None:
        raise ParameterError("workers", workers, "-", "not given with scheduler", "a cluster has its own workers")
    if limit is not None and limit < 0:
        raise ParameterError("limit", limit, "-", ">= 0")
    if scheduler is not None:
        check_scheduler(scheduler)
    if dashboard is not None and scheduler is not None:
        raise ParameterError("dashboard", dashboard, "-", "a local cluster", "a remote cluster serves its own")
    sec = security(scheduler, tls_ca_file, tls_cert, tls_key)
    folder = Path(out) if out is not None else Path("out") / "sweeps" / cfg.name     # (run_sweep creates it)
    run = run_sweep(cfg, folder, workers=workers or 2, scheduler=scheduler, limit=limit, progress=progress,
                    dashboard=dashboard, retry_failed=retry_failed, repair=repair, security=sec)
    summary = {"out": str(run.out), "aircraft": cfg.aircraft, "physics": cfg.physics, "model": cfg.model,
               "cases": run.total, "skipped": 0 if cfg.skipped is None else len(cfg.skipped),
               "skipped_reasons": {} if cfg.skipped is None else _by_rule(cfg.skipped["reason"]),
               "already_done": run.already, "ran": run.ran, "failed": run.failed,
               "wall_time_s": run.wall_s, "cases_per_s": run.ran / run.wall_s if run.wall_s > 0 else None}
    return SweepResult("sweep", summary, f"Sweep {cfg.name} ({cfg.model}, {cfg.aircraft}, {cfg.physics} physics)")


def _by_rule(reasons: Any) -> dict[str, int]:
    """How many skipped cases break each rule (a case that breaks two counts under both)."""
    return {k: int(n) for k, n in reasons.str.split("; ").explode().value_counts().items()}
