"""The Boeing 737-800 (steel brakes) in the best-estimate physics set against its published brake
cooling schedule: Table 1 (reference brake energy, 630 cells), Table 2 (the events' adjusted
energy), Table 3 (cooling minutes on the ground and gear down, the BTMS column, the zones). Each row
says whether the value was calibrated on it (one value per dataset, named) or is a prediction.
The JSBSim host runs the whole of Table 1 in the full run (the same engine laws, its own
aerodynamics and gear; about 25 s): against the table and against the point-mass model, cell by
cell; and the whole schedule once more through the host (its RTOs and landings, on two local Dask
workers, about 2.5 min): Table 2 against the point-mass model's, and the zones against the
published ones."""
from __future__ import annotations

import dataclasses
import os

import numpy as np
import pandas as pd

from brake_model.apps import published as pub
from brake_model.apps.schedule import build_schedule, event_name, taxi_energy
from brake_model.params import load_aircraft
from brake_model.scenarios import schedule_grid
from brake_model.solvers import heat_soak as hs
from brake_model.units import KT, MFTLB, MILE, ZERO_C

import _plot as P

TITLE = "Boeing 737-800 (steel brakes, best-estimate physics) against its published brake cooling schedule"
AIRCRAFT = "B737-800"
#: the reading's peak [min] after a 25 million ft-lb event: the middle of the 10-15 min Boeing gives
PEAK_MIN, PEAK_EVENT = 12.5, 25.0


def _grid(quick: bool):
    g = schedule_grid()
    t3 = pub.table3_steel()
    g = dataclasses.replace(g, cooling_energy=tuple(e * MFTLB for e in t3["energy_mftlb"]))
    if quick:
        return dataclasses.replace(g, oat=(g.oat[0], g.oat[-1]), pressure_altitude=(g.pressure_altitude[0],
                                   g.pressure_altitude[-1]), brakes_on_cas=g.brakes_on_cas[1::2], mass_points=2)
    return g


def _jsbsim_table1(ac, cells) -> list[float]:
    """The JSBSim host's RTO at the cells: the most loaded brake's energy [M ft-lb] (NaN where the
    host leaves the ground before the table's speed: a light airplane at its fastest speeds)."""
    from brake_model.apps.landing import Landing, run_jsbsim
    from brake_model.errors import LiftOffError
    out = []
    for m, o, v, a, _ in cells:
        try:
            out.append(run_jsbsim(ac, Landing(mass=m, touchdown_cas=v, braking="rto-max-manual", pressure_altitude=a,
                                              oat=o, soak=False))["brake_energy_worst_brake_mftlb"])
        except LiftOffError:
            out.append(float("nan"))
    return out


def _best_estimate(ctx):
    """The B737-800 in the best-estimate set, loaded once per validation run."""
    return ctx.cached(("be", AIRCRAFT), lambda: load_aircraft(AIRCRAFT, physics="best-estimate"))


def data(ctx) -> pd.DataFrame:
    ac = _best_estimate(ctx)
    cells = pub.table1_cells(7 if ctx.quick else 1)
    t1 = pub.reference_stops(ac, cells)
    sched = build_schedule(ac, grid=_grid(ctx.quick))
    share = float(np.median(t1["heat_share"]))
    peak = hs.soak(hs.network(ac), hs.stack_temp_after(ac, PEAK_EVENT * MFTLB * share, 288.15), 288.15,
                   [hs.ground_phase(4 * 3600.0, 288.15)], to_peak=True)
    jcells = [] if ctx.quick else cells
    jsched = None if ctx.quick else build_schedule(ac, model="jsbsim", grid=_grid(False), aircraft=AIRCRAFT,
                                                   workers=max(1, min(2, os.cpu_count() or 1)))
    return pd.DataFrame({"t1": [t1], "cells": [cells], "schedule": [sched], "jsbsim_schedule": [jsched],
                         "heat_share": [share],
                         "peak_min": [float(peak.time[int(np.argmax(peak.temps[hs.I]))]) / 60.0],
                         "jsbsim_cells": [jcells], "jsbsim_mftlb": [_jsbsim_table1(ac, jcells)],
                         "qrh": [_qrh_adjustments(ac)], "qrh_touchdown_kias": [qrh_touchdown_kias(ac)],
                         "light_landing": [light_landing_excess(ac, _grid(ctx.quick))],
                         "qrh_sensitivity": [_qrh_sensitivities(ac)],
                         "reverse_fit": [_reverse_fit(ac, ctx.quick)]})


def _reverse_fit(ac, quick: bool) -> tuple[float, float, float]:
    """The rms error (in tolerance units) of Table 2's reverse autobrake rows at the calibration's
    landings with the calibrated reverse and with the assumed one of the paper set (0.35); and the
    mean error at the same landings at the schedule's other altitudes and on its hottest day."""
    cells = pub.reverse_cells(ac)[::3] if quick else pub.reverse_cells(ac)
    assumed = load_aircraft(AIRCRAFT).engines.reverser_effectiveness
    fit = tuple(float(np.sqrt(np.mean(pub.table2_reverse_errors(a, cells) ** 2)))
                for a in (ac, ac.replace({"engines.reverser_effectiveness": assumed})))
    other = pub.reverse_cells(ac, elsewhere=True)
    return (*fit, float(np.mean(pub.table2_reverse_errors(ac, other[::7] if quick else other))))


