"""Parameter sweeps: ``brake-model sweep CONFIG.toml [--workers N | --scheduler tcp://HOST:PORT]``.

A TOML config names the model, a grid and/or random ranges of the inputs, a seed and the outputs.
Cases run as Dask tasks: on a local cluster of worker processes by default (loopback, no dashboard)
or on an existing cluster given its scheduler address. Results stream to a parquet dataset (a folder
of part files, one row per case: ``case_id``, every input, every output, ``status``, ``error``).
Only the client writes, each part atomically (temporary file, then rename), so a killed worker's
cases are rerun by Dask and still recorded exactly once. Re-running the same config resumes: cases
already in the dataset are not run again. A config that differs from the dataset's is refused.

A config is input like a flag: every value goes through the command line's vocabulary before any
case runs (the numbers' ranges, the text inputs' words, the airplane's own ranges, V_EF <= V1),
the case count follows from the axes' lengths before any case is built, and ``sweep.name`` is a
name, never a path. A folder that cannot be written (a full disk) ends the run in one line that
says how many cases it keeps; every file is written whole or not at all (temporary file, flushed,
renamed), so a rerun resumes, and ``repair`` sets a damaged part aside. A ``tls://`` scheduler
takes Dask's mutual TLS (:func:`brake_model.apps.sweep_cluster.security`); a local cluster's dashboard is on loopback.

The config's format and its checks: :mod:`brake_model.apps.sweep_config`.
"""
from __future__ import annotations

import json
import math
import os
import time
import uuid
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

import numpy as np
import pandas as pd

from brake_model.apps.flags import unit_of
from brake_model.apps.sweep_cases import run_cases
from brake_model.apps.sweep_cluster import _connect
from brake_model.apps.sweep_config import INPUTS, SweepConfig
from brake_model.errors import BrakeModelError, DataFileError

#: the client writes a part file every flush_every rows or FLUSH_SECONDS (few files; a killed sweep
#: reruns at most that many cases)
FLUSH_SECONDS = 5.0
MAX_BATCH = 16          #: most cases in one Dask task
#: the JSBSim RTOs of one takeoff roll share it: most (and fewest, where the roll has as many) cases
#: in one task
SHARED_BATCH, MIN_SHARED_BATCH = 64, 8


# ----------------------------------------------------------------------------- the dataset
#: outputs that are text or whole numbers (every other output is a float64 column)
TEXT_OUTPUTS = {"limited_by"}
INTEGER_OUTPUTS = {"iterations", "steps"}
BOOLEAN_OUTPUTS = {"within_available_energy"}


def dataset_schema(cfg: SweepConfig) -> Any:
    """The one schema of every part of a dataset: ``case_id``, the inputs, the outputs, ``status``,
    ``error``, ``wall_time_s``; each field's unit in its metadata (``unit``), and all units as JSON
    in the schema's metadata (``brake_model.units``), so that any parquet reader gets types and
    units right even for a part whose outputs are all empty."""
    import pyarrow as pa

    from brake_model._version import __version__
    fields: list[tuple[str, Any, str]] = [("case_id", pa.int64(), "-")]
    for name, (unit, _lo, _hi, _d) in INPUTS[cfg.model].items():
        fields.append((name, pa.string() if unit == "text" else pa.float64(), "-" if unit == "text" else unit))
    for o in cfg.outputs:
        kind = (pa.string() if o in TEXT_OUTPUTS else pa.int64() if o in INTEGER_OUTPUTS
                else pa.bool_() if o in BOOLEAN_OUTPUTS else pa.float64())
        fields.append((o, kind, unit_of(o)))
    fields += [("status", pa.string(), "-"), ("error", pa.string(), "-"), ("wall_time_s", pa.float64(), "s")]
    units = {n: u for n, _, u in fields}
    meta = {"brake_model.units": json.dumps(units), "brake_model.model": cfg.model,
            "brake_model.aircraft": cfg.aircraft, "brake_model.digest": cfg.digest, "brake_model.physics": cfg.physics,
            "brake_model.brake_model_version": __version__}
    return pa.schema([pa.field(n, t, metadata={"unit": u}) for n, t, u in fields], metadata=meta)


