"""Figure 7 of Daidzic (2017): temperature and speed histories of the B737-400 with new brakes
(wear 0.0) for 150/160/170 kt and 65/68 t, from the analytic, dynamic and JSBSim models
(see _histories.py for the conditions)."""
from __future__ import annotations

from pathlib import Path

import pandas as pd

from brake_model.validate import load_script

TITLE = "Figure 7: temperature and speed histories, new brakes (three models)"
WEAR = 0.0
H = load_script("_histories")


def data(ctx) -> pd.DataFrame:
    return H.histories(ctx, WEAR)


def draw(df: pd.DataFrame, path, ctx=None) -> Path:
    H.draw(df, path, TITLE)
    return Path(path)


def notes(df: pd.DataFrame, ctx) -> str:
    return H.notes(df)