def qrh_touchdown_kias(ac) -> float:
    """The QRH landing's touchdown [KIAS]: the middle of the normal touchdown band below the file's
    VREF30 at the landing distance table's reference mass (60 t: VREF30 142 KIAS, touchdown 139.5)."""
    from brake_model.apps.schedule import landing_speeds
    from brake_model.scenarios import schedule_grid
    from brake_model.units import KT
    speeds = landing_speeds(ac, schedule_grid(), pub.landing_distance_reverse()["conditions"]["reference_mass_kg"])[0]
    return float(np.mean(speeds)) / KT


def _published_reference(mass: float, cas: float) -> float:
    """The published Table 1 at sea level, 15 C [M ft-lb], linear in the mass and the brakes-on
    speed between its cells."""
    t1 = pub.schedule_737_800()["table1"]
    ax, values = t1["axes"], np.array(t1["values"])[:, t1["axes"]["oat_c"].index(15), :, 0]
    w, v = np.array(ax["weight_1000kg"]) * 1000.0, np.array(ax["brakes_on_speed_kias"]) * KT
    by_mass = [float(np.interp(cas, v, row)) for row in values]
    return float(np.interp(mass, w[::-1], by_mass[::-1]))


def light_landing_excess(ac, g) -> dict[str, float]:
    """What the published no-reverse max-manual row asks of the schedule's lightest landings (sea
    level, ISA, its normal touchdowns): that row's energy per brake at each landing's published
    reference energy over the landing's kinetic energy per brake at the touchdown (the wheels' spin
    in it), and the net forward force [share of the rated thrust of every engine] that would put
    that much into the brakes over the model's max-manual braking distance with no drag and no
    rolling resistance (the certification basis holds the tire's slip); and the model's own max-manual energy over the same kinetic energy:
    the means over the landings."""
    from brake_model.apps.landing import Landing, run_point_mass
    from brake_model.apps.schedule import landing_speeds, masses
    row, cols = pub.table2_rows()[(False, "max-manual")], pub.table2_columns()
    m, n = masses(ac, g)[0], ac.airplane.braked_wheels
    ratio, force, model = [], [], []
    for v in landing_speeds(ac, g, m)[0]:
        stop = run_point_mass(ac, Landing(mass=m, touchdown_cas=v, braking="max-manual", soak=False))
        energy = float(np.interp(_published_reference(m, v), cols, row)) * MFTLB * n
        ke = stop["kinetic_energy_at_brakes_on_j"]
        ratio.append(energy / ke)
        model.append(stop["brake_energy_worst_brake_j"] * n / ke)
        force.append((energy - ke) / stop["braking_distance_m"] / (ac.airplane.engines * ac.engines.max_thrust_per_engine))
    return {"mass_kg": m, "energy_over_kinetic": float(np.mean(ratio)), "thrust_share": float(np.mean(force)),
            "model_over_kinetic": float(np.mean(model))}


def _qrh_adjustments(ac) -> dict[str, float]:
    """The model's no-reverser adjustment of each QRH braking row [m]: the point-mass landing's
    braking distance without reverse less with it (60 t, flaps 30, sea level, ISA)."""
    from brake_model.apps.landing import Landing, run_point_mass
    from brake_model.units import KT
    d = pub.landing_distance_reverse()
    out = {}
    touchdown = qrh_touchdown_kias(ac) * KT
    for braking, row in d["rows"].items():
        dist = [run_point_mass(ac, Landing(mass=d["conditions"]["reference_mass_kg"], touchdown_cas=touchdown,
                                           braking=braking, reverse=rev, soak=False))["braking_distance_m"]
                for rev in (True, False)]
        out[braking] = dist[1] - dist[0]
    return out


#: the QRH's temperature and altitude adjustments: the landing at ISA + 10 C, and at 1,000 ft on the ISA day
QRH_SENSITIVITIES = (("per_10c_above_isa_m", "per 10 C above ISA", dict(oat=298.15)),
                     ("per_1000ft_m", "per 1,000 ft", dict(pressure_altitude=304.8)))


def _qrh_sensitivities(ac) -> dict[str, dict[str, float]]:
    """The model's temperature and altitude adjustments of each QRH braking row [m]: the point-mass
    landing's braking distance (with the detent reverse, as the table's reference) at ISA + 10 C
    and at 1,000 ft, less at sea level ISA (60 t, flaps 30, the same touchdown KIAS)."""
    from brake_model.apps.landing import Landing, run_point_mass
    from brake_model.units import KT
    d = pub.landing_distance_reverse()

    def dist(braking: str, **where) -> float:
        return run_point_mass(ac, Landing(mass=d["conditions"]["reference_mass_kg"], braking=braking, reverse=True,
                                          touchdown_cas=qrh_touchdown_kias(ac) * KT, soak=False,
                                          **where))["braking_distance_m"]
    out = {}
    for braking in d["rows"]:
        base = dist(braking)
        out[braking] = {key: dist(braking, **where) - base for key, _, where in QRH_SENSITIVITIES}
    return out


