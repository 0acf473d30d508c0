"""The brake cooling schedule's files: its tables as DataFrames and CSV, its picture (PNG), an HTML
page with all of it, and its JSON (:func:`write_schedule`)."""
from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any


def _f(x: float | None) -> str:
    return "-" if x is None else f"{x:.1f}"


def schedule_tables(s: dict[str, Any]) -> dict[str, Any]:
    """The schedule's tables as pandas DataFrames (long form for the reference energy), each with
    ``attrs`` saying what made it (aircraft, physics set, model), for which brakes (wear) and the
    energy basis; the cooling
    table with the indicated peak and its BTMS reading (None without a display scale)."""
    import pandas as pd
    r = s["reference_energy"]
    rows = [{"mass_kg": m, "oat_c": o, "pressure_altitude_ft": a, "brakes_on_kias": v,
             "reference_energy_mftlb": r["energy_mftlb"][i][j][k][l]}
            for i, m in enumerate(r["mass_kg"]) for j, o in enumerate(r["oat_c"])
            for k, a in enumerate(r["pressure_altitude_ft"]) for l, v in enumerate(r["brakes_on_kias"])]
    adj = pd.DataFrame({"reference_energy_mftlb": s["adjusted_energy"]["reference_energy_mftlb"],
                        **{f"{k}_mftlb": v for k, v in s["adjusted_energy"]["energy_mftlb"].items()}})
    c = s["cooling"]
    cool = pd.DataFrame({"energy_mftlb": c["energy_mftlb"], **{k: v for k, v in c.items() if k.endswith("_min")},
                         **{k: c[k] for k in ("indicated_temp_when_cooled_c", "indicated_peak_c", "btms_peak")}})
    cool = cool.apply(pd.to_numeric)        # None (no wait, no display scale) as NaN: "-" in the page, empty in the CSV
    out = {"reference_energy": pd.DataFrame(rows), "adjusted_energy": adj, "cooling": cool}
    for df in out.values():
        df.attrs.update(aircraft=s["aircraft"], physics=s.get("physics", ""), model=s["model"],
                        wear=s.get("conditions", {}).get("wear", 0.0), energy_basis=s.get("energy_basis", ""))
    return out


#: what made a schedule and for which brakes, the leading columns of each of its CSV files (a file
#: copied alone still says it: a worn brakes' schedule is not taken for new brakes')
MADE_BY = ("aircraft", "physics", "model", "wear", "brake_model_version")


def write_schedule(s: dict[str, Any], out: Path, title: str) -> list[Path]:
    """CSV of each table (each row led by what made it: :data:`MADE_BY`), a PNG of the schedule,
    an HTML page with all of it; returns the paths."""
    from brake_model._version import __version__
    made = {"aircraft": s["aircraft"], "physics": s.get("physics", ""), "model": s["model"],
            "wear": s.get("conditions", {}).get("wear", 0.0),
            "brake_model_version": s.get("brake_model_version", __version__)}
    tables = schedule_tables(s)
    paths = []
    for name, df in tables.items():
        p = out / f"{name}.csv"
        df.assign(**made)[[*MADE_BY, *df.columns]].to_csv(p, index=False)
        paths.append(p)
    png = out / "cooling_schedule.png"
    schedule_figure(s, title).savefig(png, dpi=100)
    page = out / "cooling_schedule.html"
    page.write_text(_html(s, tables, title))
    (out / "cooling_schedule.json").write_text(json.dumps(s, allow_nan=False, default=float, indent=1))
    return paths + [png, page, out / "cooling_schedule.json"]


