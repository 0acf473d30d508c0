"""Figure 4 of Daidzic (2017): V_MBE [KEAS] of the B737-400 (steel brakes) against takeoff weight
at three pressure altitudes with standard temperatures (sigma about 1.0, 0.9, 0.8), level dry
runway, no wind, Eq (18) with MBE = 1.97e8 ft-lbf and k = 1.005.

``data()`` returns the curves as a DataFrame (unit-suffixed columns); ``draw(df, path)`` writes
the figure. Run as a script to write ``fig04_vmbe.png`` into the current folder.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pandas as pd

from brake_model.analytic import vmbe_for
from brake_model.params import load_aircraft
from brake_model.units import FT, KT

ALTITUDES_FT = (0.0, 3600.0, 7500.0)


def data(aircraft: str = "B737-400", masses_kg: np.ndarray | None = None) -> pd.DataFrame:
    ac = load_aircraft(aircraft)
    masses = np.arange(40_000.0, 68_001.0, 1_000.0) if masses_kg is None else np.asarray(masses_kg, float)
    rows = []
    for alt in ALTITUDES_FT:
        for m in masses:
            case = vmbe_for(ac, float(m), pressure_altitude=alt * FT)
            rows.append({"pressure_altitude_ft": alt, "sigma": float(case.result.sigma), "mass_kg": m,
                         "weight_lbf": m * 9.80665 / 4.4482216152605, "vmbe_keas": float(case.result.eas) / KT,
                         "vmbe_kcas": case.cas / KT if case.cas is not None else np.nan})
    return pd.DataFrame(rows)


def draw(df: pd.DataFrame, path: str | Path) -> Path:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for alt, g in df.groupby("pressure_altitude_ft"):
        ax.plot(g["mass_kg"] / 1000, g["vmbe_keas"], lw=2,
                label=f"PA {alt:,.0f} ft (sigma {g['sigma'].iloc[0]:.2f})")
    ax.set_xlabel("takeoff mass [t]")
    ax.set_ylabel("V_MBE [KEAS]")
    ax.set_title("Figure 4: B737-400 V_MBE (Eq 18), ISA, level runway, no wind", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


if __name__ == "__main__":
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path("fig04_vmbe.png")
    print(draw(data(), out))