def _qrh_sensitivity_rows(df, ctx) -> list[dict]:
    """The landing's growth with the temperature and the altitude against the QRH's adjustments:
    the true airspeed at the same VREF, the reverse's lapse with the pressure, the drag (data the
    model was not fitted to)."""
    rows = []
    for braking, row in pub.landing_distance_reverse()["rows"].items():
        for key, label, _ in QRH_SENSITIVITIES:
            m, p = df.qrh_sensitivity.iloc[0][braking][key], row[key]
            rows.append(ctx.check(f"QRH landing distance, {braking}: the adjustment {label} (60 t, flaps 30)", m, "m",
                                  abs(m - p) <= max(0.25 * p, 10.0), "within 25 % (at least 10 m)", basis="predicted",
                                  reference=p, note="the model's distance from the touchdown; the published adjustment "
                                  "also holds the air distance's growth (about 2 %, 5-10 m)"))
    return rows


def _qrh_rows(df, ctx) -> list[dict]:
    """The reverse's effect on the landing distance: a check of the reverse calibration (fitted on
    Table 2) on data it was not fitted to, with the drag it acts beside."""
    rows = []
    for braking, row in pub.landing_distance_reverse()["rows"].items():
        m, p = df.qrh.iloc[0][braking], row["no_reverser_m"]
        rows.append(ctx.check(f"QRH landing distance, {braking}: the no-reverser adjustment (60 t, flaps 30)", m, "m",
                              abs(m - p) <= max(0.25 * p, 50.0), "within 25 % (at least 50 m)", basis="predicted",
                              reference=p if p else None,
                              note=f"published +{p:g} m (a QRH transcription, medium confidence); the touchdown at "
                              f"{df.qrh_touchdown_kias.iloc[0]:g} KIAS, the normal touchdown below VREF30",
                              known="drag and reverse alone exceed autobrake 1's and 2's targets only briefly in the "
                              "model; the published adjustments (autobrake 3: 0, autobrake 2: +65 m) put drag and "
                              "both reversers at 91-131 kN at the touchdown: with the calibrated reverse (about 19 kN "
                              "an engine) the host's landing drag (CD 0.12, flaps 30, spoilers out) is likely low"))
    return rows


def _at(values, energies, e):
    pts = [(x, y) for x, y in zip(energies, values) if y is not None]
    return float(np.interp(e, *zip(*pts)))


def _altitude_ratio(values, cells, mass: float) -> float:
    """The table's 10,000 ft value over its sea-level one at ``mass`` [kg], 100 KIAS and 0 C."""
    at = {(round(c[0]), round(c[1], 2), round(c[2] / KT), round(c[3])): v for c, v in zip(cells, values)}
    return at[(round(mass), 273.15, 100, 3048)] / at[(round(mass), 273.15, 100, 0)]


def _separable_row(df, ctx) -> dict:
    """The published Table 1 is one altitude-temperature factor for every mass (to 0.3 %, its
    rounding alone 0.12 %); the model's physics is not: the rundown's thrust work does not grow
    with the mass."""
    cells, t1 = df.cells.iloc[0], df.t1.iloc[0]
    published, model = (pub.separable_residual(t1[k], cells) for k in ("published_mftlb", "model_mftlb"))
    # the printed values' own rounding (half a unit of their one decimal, uniform): its rms in the logarithm
    rounding = float(np.sqrt(np.mean((0.05 / np.sqrt(3.0) / np.asarray(t1["published_mftlb"])) ** 2)))
    r = {(k, w): _altitude_ratio(t1[k], cells, w) for k in ("model_mftlb", "published_mftlb") for w in (40e3, 80e3)}
    e = np.asarray(t1["rel_error"])
    mean = {w: float(np.mean(e[[c[0] == w and c[3] > 3000 for c in cells]])) for w in (40e3, 80e3)}
    return ctx.check("Table 1: the rms of the error a mass-independent altitude-temperature factor cannot hold (the "
                     "log residual of the best fit G(mass, speed) x H(altitude, OAT, speed))", model, "-",
                     model <= 2.0 * max(published, rounding), f"<= 2x the published table's own ({100 * published:.2f} "
                     f"%; its rounding alone {100 * rounding:.2f} %)", basis="predicted", reference=published,
                     note=f"the published table is separable to {100 * published:.1f} % (its one decimal's rounding "
                     f"alone {100 * rounding:.2f} %): its altitude and temperature effect is the same at every mass",
                     known="physics is not separable: the thrust work of the reject (the rundown from takeoff thrust, "
                     "then idle) does not grow with the mass and lapses with the pressure and the temperature unlike "
                     "the kinetic energy, so the model's altitude effect grows with the mass (sea level to 10,000 ft "
                     f"at 100 KIAS and 0 C: x{r[('model_mftlb', 40e3)]:.2f} at 40 t, x{r[('model_mftlb', 80e3)]:.2f} "
                     f"at 80 t; the published x{r[('published_mftlb', 40e3)]:.2f} and "
                     f"x{r[('published_mftlb', 80e3)]:.2f}): the model's mass x altitude pattern (the 10,000 ft cells "
                     f"{100 * mean[80e3]:+.1f} % at 80 t, {100 * mean[40e3]:+.1f} % at 40 t). A table built with one "
                     "factor for every mass is likely Boeing's simplification (Table 2 is one curve for every "
                     "airport too), not physics the model lacks")


