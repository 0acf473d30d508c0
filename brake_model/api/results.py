"""What the public API returns: a :class:`Result` per computation, with ``summary`` (the command's
``--json`` object: SI unless a key names its unit, the physics set recorded), ``history`` and
``soak_history`` (pandas DataFrames, every column's unit in its name and in ``attrs["units"]``),
``plot()`` (a matplotlib Figure, drawn on demand, saved when given a path) and ``to_json()``."""
from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any, Callable

from brake_model.errors import SolverError


def with_units(df: Any, **attrs: Any) -> Any:
    """The DataFrame with every column's unit (the one its name ends in) in ``attrs["units"]``,
    and ``attrs`` (aircraft, physics, model) and the package's version (``brake_model_version``)
    beside it."""
    if df is None:
        return None
    from brake_model._version import __version__
    from brake_model.apps.flags import unit_of
    df.attrs["units"] = {c: unit_of(c) for c in df.columns}
    df.attrs.update(attrs)
    df.attrs.setdefault("brake_model_version", __version__)
    return df


def write_table(df: Any, path: str | Path) -> Path:
    """Write a DataFrame as CSV or parquet, chosen by the file suffix (an existing file is
    replaced); a parquet file carries every column's unit in its field metadata (``unit``) and the
    table's attrs (aircraft, physics, model, version) in its schema metadata (``brake_model.*``), a CSV file its
    units in the column names."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix == ".csv":
        df.to_csv(path, index=False)
    elif suffix == ".parquet":
        import pyarrow as pa
        import pyarrow.parquet as pq
        from brake_model.apps.flags import unit_of
        table = pa.Table.from_pandas(df, preserve_index=False)
        fields = [f.with_metadata({"unit": unit_of(f.name)}) for f in table.schema]
        meta = dict(table.schema.metadata or {})
        meta.update({f"brake_model.{k}".encode(): str(v).encode() for k, v in df.attrs.items() if k != "units"})
        pq.write_table(table.cast(pa.schema(fields, metadata=meta)), path)
    else:
        raise ValueError(f"{path}: a table is written as .csv or .parquet")
    return path


def _numbers(x: Any, key: str = "") -> list[tuple[str, float]]:
    if isinstance(x, float):
        return [(key, x)]
    if isinstance(x, dict):
        return [kv for k, v in x.items() for kv in _numbers(v, k)]
    if isinstance(x, (list, tuple)):
        return [kv for v in x for kv in _numbers(v, key)]
    return []


def finite_summary(summary: dict[str, Any]) -> dict[str, Any]:
    """The summary, or a SolverError naming its first non-finite number (no NaN or inf is ever a
    result: the inputs then lie outside what the model covers)."""
    bad = [k for k, v in _numbers(summary) if not math.isfinite(v)]
    if bad:
        raise SolverError(f"the computation gave a non-finite {bad[0]}; the inputs are outside what the model covers")
    return summary


class Result:
    """One computation's result.

    summary : dict -- the command's ``--json`` object (SI unless a key names its unit)
    history : DataFrame or None -- the time history (the unit in every column's name and in
        ``attrs["units"]``), when the computation was asked for it
    soak_history : DataFrame or None -- the heat soak after a stop, likewise
    title : str -- what the command prints above its table
    """

    def __init__(self, command: str, summary: dict[str, Any], title: str = "", history: Any = None,
                 soak_history: Any = None, plotter: Callable[..., Any] | None = None) -> None:
        self.command, self.summary, self.title = command, finite_summary(summary), title
        attrs = {k: summary.get(k) for k in ("aircraft", "physics", "model")}
        self.history, self.soak_history = with_units(history, **attrs), with_units(soak_history, **attrs)
        self._plotter = plotter

    def to_json(self) -> str:
        """The summary as one JSON object (the command's ``--json``)."""
        return json.dumps(self.summary, allow_nan=False, default=float)

    def write_history(self, path: str | Path) -> Path:
        """Write the history to FILE.csv or FILE.parquet (:func:`write_table`: units included)."""
        if self.history is None:
            raise ValueError(f"{self.command}: no history: compute with history=True")
        return write_table(self.history, path)

    def write_soak_history(self, path: str | Path) -> Path:
        """Write the heat soak after the stop to FILE.csv or FILE.parquet."""
        if self.soak_history is None:
            raise ValueError(f"{self.command}: no soak history: compute with soak_history=True")
        return write_table(self.soak_history, path)

    def plot(self, path: str | Path | None = None) -> Any:
        """The command's picture (a matplotlib Figure); saved to ``path`` (PNG) when given. Needs
        the history: compute with ``history=True``."""
        if self._plotter is None:
            raise ValueError(f"{self.command} has no picture")
        if self.history is None:
            raise ValueError(f"{self.command}: the picture needs the history: compute with history=True")
        fig = self._plotter(self)
        if path is not None:
            fig.savefig(path, dpi=110)
        return fig

    def __repr__(self) -> str:
        keys = ", ".join(list(self.summary)[:6])
        return f"<{type(self).__name__} {self.command}: {self.title or self.summary.get('aircraft')} ({keys}, ...)>"