def read_dataset(out: Path | str) -> pd.DataFrame:
    """All rows of a sweep dataset folder, one per case, in case order (a case found twice, in a
    dataset put together by hand, counts once: its first successful row, else its first)."""
    import pyarrow as pa
    import pyarrow.parquet as pq
    out = Path(out)
    parts = sorted(out.glob("part-*.parquet"))
    if not parts:
        return pd.DataFrame()
    tables = []
    for p in parts:
        try:
            tables.append(pq.read_table(p))
        except (pa.ArrowException, OSError) as exc:
            raise DataFileError(f"{p}: not a readable parquet part ({str(exc)[:120]}); brake-model sweep --repair "
                                f"sets it aside and runs its cases again") from None
    try:
        df = pa.concat_tables(tables, promote_options="permissive").to_pandas()
    except pa.ArrowException as exc:
        raise DataFileError(f"{out}: parts that do not fit one schema ({str(exc)[:120]})") from None
    if "case_id" not in df.columns or not pd.api.types.is_integer_dtype(df["case_id"]):
        raise DataFileError(f"{out}: the parts have no integer case_id column")
    if df["case_id"].duplicated().any():
        ok_first = df.assign(_ok=df.get("status", "ok") != "ok").sort_values(["case_id", "_ok"], kind="stable")
        df = ok_first.drop_duplicates("case_id").drop(columns="_ok").sort_index()
    return df.sort_values("case_id", kind="stable").reset_index(drop=True)


def _write_part(out: Path, rows: list[dict[str, Any]], schema: Any) -> None:
    if not rows:
        return
    import pyarrow as pa
    import pyarrow.parquet as pq
    rows = sorted(rows, key=lambda r: r["case_id"])      # a part in case order (the parts: as cases finish)
    table = pa.Table.from_pylist([_clean(r) for r in rows], schema=schema)
    name = f"part-{time.time_ns():020d}-{uuid.uuid4().hex[:8]}.parquet"
    _atomic_write(out / name, lambda tmp: pq.write_table(table, tmp))