def _table1_rows(df, ctx) -> list[dict]:
    t1 = df.t1.iloc[0]
    e = np.abs(t1["rel_error"])
    n = len(e)
    rows = [ctx.check(f"Table 1: median |error| of the reference brake energy ({n} cells)", float(np.median(e)), "-",
                      float(np.median(e)) <= 0.03, "<= 3 %", basis="calibrated",
                      note=f"calibrated: engines.spool_down_time_s ({_best_estimate(ctx).engines.spool_down_time:g} s), fitted to these cells"),
            ctx.check(f"Table 1: worst |error| ({n} cells)", float(e.max()), "-", float(e.max()) <= 0.10, "<= 10 %",
                      basis="calibrated", note="the fit's worst cell")]
    if n == len(pub.table1_cells()):
        rows.append(_separable_row(df, ctx))        # the whole table only: the fit needs every cell
    j = np.array(df.jsbsim_mftlb.iloc[0])
    if len(j):
        p = np.array([c[4] for c in df.jsbsim_cells.iloc[0]])
        ej = np.abs(j / p - 1.0)
        ej = ej[np.isfinite(ej)]
        rows.append(ctx.check(f"Table 1 through the JSBSim host: median |error| ({len(ej)} cells)", float(np.median(ej)),
                              "-", float(np.median(ej)) <= 0.03, "<= 3 % (as the point-mass model's)", basis="predicted",
                              note="the host's aerodynamics and gear, the same engine laws; nothing fitted on it"))
        # the two models of one airplane against each other, cell by cell (the issue: within 5 %)
        pm = dict(zip(map(tuple, df.cells.iloc[0]), t1["model_mftlb"]))
        d = np.abs(j / np.array([pm[tuple(c)] for c in df.jsbsim_cells.iloc[0]]) - 1.0)
        d = d[np.isfinite(d)]
        rows.append(ctx.check(f"Table 1: the JSBSim host against the point-mass model, worst |difference| ({len(d)} "
                              "cells)", float(d.max()), "-", float(d.max()) <= 0.05, f"<= 5 % (median "
                              f"{100 * float(np.median(d)):.1f} %)", basis="predicted",
                              note="the host's own gear and aerodynamics against the point-mass model's, the "
                              "host's runway at the cell's pressure altitude and OAT"))
    return rows


def _light_words(df) -> str:
    """The published max-manual row at the lightest landings against their own energy, in words."""
    x = df.light_landing.iloc[0]
    return (f"the published max-manual row at the lightest landings ({x['mass_kg'] / 1000:.1f} t, its normal touchdowns) is "
            f"{x['energy_over_kinetic']:.2f} times their kinetic energy per brake, which a landing could put into "
            f"its brakes only with a net forward force of {100 * x['thrust_share']:.0f} % of the rated thrust through "
            "the stop and no drag or rolling resistance (the ground idle is 1-5 %: notes/research/"
            f"engine_rundown.md; the model's landings put {x['model_over_kinetic']:.2f} of it into the brakes): the "
            "published rows hold more than the energy of those landings, a margin or a basis Boeing does not state")


#: what the Table 2 rows that miss say, by the reverse and the way they miss (hypotheses, not fits)
_TABLE2_MISS = {
    (True, "above"): "above the published row, most at the low columns (slow landings): the published reverse rows "
                     "imply more reverse or drag credit at low speed than the detent reverse the model holds to 60 kt",
    (False, "below"): "below the published row at the low columns (light landings): {light}; there the drag carries most "
                      "of an autobrake-1 or -2 stop (about 0.85 m/s^2 of autobrake 1's 1.22 at 45 t and 120 kt, "
                      "flaps 30 with every spoiler panel out, the host's CD 0.135 on 124.6 m^2), and the published "
                      "landing takes more of the reference (the RTO's) energy than the model's; with the ground "
                      "spoilers alone (CD 0.120) these rows passed (0.85 and 0.99 of the tolerance); Boeing's "
                      "landing drag and assumptions are not published (notes/research/landing_drag.md)",
    (True, "below"): "below the published row at the high columns (fast, heavy landings), as the rows without "
                     "reverse: the published landing energies there come close to the reference, the model's lose "
                     "more to drag; Boeing's landing assumptions are not published",
}


#: Table 2's rows from the strongest braking to the weakest (the published rows fall in this order)
_STRENGTH = ("max-manual", "autobrake-max", "autobrake-3", "autobrake-2", "autobrake-1")


def _table2_order(adj: dict, ctx) -> dict:
    """The ordering the published rows have at every column: each weaker braking below the stronger
    one, and with reverse below without; the count of column pairs out of order (0 passes)."""
    rows, bad, pairs = adj["energy_mftlb"], 0, 0
    for rev in (False, True):
        for strong, weak in zip(_STRENGTH, _STRENGTH[1:]):
            for a, b in zip(rows[event_name(rev, strong)], rows[event_name(rev, weak)]):
                if a is not None and b is not None:
                    pairs += 1
                    bad += b > a
    for braking in _STRENGTH:
        for a, b in zip(rows[event_name(False, braking)], rows[event_name(True, braking)]):
            if a is not None and b is not None:
                pairs += 1
                bad += b > a
    return ctx.check(f"Table 2: column pairs out of the published order ({pairs} pairs: autobrake below max manual, "
                     "weaker below stronger, reverse below no reverse)", float(bad), "-", bad == 0, "0",
                     basis="predicted")


