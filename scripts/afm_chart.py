"""AFM-style V_MBE chart from a sweep: V_MBE against takeoff mass for each pressure altitude, from
the ``jsbsim-vmbe`` sweep (full dynamics) beside Eq (18), plus the brake-energy-limited weight trade.

    brake-model sweep scripts/sweeps/jsbsim_vmbe_chart.toml --out out/sweeps/jsbsim_vmbe
    python scripts/afm_chart.py out/sweeps/jsbsim_vmbe out/afm_chart.png
"""
from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from brake_model.analytic import vmbe_for, weight_trade_per_knot  # noqa: E402
from brake_model.params import load_aircraft  # noqa: E402
from brake_model.sweep import read_dataset  # noqa: E402
from brake_model.units import FT, KT  # noqa: E402


def main(results: Path, out: Path) -> None:
    df = read_dataset(results)
    df = df[(df.status == "ok") & df.vmbe_kcas.notna()]   # cases not brake-energy limited have no V_MBE
    ac = load_aircraft("B737-400")
    fig, ax = plt.subplots(figsize=(7.5, 5))
    for i, (alt, g) in enumerate(df.groupby("pressure_altitude_ft")):
        g = g.sort_values("mass_kg")
        ax.plot(g.mass_kg / 1000, g.vmbe_kcas, "o--", color=f"C{i}", label=f"full dynamics (JSBSim), PA {alt:,.0f} ft")
        ax.plot(g.mass_kg / 1000, [float(vmbe_for(ac, m, pressure_altitude=alt * FT).cas) / KT for m in g.mass_kg],
                "-", color=f"C{i}", label=f"Eq (18), PA {alt:,.0f} ft")
    trade = weight_trade_per_knot(ac, float(vmbe_for(ac, 68_000.0).result.eas))
    ax.set_title("B737-400 V_MBE: full dynamics against Eq (18)\n"
                 f"Eq (18) weight trade at 68 t, SL: {-trade:.0f} kg per kt of V1 above V_MBE (AFM: 300)", fontsize=9)
    ax.set_xlabel("takeoff mass [t]")
    ax.set_ylabel("V_MBE [KCAS]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(out)


if __name__ == "__main__":
    main(Path(sys.argv[1]), Path(sys.argv[2]) if len(sys.argv) > 2 else Path("afm_chart.png"))
