"""What each command's table shows: (summary key, label, unit, format) rows. The summary (the
``--json`` object) holds every key; a table shows those a reader looks for first."""
from __future__ import annotations

from typing import Any

Row = tuple[str, str, str, str]  # key, label, unit, format

#: the heat soak after a stop (stop, rto, landing)
SOAK: list[Row] = [
    ("brake_temp_at_brakes_on_c", "heat-stack temperature at brakes on", "C", ".1f"),
    ("indicated_peak_c", "peak indicated brake temperature", "C", ".1f"),
    ("indicated_peak_min", "time of the indicated peak after the stop", "min", ".1f"),
    ("indicated_peak_btms", "peak BTMS reading (the file's display scale)", "-", ".1f"),
    ("fuse_plug_peak_c", "fuse-plug peak temperature", "C", ".1f"),
    ("fuse_plug_peak_min", "time of the fuse-plug peak after the stop", "min", ".1f"),
    ("fuse_plug_margin_c", "margin to the fuse-plug melt", "C", ".1f"),
    ("fuse_plug_melt_min", "fuse plug melts after the stop (-: it does not)", "min", ".1f"),
    ("fuse_plug_lowest_melting_energy_j", "lowest energy per brake that melts its fuse plug", "J", ".4e"),
    ("fuse_plug_margin_j", "margin of the most loaded brake to that energy", "J", ".4e"),
]

VMBE: list[Row] = [
    ("vmbe_keas", "V_MBE", "KEAS", ".1f"), ("vmbe_kcas", "V_MBE", "KCAS", ".1f"),
    ("vmbe_ktas", "V_MBE", "KTAS", ".1f"), ("vmbe_gs_kt", "V_MBE (energy limit, ground speed)", "kt", ".1f"),
    ("sigma", "density ratio sigma", "-", ".4f"), ("density_altitude_ft", "density altitude", "ft", ".0f"),
    ("mbe_j", "maximum brake energy at this wear", "J", ".4e"), ("residual_energy_j", "residual energy", "J", ".4e"),
    ("taxi_energy_j", "taxi energy", "J", ".4e"), ("available_energy_j", "available energy (Eq 24)", "J", ".4e"),
    ("brake_temp_limit_c", "heat-stack temperature limit", "C", ".1f"),
]


def _oxidation(s: dict[str, Any]) -> list[Row]:
    return [("oxidation_margin_c", "margin to the carbon oxidation limit", "C", ".1f")] \
        if s.get("oxidation_margin_c") is not None else []


def cooling(s: dict[str, Any]) -> list[Row]:
    return [("time_min", f"time from {s['brake_temp_c']:g} C to {s['target_temp_c']:g} C", "min", ".1f"),
            ("d_per_s", "decay constant D", "1/s", ".6f"), ("half_time_min", "half-time (Eq C14, Celsius)", "min", ".1f")]


def stop(s: dict[str, Any], model: str) -> list[Row]:
    if model == "analytic":
        return [("stop_time_s", "stop time", "s", ".2f"), ("braking_distance_m", "stop distance", "m", ".2f"),
                ("braking_distance_ft", "stop distance", "ft", ".2f"),
                ("peak_brake_temp_c", "peak heat-stack temperature", "C", ".2f"), ("peak_time_s", "time of peak", "s", ".2f"),
                ("temp_rise_c", "temperature rise", "C", ".2f"), ("brake_energy_j", "brake energy, all brakes", "J", ".4e"),
                ("decay_constant_per_s", "cooling constant D", "1/s", ".5f"), ("biot", "Biot number", "-", ".4f"),
                *SOAK, *_oxidation(s)]
    return [("stop_time_s", "stop time", "s", ".2f"), ("braking_distance_m", "stop distance", "m", ".2f"),
            ("braking_distance_ft", "stop distance", "ft", ".1f"),
            ("peak_brake_temp_c", "peak heat-stack temperature", "C", ".2f"),
            ("peak_surface_temp_c", "peak friction-surface temperature", "C", ".2f"),
            ("peak_time_s", "time of peak", "s", ".2f"), ("mean_decel_mps2", "mean deceleration", "m/s^2", ".3f"),
            ("max_slip", "max slip above 20 kt", "-", ".3f"),
            ("min_brake_friction_coeff", "lowest brake friction coefficient", "-", ".4f"),
            ("energy_brakes_j", "energy into brakes", "J", ".4e"), ("energy_tire_slip_j", "tire slip", "J", ".4e"),
            ("energy_drag_j", "aerodynamic drag", "J", ".4e"), ("energy_rolling_j", "rolling friction", "J", ".4e"),
            ("energy_bearings_j", "bearings", "J", ".4e"), ("work_thrust_j", "thrust work", "J", ".4e"),
            ("energy_potential_j", "potential energy gained", "J", ".4e"), *SOAK,
            ("energy_balance_rel_error", "energy balance error", "-", ".1e"),
            ("wall_time_s", "solver wall time", "s", ".3f")]