REVERSE_NOTE = "calibrated: engines.reverser_effectiveness"
#: why the calibrated reverse rows still miss: one value cannot fit a table of one curve
_REVERSE_LIMIT = ("the calibration's limit: fitted at sea level, ISA (96 % of those landings within the tolerance), "
                  "the row's high columns are the landings at altitude, most on the hot days, where the model's "
                  "reverse lapses with the pressure ratio and the published row, one curve for every airport, does "
                  "not (the guard rows: the fit, and its bias away from sea level)")


def _table2_rows(df, ctx) -> list[dict]:
    adj = df.schedule.iloc[0]["adjusted_energy"]
    cols = pub.table2_columns()
    rows = []
    for (rev, braking), published in pub.table2_rows().items():
        if braking == "rto-max-manual":
            continue                # the reference row: the identity by definition
        model = adj["energy_mftlb"][event_name(rev, braking)]
        # the tolerance: 10 % or 1.5 million ft-lb, the larger; the row's worst column in its units
        err = [(c, m - p, (m - p) / max(0.1 * p, 1.5)) for c, m, p in zip(cols, model, published) if m is not None]
        col, diff, worst = max(err, key=lambda ce: abs(ce[2]))
        reason = _TABLE2_MISS.get((rev, "above" if worst > 0 else "below"), "").format(light=_light_words(df))
        calibrated = rev and braking != "max-manual"
        rows.append(ctx.check(f"Table 2: {'reverse' if rev else 'no reverse'}, {braking}: worst column (at {col:g}) in "
                              "units of its tolerance", abs(worst), "-", abs(worst) <= 1.0,
                              f"<= 1 (within 10 % or 1.5 Mft-lb, the larger; the worst misses by {diff:+.1f} Mft-lb)",
                              basis="calibrated" if calibrated else "predicted",
                              note=REVERSE_NOTE if calibrated else "",
                              known=_REVERSE_LIMIT if calibrated else reason))
    rows.append(_table2_order(adj, ctx))
    fit, assumed, elsewhere = df.reverse_fit.iloc[0]
    rows.append(ctx.check("Table 2, reverse autobrake rows: rms error at the calibration's landings, in tolerance "
                          "units (the calibrated reverse against the assumed 0.35)", fit, "-", fit < assumed,
                          "below the assumed reverse's (a calibration that no longer helps fails here)",
                          basis="calibrated", reference=assumed, note=REVERSE_NOTE))
    rows.append(ctx.check("Table 2, reverse autobrake rows: mean error at the same landings at 5,000 and 10,000 ft "
                          "and on the hottest day, in tolerance units", elsewhere, "-", abs(elsewhere) <= 0.5,
                          "|mean| <= 0.5 (as at the calibration's landings: no bias with the airport)",
                          basis="predicted", note=REVERSE_NOTE + " (fitted at sea level, ISA)",
                          known="the bias grows with the altitude: the model's reverse lapses with the pressure "
                          "ratio (the QRH's altitude adjustments show as much: autobrake 1's distance, where the "
                          "reverse counts, grows 3.1 % per 1,000 ft, autobrake 3's 2.5 %), so its landings at 5,000 "
                          "and 10,000 ft take more brake energy (+0.35 and +0.83 tolerances on the ISA day, +0.57 and "
                          "+1.03 on the hottest; +0.17 on the hottest day at sea level: the detent holds its thrust "
                          "above the flat rating's corner, and heat at altitude still adds about 0.2); the published "
                          "rows are one curve for every airport: one value fits them at sea level (96 % of those "
                          "cells within the tolerance)"))
    return rows