def schedule_figure(s: dict[str, Any], title: str) -> Any:
    """The schedule's picture: the reference energy against the brakes-on speed by mass (the grid's
    lowest airport, the OAT column nearest 20 C), the adjusted energies without and with reverse (one panel each,
    one line per braking), and the cooling times with the zones."""
    from matplotlib.figure import Figure

    from brake_model.apps.schedule import airport_words
    r, a, c = s["reference_energy"], s["adjusted_energy"], s["cooling"]
    fig = Figure(figsize=(15, 4.6))
    ax = fig.subplots(1, 4)
    j = min(range(len(r["oat_c"])), key=lambda k: abs(r["oat_c"][k] - 20.0))
    for i, m in enumerate(r["mass_kg"]):
        ax[0].plot(r["brakes_on_kias"], r["energy_mftlb"][i][j][0], marker=".", label=f"{m / 1000:g} t")
    ax[0].set(xlabel="brakes-on speed [KIAS]", ylabel="reference energy [million ft-lb per brake]",
              title=f"RTO reference energy, {airport_words(r['pressure_altitude_ft'][0])}, {r['oat_c'][j]:g} C")
    ax[0].legend(fontsize=7, title="mass", title_fontsize=7)
    for k, reverse in ((1, False), (2, True)):
        rows = {n.split("/", 1)[1]: row for n, row in a["energy_mftlb"].items() if n.startswith("reverse/") == reverse}
        for q, (name, row) in enumerate(rows.items()):
            pts = [(x, y) for x, y in zip(a["reference_energy_mftlb"], row) if y is not None]
            if pts:
                ax[k].plot(*zip(*pts), marker=".", color=f"C{q}", label=name)
        ax[k].set(xlabel="reference energy [million ft-lb per brake]", ylabel="event energy [million ft-lb per brake]",
                  title="adjusted energy, " + ("reverse thrust at the detent" if reverse else "no reverse thrust"))
        if rows:
            ax[k].legend(fontsize=7, title="braking", title_fontsize=7)
        else:
            ax[k].text(0.5, 0.5, "not computed in this run", ha="center", transform=ax[k].transAxes)
    nsp = s["no_special_procedure_max_mftlb"]
    for key in (k for k in c if k.endswith("_min")):
        pts = [(x, y) for x, y in zip(c["energy_mftlb"], c[key]) if y is not None]
        # no line across the no-special-procedure limit: below it no wait, above it the minutes
        cut = [i for i in range(1, len(pts)) if nsp is not None and pts[i - 1][0] <= nsp < pts[i][0]]
        for i in reversed(cut):
            pts.insert(i, (math.nan, math.nan))
        if pts:
            ax[3].plot(*zip(*pts), marker=".", label=key[:-4].replace("_", " "))
    lo, hi = s["caution_zone_mftlb"]
    if lo is not None and hi is not None:
        ax[3].axvspan(lo, hi, color="orange", alpha=0.2, label="caution: fuse plugs may melt")
    if s["fuse_plug_melt_from_mftlb"] is not None:
        ax[3].axvspan(s["fuse_plug_melt_from_mftlb"], max(c["energy_mftlb"]), color="red", alpha=0.2, label="fuse-plug melt")
    if s["no_special_procedure_max_mftlb"] is not None:
        ax[3].axvline(s["no_special_procedure_max_mftlb"], color="green", ls=":", label="no special procedure below")
    ax[3].set(xlabel="event energy [million ft-lb per brake]", ylabel="cooling time [min]", title="cooling")
    ax[3].legend(fontsize=7)
    for x in ax:
        x.grid(True, alpha=0.3)
    fig.suptitle(title)
    fig.tight_layout()
    return fig


def _qrh_layout(ref: Any) -> Any:
    """The reference energy laid out as the QRH's Table 1: a row per mass and OAT, a column per
    brakes-on speed and pressure altitude (the CSV keeps the long form)."""
    pv = ref.pivot_table(index=["mass_kg", "oat_c"], columns=["brakes_on_kias", "pressure_altitude_ft"],
                         values="reference_energy_mftlb", dropna=False)
    pv.columns = [f"{v:g} KIAS, {a:,.0f} ft" for v, a in pv.columns]
    return pv.reset_index()


def _html(s: dict[str, Any], tables: dict[str, Any], title: str) -> str:
    """cooling_schedule.html: the zones, the rules and the tables (a Jinja2 template, escaped)."""
    from brake_model.templates import render, table
    z, r = s["caution_zone_mftlb"], s["reference_energy"]
    tables = {**tables, "reference_energy": _qrh_layout(tables["reference_energy"])}
    return render("cooling_schedule.html.j2", title=title, model=s["model"], physics=s.get("physics", ""),
                  version=s.get("brake_model_version", ""), assumed=s.get("assumed_parameters") or [],
                  calibrated=s.get("calibrated_parameters") or [], conditions=s.get("conditions"),
                  criterion=s["criterion"], no_special_procedure_max_mftlb=_f(s["no_special_procedure_max_mftlb"]),
                  caution_from=_f(z[0]), caution_to=_f(z[1]), fuse_plug_melt_from_mftlb=_f(s["fuse_plug_melt_from_mftlb"]),
                  wind_rule=r["wind_rule"]["text"], taxi_per_mile=r["taxi_mftlb_per_mile"], taxi_profile=r["taxi_profile"],
                  tables=[{"title": n.replace("_", " "), "table": table(df, float_format="%.1f", na_rep="-")}
                          for n, df in tables.items()])