#: an RTO's brake energies, the JSBSim host's and the point-mass model's
_RTO_ENERGY: list[Row] = [
    ("brakes_on_speed_kcas", "brakes-on speed", "KCAS", ".1f"),
    ("brake_energy_per_brake_j", "brake energy per brake (tire-force work: the certification basis)", "J", ".3e"),
    ("brake_energy_worst_brake_mftlb", "brake energy, most loaded brake (certification basis)", "Mft-lb", ".2f"),
    ("brake_heat_worst_brake_j", "heat into the most loaded brake's stack", "J", ".4e"),
    ("available_energy_per_brake_j", "energy a brake has available at brakes on (Eq 24: its wear, its heat)", "J", ".4e"),
    ("within_available_energy", "  the most loaded brake within it", "", "s"),
]


def rto(s: dict[str, Any]) -> list[Row]:
    return [("accelerate_stop_distance_m", "accelerate-stop distance", "m", ".1f"),
            ("accelerate_stop_distance_with_allowance_m", "  with 2 s at V1 (14 CFR 25.109)", "m", ".1f"),
            ("braking_distance_m", "braking distance (from brakes on)", "m", ".1f"),
            ("stop_time_s", "stop time (from brakes on)", "s", ".2f"),
            ("max_ground_speed_kt", "max ground speed", "kt", ".1f"), *_RTO_ENERGY,
            ("peak_brake_temp_c", "peak heat-stack temperature, hottest brake", "C", ".1f"),
            ("max_lateral_deviation_m", "largest lateral deviation from the centreline", "m", ".2f"), *SOAK,
            ("energy_balance_rel_error", "energy balance error", "-", ".2e"),
            ("wall_time_s", "simulation loop wall time", "s", ".3f"), *_oxidation(s)]


def rto_point_mass(s: dict[str, Any]) -> list[Row]:
    return [("braking_distance_m", "braking distance (from V1)", "m", ".1f"),
            ("stop_time_s", "stop time (from V1)", "s", ".2f"),
            ("brakes_on_gs_kt", "ground speed at brakes on", "kt", ".1f"), *_RTO_ENERGY,
            ("peak_brake_temp_c", "peak heat-stack temperature", "C", ".1f"), *SOAK,
            ("energy_balance_rel_error", "energy balance error", "-", ".1e"), *_oxidation(s)]


def landing(s: dict[str, Any]) -> list[Row]:
    return [("brakes_on_gs_kt", "ground speed at the touchdown", "kt", ".1f"),
            ("braking_distance_m", "stop distance", "m", ".1f"), ("stop_time_s", "stop time", "s", ".2f"),
            ("brake_energy_worst_brake_j", "brake energy, most loaded brake (certification basis)", "J", ".4e"),
            ("brake_energy_worst_brake_mftlb", "brake energy, most loaded brake (certification basis)", "Mft-lb", ".2f"),
            ("brake_heat_worst_brake_j", "heat into the most loaded brake's stack", "J", ".4e"),
            ("peak_brake_temp_c", "peak heat-stack temperature", "C", ".1f"), *SOAK,
            ("energy_balance_rel_error", "energy balance error", "-", ".1e"), *_oxidation(s)]