def _table3_rows(df, ctx) -> list[dict]:
    s, t3 = df.schedule.iloc[0], pub.table3_steel()
    c = s["cooling"]
    rows = [ctx.check("Fuse-plug melt zone from", s["fuse_plug_melt_from_mftlb"], "Mft-lb",
                      abs(s["fuse_plug_melt_from_mftlb"] / t3["melt_from"] - 1) <= 0.02,
                      f"within 2 % of {t3['melt_from']:g}", reference=t3["melt_from"],
                      basis="calibrated", note="calibrated: wheel_thermal.stack_to_wheel_w_k"),
            ctx.check("Indicated peak after a 25 Mft-lb event", float(df.peak_min.iloc[0]), "min",
                      abs(float(df.peak_min.iloc[0]) - PEAK_MIN) <= 0.5, f"within 0.5 min of {PEAK_MIN:g} (the middle "
                      "of Boeing's 10-15 min)", basis="calibrated", note="calibrated: wheel_thermal.stack_to_housing_w_k")]
    gd = list(zip(t3["energy_mftlb"], t3["inflight_gear_down_min"]))
    rms = float(np.sqrt(np.mean([(_at(c["inflight_gear_down_min"], c["energy_mftlb"], e) - t) ** 2 for e, t in gd])))
    rows.append(ctx.check(f"Gear-down cooling minutes, {gd[0][0]:g}-{gd[-1][0]:g} Mft-lb: rms difference", rms, "min",
                          rms <= 1.0,
                          "<= 1 min", basis="calibrated", note="calibrated: wheel_thermal.gear_down_air_speed_ratio"))
    worst = max(abs(_at(c["inflight_gear_down_min"], c["energy_mftlb"], e) - t) for e, t in gd)
    rows.append(ctx.check(f"Gear-down cooling minutes, {gd[0][0]:g}-{gd[-1][0]:g} Mft-lb: worst difference", worst,
                          "min", worst <= 1.5, "<= 1.5 min (each entry)", basis="calibrated",
                          note="calibrated: wheel_thermal.gear_down_air_speed_ratio"))
    nsp, (caution, _) = s["no_special_procedure_max_mftlb"], s["caution_zone_mftlb"]
    rows += [ctx.check("No special procedure up to", nsp, "Mft-lb",
                       abs(nsp / t3["no_special_procedure_max_mftlb"] - 1) <= 0.05,
                       f"within 5 % of {t3['no_special_procedure_max_mftlb']:g}", basis="calibrated",
                       reference=t3["no_special_procedure_max_mftlb"],
                       note="calibrated: heat_stack.disc_thickness_new_mm (it follows from the BTMS calibration: the "
                       "energy whose indicated peak reaches the 737NG display's warm-brake threshold, 2.5 or 192 C, "
                       "where the fitted column reads 2.4-2.5; not an independent check)"),
             ctx.check("Caution zone from", caution, "Mft-lb", abs(caution / t3["caution_from"] - 1) <= 0.05,
                       f"within 5 % of {t3['caution_from']:g}", basis="predicted", reference=t3["caution_from"],
                       note="the lowest melting energy of a fully worn brake on the table's hottest day",
                       known="the worn brake's heat sink (mass loss at full wear) and the hottest day are assumed")]
    rows += calibrated_column(ctx, "Ground cooling after {e:g} Mft-lb", "min", c["ground_min"], c["energy_mftlb"],
                               t3["energy_mftlb"], t3["ground_min"], lambda t: max(0.25 * t, 5.0),
                               "within 25 % (at least 5 min) of {t:g}", "wheel_thermal.stack_air_area_m2")
    # the column's shape, which the calibrated heat-sink mass does not set: Boeing's reading is
    # proportional to the event energy (0.152-0.157 per Mft-lb); the model's indicated rise above the OAT should be too
    oat = schedule_grid().ground_oat - ZERO_C            # the cooling times' day (ISA sea level)
    per = [(_at(c["indicated_peak_c"], c["energy_mftlb"], e) - oat) / e for e in t3["energy_mftlb"]]
    pub_per = [b / e for e, b in zip(t3["energy_mftlb"], t3["btms"])]
    spread, pub_spread = max(per) / min(per) - 1.0, max(pub_per) / min(pub_per) - 1.0
    rows.append(ctx.check("BTMS column's shape: spread of the indicated rise per event energy, 17-32 Mft-lb", spread,
                          "-", spread <= 0.10, f"<= 10 % (the published reading per energy spreads "
                          f"{100 * pub_spread:.1f} %: a reading proportional to the energy)", basis="predicted",
                          note=f"the model's indicated rise {min(per):.2f}-{max(per):.2f} C per Mft-lb above the OAT "
                          "(the calibrated heat-sink mass sets its level, not its spread)"))
    rows += calibrated_column(ctx, "BTMS reading after {e:g} Mft-lb", "-", c["btms_peak"], c["energy_mftlb"],
                               t3["energy_mftlb"], t3["btms"], lambda b: 0.5, "within 0.5 of {t:g}",
                               "heat_stack.disc_thickness_new_mm")
    return rows


def calibrated_column(ctx, item: str, unit: str, model, energies, pub_energies, published, tol, words: str,
                      value: str, limit: tuple[float, str] | None = None) -> list[dict]:
    """A published column one calibrated value was fitted to: a row per entry (an entry where the
    model asks no wait fails as such), and the rms guard (a calibration that no longer fits its
    column fails there; ``limit``: the rms the one value reaches on this column and why it cannot
    do better, said if the guard misses by no more than that)."""
    rows, diffs = [], []
    for e, t in zip(pub_energies, published):
        at = [v for x, v in zip(energies, model) if abs(x - e) < 1e-9]
        if at and at[0] is None:            # the model asks no wait at this energy
            diffs.append(t / tol(t))
            rows.append(ctx.check(item.format(e=e), float("nan"), unit, False, words.format(t=t), basis="calibrated",
                                  reference=t, note=f"calibrated: {value}; the model asks no wait here"))
            continue
        m = _at(model, energies, e)
        diffs.append((m - t) / tol(t))
        rows.append(ctx.check(item.format(e=e), m, unit, abs(m - t) <= tol(t), words.format(t=t), basis="calibrated",
                              reference=t, note=f"calibrated: {value}", known="the calibration's limit: one value "
                              "for the whole "
                              "column (its rms row guards the fit)"))
    rms = float(np.sqrt(np.mean(np.square(diffs))))
    reached, why = limit if limit is not None else (0.5, "")
    rows.append(ctx.check(item.split(" after")[0] + f", {pub_energies[0]:g}-{pub_energies[-1]:g} Mft-lb: rms difference "
                          "in units of the tolerance", rms, "-", rms <= 0.5, "<= 0.5", basis="calibrated",
                          note=f"calibrated: {value}", known=why if rms <= reached else ""))
    return rows


