"""Figure 8 of Daidzic (2017): temperature and speed histories of the B737-400 with worn brakes
(wear 1.0) for 150/160/170 kt and 65/68 t, from the analytic, dynamic and JSBSim models
(see _histories.py for the conditions)."""
from __future__ import annotations

from pathlib import Path

import pandas as pd

from brake_model.validate import load_script

TITLE = "Figure 8: temperature and speed histories, worn brakes (three models)"
WEAR = 1.0
H = load_script("_histories")


def data(ctx) -> pd.DataFrame:
    return H.histories(ctx, WEAR)


def draw(df: pd.DataFrame, path, ctx=None) -> Path:
    H.draw(df, path, TITLE)
    return Path(path)


def notes(df: pd.DataFrame, ctx) -> str:
    p = H.peaks(df)
    lines = ["Peak temperature [C] and stop time [s] by model:"]
    for r in p.itertuples():
        lines.append(f"- {r.model}, {r.mass_t:.0f} t, {r.speed_kt:.0f} kt: {r.peak_temp_c:.1f} C, {r.stop_time_s:.2f} s")
    return "\n".join(lines)