def turnaround(s: dict[str, Any]) -> list[Row]:
    limit = s["takeoff_limit_c"]
    reading = s.get("takeoff_limit_on") == "indicated"
    on, what = (("the reading (and its peak to come)", "the reading") if reading else ("the heat stack",) * 2)
    ground = "" if s.get("inputs", {}).get("turnaround_cooling", "ground") == "ground" else " (had it waited on the ground)"
    judged = [("judged_temp_at_takeoff_c", "the reading's peak from the takeoff on (what the limit judges)", "C",
               ".1f")] if reading else []
    return [("fit_for_takeoff", "fit for the takeoff (plugs, limit, V_MBE)", "", "s"),
            ("fuse_plug_melts_after_landing", "fuse plug melts after the landing and its taxi-in", "", "s"),
            ("peak_brake_temp_after_landing_c", "peak after the landing", "C", ".1f"),
            ("brake_temp_at_takeoff_c", "heat stack at the takeoff", "C", ".1f"),
            ("indicated_temp_at_takeoff_c", "temperature sensor's reading at the takeoff", "C", ".1f"),
            *([("indicated_btms_at_takeoff", "that reading on the BTMS display", "-", ".1f")]
              if s.get("indicated_btms_at_takeoff") is not None else []), *judged,
            ("below_limit_at_takeoff", f"{on} at or below {limit:g} C", "", "s"),
            ("ground_cooling_needed_min", f"ground cooling needed at the gate{ground} for {what} to stay at {limit:g} C"
             + (" (none: the taxi-out alone heats them above it)" if s.get("ground_cooling_needed_min", 0) is None
                else ""), "min", ".1f"),
            ("ground_cooling_until_fit_min", f"ground cooling needed at the gate{ground} to be fit (the limit and V_MBE)"
             + (" (none: the plugs melt after the landing, or no wait brings the limit or V1 within V_MBE)"
                if s.get("ground_cooling_until_fit_min", 0) is None else ""), "min", ".1f"),
            ("available_energy_at_takeoff_j", "available brake energy at the takeoff, all brakes (Eq 24)", "J", ".4e"),
            ("vmbe_at_takeoff_gs_kt", "V_MBE at the takeoff (ground speed)", "kt", ".1f"),
            ("v1_within_vmbe", "V1 within V_MBE", "", "s"),
            ("landing_brake_energy_per_brake_mftlb", "landing's brake energy per brake (certification basis)",
             "Mft-lb", ".2f"),
            ("rto_brake_energy_per_brake_mftlb", "RTO's brake energy per brake (certification basis)", "Mft-lb", ".2f"),
            ("peak_brake_temp_after_rto_c", "peak after an RTO at V1", "C", ".1f"),
            ("fuse_plug_peak_after_landing_c", "fuse-plug peak after the landing and its taxi-in", "C", ".1f"),
            ("fuse_plug_peak_after_rto_c", "fuse-plug peak after the RTO", "C", ".1f"),
            ("fuse_plug_melts_after_rto", "fuse plug melts after the RTO", "", "s"),
            ("fuse_plug_margin_after_rto_j", "margin to the lowest melting energy, per brake", "J", ".4e")]


SWEEP: list[Row] = [("cases", "cases in the config (kept)", "-", "d"),
                    ("skipped", "left out (invalid combinations)", "-", "d"),
                    ("already_done", "already in the dataset", "-", "d"),
                    ("ran", "run now", "-", "d"), ("failed", "failed (error recorded)", "-", "d"),
                    ("wall_time_s", "wall time", "s", ".1f"), ("cases_per_s", "rate", "cases/s", ".2f"),
                    ("out", "results (parquet dataset)", "", "s")]

FMU: list[Row] = [("fmu", "FMU", "", "s"), ("build_time_s", "build time", "s", ".2f"), ("size_bytes", "size", "bytes", "d")]