def _atomic_write(path: Path, write: Callable[[Path], Any]) -> None:
    """Write ``path`` whole or not at all: into a temporary file beside it, flushed to the disk,
    then renamed over it (a reader, a crash or a full disk never leaves half a file; the folder is
    flushed too, so that the rename survives a power cut). A failed write leaves no temporary file."""
    tmp = path.parent / f".{path.name}.{uuid.uuid4().hex[:8]}.tmp"
    try:
        write(tmp)
        fd = os.open(tmp, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    try:
        fd = os.open(path.parent, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
    except OSError:         # a file system that cannot flush a folder (some network mounts)
        pass


def _clean(row: dict[str, Any]) -> dict[str, Any]:
    """Plain Python values for pyarrow: NaN inputs (an unset input) as null, numpy scalars unboxed."""
    out = {}
    for k, v in row.items():
        if isinstance(v, np.generic):
            v = v.item()
        if isinstance(v, float) and v != v:
            v = None
        out[k] = v
    return out


@dataclass
class SweepRun:
    out: Path
    total: int
    already: int
    ran: int
    failed: int
    wall_s: float


class SweepInterrupted(BrakeModelError):
    """The sweep was stopped (Ctrl-C); what was recorded is kept and a rerun resumes."""


#: the dataset's lock file: a name of this tool's own (a folder's other files are never opened)
LOCK_FILE = "_sweep.lock"


def _lock(out: Path) -> Any:
    """Hold the dataset's lock for this run: a second sweep on the same folder is refused while the
    first runs (an flock, released by the system when the holder ends, even killed). The lock is
    this tool's own file, never followed through a link."""
    import fcntl
    fd = os.open(out / LOCK_FILE, os.O_RDWR | os.O_CREAT | getattr(os, "O_NOFOLLOW", 0), 0o644)
    fh = os.fdopen(fd, "r+")
    try:
        fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        holder = fh.read(200).strip() or "another process"
        fh.close()
        raise BrakeModelError(f"{out} is being written by {holder}; wait for it, or choose another --out") from None
    try:
        fh.truncate()
        fh.write(f"process {os.getpid()} on {os.uname().nodename} since {time.strftime('%Y-%m-%d %H:%M:%S')}")
        fh.flush()
    except OSError:         # a full disk: the lock holds all the same, without its note of the holder
        pass
    return fh


def _check_meta(out: Path, cfg: SweepConfig) -> None:
    meta = out / "_sweep.json"
    if meta.exists():
        try:
            m = json.loads(meta.read_text())
            digest = m.get("digest") if isinstance(m, dict) else None
        except (ValueError, OSError):
            raise DataFileError(f"{meta}: damaged (not the JSON this tool writes); run again with --repair (it "
                                f"keeps every readable part and writes it anew)") from None
        if digest != cfg.digest:
            raise BrakeModelError(f"{out} holds the results of another sweep config (digest {digest}, "
                                  f"this one {cfg.digest}{_difference(m.get('config'), cfg.config)}); choose another "
                                  "--out")
        from brake_model._version import __version__
        made_by = m.get("brake_model_version")
        if made_by != __version__:      # its rows and this version's would differ: one dataset, one version
            raise BrakeModelError(f"{out} holds results of brake-model {made_by or 'before 0.3.0'}, this is "
                                  f"{__version__}: a resume would mix the two versions' rows; choose another --out")
    else:
        _write_meta(out, cfg)


def _difference(there: Any, here: Any, at: str = "") -> str:
    """The first key in which the dataset's config (``there``, its _sweep.json's) and this one
    differ, in words ("": the dataset keeps no config, a dataset from before 0.7.0)."""
    if not isinstance(there, dict) or not isinstance(here, dict):
        return ""
    for key in sorted(set(there) | set(here)):
        a, b = there.get(key, "(not given)"), here.get(key, "(not given)")
        if a != b:
            deeper = _difference(a, b, f"{at}{key}.") if isinstance(a, dict) and isinstance(b, dict) else ""
            return deeper or f": {at}{key} is {json.dumps(a)[:80]} there, {json.dumps(b)[:80]} here"
    return ""


def _write_meta(out: Path, cfg: SweepConfig) -> None:
    from brake_model._version import __version__
    text = json.dumps({"digest": cfg.digest, "model": cfg.model, "aircraft": cfg.aircraft, "physics": cfg.physics,
                       "cases": len(cfg.cases), "skipped": 0 if cfg.skipped is None else len(cfg.skipped),
                       "name": cfg.name, "brake_model_version": __version__, "config": cfg.config})
    _atomic_write(out / "_sweep.json", lambda tmp: tmp.write_text(text))


def _todo(cfg: SweepConfig, out: Path, retry_failed: bool, limit: int | None) -> tuple[list[int], int]:
    """The cases still to run and how many the dataset holds; with ``retry_failed`` a case whose
    recorded run failed is run again (its new row supersedes the old)."""
    done = read_dataset(out)
    if len(done) and retry_failed:
        done = done[done["status"] == "ok"]
    done_ids = set(done["case_id"].astype(int)) if len(done) else set()
    todo = [i for i in cfg.cases.index if i not in done_ids]
    return (todo if limit is None else todo[:limit]), len(done_ids)


def run_sweep(cfg: SweepConfig, out: Path, workers: int = 2, scheduler: str | None = None, limit: int | None = None,
              progress: bool = True, flush_every: int = 200, on_result: Callable[[int, Any], None] | None = None,
              dashboard: str | None = None, retry_failed: bool = False, repair: bool = False,
              security: Any = None) -> SweepRun:
    """Run the cases of ``cfg`` that ``out`` does not hold yet, on Dask; stream the rows to ``out``.

    ``on_result(n_done, client)`` is called after each recorded case (monitoring, tests). Raises
    SweepInterrupted on Ctrl-C after writing every row received, and a one-line BrakeModelError
    when the folder cannot be written (a full disk: the rows written are kept, a rerun resumes).
    ``repair`` first sets aside the parts that cannot be read and writes a damaged _sweep.json
    anew (:func:`repair_dataset`); ``security`` is a ``distributed.Security``
    (:func:`brake_model.apps.sweep_cluster.security`)."""
    try:
        out.mkdir(parents=True, exist_ok=True)
        lock = _lock(out)
    except OSError as exc:
        raise _write_error(out, exc, None) from None
    try:
        if repair:
            repair_dataset(out, cfg)
        try:
            _check_meta(out, cfg)
        except OSError as exc:
            raise _write_error(out, exc, None) from None
        todo, already = _todo(cfg, out, retry_failed, limit)
        t0 = time.perf_counter()
        ran = failed = 0
        if todo:
            client, cluster = _connect(scheduler, workers, dashboard, security)
            try:
                ran, failed = _run(cfg, out, todo, client, progress, flush_every, on_result, already)
            finally:
                client.close()
                if cluster is not None:
                    cluster.close()
        return SweepRun(out, len(cfg.cases), already, ran, failed, time.perf_counter() - t0)
    finally:
        lock.close()


def _write_error(out: Path, exc: OSError, kept: int | None, unwritten: int = 0) -> BrakeModelError:
    """One line for a folder that cannot be written: which folder and why, how many cases it keeps,
    and that a rerun resumes (after space is freed)."""
    import errno
    full = exc.errno in (errno.ENOSPC, errno.EDQUOT) or "No space left" in str(exc)
    why = "no space left on its device" if full else (exc.strerror or type(exc).__name__)
    state = "" if kept is None else f"; {kept:,} cases are kept in the dataset"
    state += f", {unwritten:,} received cases were not written (they run again)" if unwritten else ""
    todo = "free space, then run the same command again to resume" if full else \
        "fix it, then run the same command again to resume"
    return BrakeModelError(f"cannot write to {out} ({why}){state}: {todo}")


def repair_dataset(out: Path, cfg: SweepConfig) -> dict[str, Any]:
    """Make a damaged dataset resumable (``brake-model sweep --repair``): every part that is not a
    readable parquet file (truncated, damaged) is set aside as PART.damaged (kept, no reader takes
    it), the temporary files of an interrupted write are removed, and a damaged or empty
    _sweep.json is written anew when the readable parts are this config's (their schema's digest).
    Every other part is kept; the next run runs only the cases the set-aside parts held."""
    import pyarrow as pa
    import pyarrow.parquet as pq
    aside, digests = [], set()
    for p in sorted(out.glob("part-*.parquet")):
        try:
            meta = pq.read_table(p).schema.metadata or {}       # the whole file: a truncated one fails
            digests.add(meta.get(b"brake_model.digest", b"").decode())
        except (pa.ArrowException, OSError, ValueError):
            os.replace(p, p.with_name(p.name + ".damaged"))
            aside.append(p.name)
    for tmp in out.glob(".*.tmp"):
        tmp.unlink(missing_ok=True)
    rewritten = False
    try:
        json.loads((out / "_sweep.json").read_text())
    except FileNotFoundError:
        pass
    except (ValueError, OSError):
        others = digests - {cfg.digest}
        if others:
            raise DataFileError(f"{out / '_sweep.json'}: damaged, and the parts hold the results of another "
                                f"config (digest {sorted(others)[0]}): choose another --out") from None
        try:
            _write_meta(out, cfg)
        except OSError as exc:
            raise _write_error(out, exc, None) from None
        rewritten = True
    return {"set_aside": aside, "meta_rewritten": rewritten}


def _batches(model: str, todo: list[int], inputs: dict[int, dict[str, Any]], n_workers: int) -> list[list[int]]:
    """The Dask tasks' cases: batches of about 1/40 of a worker's share (few tasks for the
    scheduler, short tails); for the JSBSim RTOs, the cases of one takeoff roll together (they
    share it: :func:`brake_model.apps.sweep_cases.run_shared_jsbsim`), ordered by their first
    action and cut into about two batches per worker, of SHARED_BATCH at most."""
    if model != "jsbsim":
        size = max(1, min(MAX_BATCH, len(todo) // (40 * n_workers)))
        return [todo[k:k + size] for k in range(0, len(todo), size)]
    from brake_model.apps.sweep_cases import roll_key
    groups: dict[tuple, list[int]] = {}
    for i in todo:
        groups.setdefault(roll_key(inputs[i]), []).append(i)
    size = max(MIN_SHARED_BATCH, min(SHARED_BATCH, math.ceil(len(todo) / (2 * n_workers))))
    out: list[list[int]] = []
    for members in groups.values():
        members.sort(key=lambda i: min(inputs[i]["v1_kcas"], inputs[i]["vef_kcas"])
                     if inputs[i]["vef_kcas"] == inputs[i]["vef_kcas"] else inputs[i]["v1_kcas"])
        parts = math.ceil(len(members) / size)
        cut = math.ceil(len(members) / parts)       # even batches: the last not a runt
        out.extend(members[k:k + cut] for k in range(0, len(members), cut))
    return out


def _run(cfg: SweepConfig, out: Path, todo: list[int], client: Any, progress: bool, flush_every: int,
         on_result: Callable[[int, Any], None] | None, already: int = 0) -> tuple[int, int]:
    """Submit the cases in batches and write the rows as they come; returns (ran, failed). A part
    that cannot be written (a full disk) ends the run in one line: the parts written are kept."""
    from dask.distributed import as_completed
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=len(todo), unit="case", desc=cfg.name)
    n_workers = max(len(client.nthreads()), 1)
    inputs = cfg.cases.to_dict(orient="index")     # once: a row lookup per case costs 50 us
    batches = _batches(cfg.model, todo, inputs, n_workers)
    futures = [client.submit(run_cases, cfg.model, (cfg.aircraft, cfg.physics), [(int(i), inputs[i]) for i in b],
                             cfg.outputs,
                             key=f"cases-{cfg.digest}-{b[0]}-{b[-1]}", pure=False, retries=3) for b in batches]
    # the batches not received yet; a received one is released at once, so that its worker frees
    # its rows and the scheduler forgets its task (held to the end, they grew with the sweep)
    pending = {f.key: f for f in futures}
    buffer: list[dict[str, Any]] = []
    schema = dataset_schema(cfg)
    seen: set[int] = set()
    ran = failed = 0
    written = [already]

    def flush(rows: list[dict[str, Any]]) -> None:
        try:
            _write_part(out, rows, schema)
        except OSError as exc:
            client.cancel(list(pending.values()), force=True)      # nothing left to hand back
            raise _write_error(out, exc, written[0], len(rows)) from None
        written[0] += len(rows)
    last = time.perf_counter()
    try:
        for fut, results in as_completed(futures, with_results=True):
            pending.pop(fut.key, None)
            fut.release()
            for i, res in results:
                if i in seen:      # a retried batch (its worker died) returns rows already kept
                    continue
                seen.add(i)
                buffer.append({"case_id": int(i), **inputs[i], **res})
                ran += 1
                failed += res["status"] != "ok"
                if bar is not None:
                    bar.update(1)
                if on_result is not None:
                    on_result(ran, client)
            if len(buffer) >= flush_every or time.perf_counter() - last > FLUSH_SECONDS:
                flush(buffer)
                buffer, last = [], time.perf_counter()
    except KeyboardInterrupt:
        flush(buffer)
        raise SweepInterrupted(f"interrupted: {ran} cases of this run recorded in {out}; run the same command "
                               f"again to resume") from None
    finally:
        if bar is not None:
            bar.close()
    flush(buffer)
    return ran, failed