def _jsbsim_schedule_rows(df, ctx) -> list[dict]:
    """The schedule through the JSBSim host (full run only): its Table 2 against the point-mass
    model's, cell by cell, and its zones against the published ones."""
    j = df.jsbsim_schedule.iloc[0]
    if j is None:
        return []
    pm_adj, t3 = df.schedule.iloc[0]["adjusted_energy"], pub.table3_steel()
    pm, cols = pm_adj["energy_mftlb"], j["adjusted_energy"]["reference_energy_mftlb"]
    cells = [(abs(a / b - 1.0), k, c, a, b) for k, row in j["adjusted_energy"]["energy_mftlb"].items()
             if not k.endswith("rto-max-manual") for c, a, b in zip(cols, row, pm[k]) if a is not None and b is not None]
    d = np.array([x[0] for x in cells])
    _, row, col, a, b = max(cells)
    spread = pm_adj["fit_max_deviation_mftlb"][row]
    fewer = pm_adj["fit_stop_count"][row] - j["adjusted_energy"]["fit_stop_count"][row]
    host = "the JSBSim host's schedule (its RTOs and landings, the same engine laws, its own aerodynamics and gear)"
    caution, melt = j["caution_zone_mftlb"]
    return [ctx.check(f"Table 2 through the JSBSim host against the point-mass model: median |difference| ({len(d)} "
                      "cells)", float(np.median(d)), "-", float(np.median(d)) <= 0.05, "<= 5 %", basis="predicted",
                      note=host),
            ctx.check("Table 2 through the JSBSim host against the point-mass model: worst |difference|", float(d.max()),
                      "-", float(d.max()) <= 0.05, "<= 5 %", basis="predicted",
                      note=f"the worst cell: {row} at {col:g}, the host {a:.1f} against {b:.1f} Mft-lb",
                      known=f"the host makes {fewer} fewer of the row's {pm_adj['fit_stop_count'][row]} landings (it "
                      "flies off some the point-mass model makes, where the lift is just short of the weight; the "
                      "point-mass model refuses a landing only where the lift reaches the weight), and "
                      "each row is a monotone fit through a cloud of landings (this row's point-mass landings scatter "
                      f"up to {spread:.1f} Mft-lb about it): the landings missing from the host's cloud move its fit more "
                      "than the landings differ (landing by landing the two agree within 2 %, which a test holds)"
                      if fewer > 0 and spread is not None and spread > abs(a - b) else ""),
            ctx.check("JSBSim host: no special procedure up to", j["no_special_procedure_max_mftlb"], "Mft-lb",
                      abs(j["no_special_procedure_max_mftlb"] / t3["no_special_procedure_max_mftlb"] - 1) <= 0.05,
                      f"within 5 % of {t3['no_special_procedure_max_mftlb']:g}", basis="predicted",
                      note="the energy whose indicated peak reaches the warm-brake threshold, the host's heat share",
                      known="the host's reference stops put a different share of the work into the stack (its "
                      "own anti-skid slip), which moves the limit's heat"),
            ctx.check("JSBSim host: caution zone from", caution, "Mft-lb", abs(caution / t3["caution_from"] - 1) <= 0.05,
                      f"within 5 % of {t3['caution_from']:g}", basis="predicted", note=host),
            ctx.check("JSBSim host: fuse-plug melt zone from", melt, "Mft-lb", abs(melt / t3["melt_from"] - 1) <= 0.05,
                      f"within 5 % of {t3['melt_from']:g}", basis="predicted",
                      note="the heat path's calibration on the point-mass model's melt zone, checked through the "
                      "host's own stops")]


def _rule_rows(df, ctx) -> list[dict]:
    """The schedule's wind and taxi rules against the published ones (nothing fitted on them)."""
    ref, rules = df.schedule.iloc[0]["reference_energy"], pub.wind_and_taxi_rules()
    rows = []
    for key, wind in (("headwind", "a headwind"), ("tailwind", "a tailwind")):
        m, p = ref["wind_rule"][f"credited_{key}_ratio"], rules[key]
        rows.append(ctx.check(f"Wind rule: kt of brakes-on KIAS credited per kt of {wind}", m, "-",
                              m is not None and abs(m / p - 1.0) <= 0.25, f"within 25 % of {p:g}", basis="predicted",
                              reference=p, note=f"the wind credited as the takeoff data's (14 CFR 25.105(d)(1)) "
                              f"times the {ref['wind_rule'][f'{key}_ratio']:.2f} kt of brakes-on speed a kt of "
                              f"{key} is worth in the model's energy; the published rule takes 1"))
    ac = _best_estimate(ctx)
    n = ac.airplane.braked_wheels
    m, p = ref["taxi_mftlb_per_mile"], rules["taxi_mftlb_per_mile"]
    net_model, net_pub = (x * MFTLB * n / MILE for x in (m, p))
    idle, roll = ac.engines.idle_table_fraction[0], ac.aero.rolling_friction
    heavier = ", ".join(f"{taxi_energy(ac, schedule_grid(), w)['taxi_mftlb_per_mile']:.2f} at {w / 1e3:g} t"
                        for w in (50e3, 60e3, 70e3))
    rows.append(ctx.check("Taxi: energy per brake per mile (the rule for every mass: the lightest airplane's)", m,
                          "Mft-lb", abs(m / p - 1.0) <= 0.25, f"within 25 % of {p:g}", basis="predicted", reference=p,
                          note=ref["taxi_profile"] + f": a net {net_model / 1e3:.2f} kN of idle thrust over the "
                          f"rolling resistance and the drag, the published rule's {net_pub / 1e3:.2f} kN; the energy "
                          f"falls fast with the mass ({heavier}): the rule is the light airplane's (the schedule's "
                          "lightest row, the operating empty mass; the published Table 1 goes down to 40 t), chosen "
                          "so on 2026-12-21 after the middle mass had given 0.13",
                          known="the energy is the net of two large forces, the idle thrust less the rolling "
                          f"resistance, both assumed in the file (the idle {100 * idle:.1f} % of the rated thrust at "
                          f"rest, no CFM56 ground-idle thrust is published; the rolling coefficient {roll:g})"))
    return rows


def checks(df: pd.DataFrame, ctx) -> list[dict]:
    return (_table1_rows(df, ctx) + _table2_rows(df, ctx) + _qrh_rows(df, ctx) + _qrh_sensitivity_rows(df, ctx)
            + _table3_rows(df, ctx) + _rule_rows(df, ctx)
            + _jsbsim_schedule_rows(df, ctx))


def draw(df: pd.DataFrame, path, ctx=None):
    """Table 1 (model against published, every cell), Table 2 (each row), Table 3 (minutes, BTMS)."""
    from matplotlib.figure import Figure
    t1, s, t3 = df.t1.iloc[0], df.schedule.iloc[0], pub.table3_steel()
    fig = Figure(figsize=(15, 4.6))
    ax = fig.subplots(1, 3)
    ax[0].scatter(t1["published_mftlb"], t1["model_mftlb"], s=6, label="point-mass model")
    j = df.jsbsim_mftlb.iloc[0]
    if len(j):
        ax[0].scatter([c[4] for c in df.jsbsim_cells.iloc[0]], j, s=14, marker="x", label="JSBSim host")
    top = float(np.max(t1["published_mftlb"])) * 1.05
    ax[0].plot([0, top], [0, top], "k-", lw=0.7)
    ax[0].plot([0, top], [0, 1.1 * top], "k:", lw=0.7, label="+-10 %")
    ax[0].plot([0, top], [0, 0.9 * top], "k:", lw=0.7)
    ax[0].set(xlabel="published reference energy [Mft-lb per brake]", ylabel="model [Mft-lb per brake]",
              title="Table 1 (calibrated: the rundown)")
    adj = s["adjusted_energy"]
    for k, ((rev, braking), row) in enumerate(pub.table2_rows().items()):
        if braking == "rto-max-manual":
            continue
        color, ls = f"C{k % 6}", "--" if rev else "-"
        ax[1].plot(pub.table2_columns(), row, color=color, ls=ls, marker="o", ms=3, lw=0.8)
        ax[1].plot(adj["reference_energy_mftlb"], adj["energy_mftlb"][event_name(rev, braking)], color=color, ls=ls, lw=2, alpha=0.5,
                   label=f"{'rev' if rev else 'no rev'} {braking}")
        if df.jsbsim_schedule.iloc[0] is not None:
            jr = df.jsbsim_schedule.iloc[0]["adjusted_energy"]["energy_mftlb"][event_name(rev, braking)]
            ax[1].plot(adj["reference_energy_mftlb"], [np.nan if v is None else v for v in jr], color=color, ls="none",
                       marker="x", ms=4)
    ax[1].set(xlabel="reference energy [Mft-lb]", ylabel="event energy [Mft-lb]",
              title="Table 2 (predicted): dots published, thick model, x JSBSim")
    ax[1].legend(fontsize=6, ncol=2)
    c = s["cooling"]
    ax[2].plot(t3["energy_mftlb"], t3["ground_min"], "o-", color="C0", label="ground, published (calibrated)")
    ax[2].plot(c["energy_mftlb"], [np.nan if v is None else v for v in c["ground_min"]], "s--", color="C0", label="ground, model")
    ax[2].plot(t3["energy_mftlb"], np.array(t3["inflight_gear_down_min"]) * 10, "o-", color="C1",
               label="gear down x 10, published (calibrated)")
    ax[2].plot(c["energy_mftlb"], [np.nan if v is None else 10 * v for v in c["inflight_gear_down_min"]], "s--", color="C1",
               label="gear down x 10, model")
    ax[2].plot(t3["energy_mftlb"], np.array(t3["btms"]) * 10, "o-", color="C2", label="BTMS x 10, published (calibrated)")
    ax[2].plot(c["energy_mftlb"], [np.nan if v is None else 10 * v for v in c["btms_peak"]], "s--", color="C2",
               label="BTMS x 10, model (737NG scale)")
    ax[2].set(xlabel="event energy [Mft-lb per brake]", ylabel="[min]; BTMS x 10", title="Table 3 (calibrated: the zones predicted)")
    ax[2].legend(fontsize=6)
    for a in ax:
        a.grid(True, alpha=0.3)
    fig.suptitle(TITLE, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    return path


def notes(df: pd.DataFrame, ctx) -> str:
    s = df.schedule.iloc[0]
    return (f"Heat share of the reference stops (heat into the most loaded stack over its brake energy): "
            f"{float(df.heat_share.iloc[0]):.3f}. The zones: no special procedure up to "
            f"{s['no_special_procedure_max_mftlb']:.1f}, caution {s['caution_zone_mftlb'][0]:.1f} to {s['caution_zone_mftlb'][1]:.1f}, "
            f"melt from {s['fuse_plug_melt_from_mftlb']:.1f} Mft-lb (published 16, 33-48, 49). Calibrated rows were fitted "
            "on the dataset they are checked against (one value each); predicted rows were not fitted on anything "
            "of theirs. Rows marked as known deviations fail their criterion for the reason given.")


if __name__ == "__main__":
    P.main(__name__)
