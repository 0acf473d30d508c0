"""Derived products (issue 6): brake-limited weight and its trade, the multi-event thermal history."""
import pytest

from brake_model.paper.analytic import brake_limited_mass, vmbe_for, weight_trade_per_knot
from brake_model.cli import main
from brake_model.apps.turnaround import Turnaround, run_turnaround
from brake_model.units import KT, ZERO_C


def test_brake_limited_mass_inverts_vmbe(b737):
    v = float(vmbe_for(b737, 61_000.0).result.eas)
    assert brake_limited_mass(b737, v) == pytest.approx(61_000.0, abs=1.0)
    # V ~ M^-1/2 (Eq 17): dM/dV = -2 M / V
    assert weight_trade_per_knot(b737, v) == pytest.approx(-2 * 61_000.0 / (v / KT), rel=1e-3)


def test_turnaround_energy_and_cooling(b737):
    x = Turnaround(landing_mass=55_000.0, landing_speed=135 * KT, takeoff_mass=62_000.0, v1=140 * KT,
                   taxi_stops_in=0, taxi_stops_out=0, h_braking=0.0, turnaround=0.0, initial_temp=300.0)
    s = run_turnaround(b737, x).summary
    cap = b737.heat_stack.heat_capacity()
    # an adiabatic landing: the brakes take the share of 1/2 M k v^2
    assert s["peak_brake_temp_after_landing_c"] + ZERO_C - 300.0 == pytest.approx(
        0.8 * 0.5 * 55_000 * b737.airplane.k * (135 * KT) ** 2 / cap, rel=1e-9)
    long = run_turnaround(b737, Turnaround(landing_mass=55_000.0, landing_speed=135 * KT, takeoff_mass=62_000.0,
                                           v1=140 * KT, turnaround=4 * 3600.0)).summary
    short = run_turnaround(b737, Turnaround(landing_mass=55_000.0, landing_speed=135 * KT, takeoff_mass=62_000.0,
                                            v1=140 * KT, turnaround=10 * 60.0)).summary
    assert long["brake_temp_at_takeoff_c"] < short["brake_temp_at_takeoff_c"]
    assert long["available_energy_at_takeoff_j"] > short["available_energy_at_takeoff_j"]
    assert long["vmbe_at_takeoff_gs_kt"] > short["vmbe_at_takeoff_gs_kt"]
    air = run_turnaround(b737, Turnaround(landing_mass=55_000.0, landing_speed=135 * KT, takeoff_mass=62_000.0,
                                          v1=140 * KT, turnaround=10 * 60.0, cooling="airborne")).summary
    assert air["brake_temp_at_takeoff_c"] < short["brake_temp_at_takeoff_c"]      # gear-down cooling is faster
    assert short["below_limit_at_takeoff"] is False and short["ground_cooling_needed_min"] > 10
    assert short["v1_within_vmbe"] is True
    # the fuse plug after the RTO: the hotter start of the short turnaround leaves less margin, and
    # the peak comes minutes after the stop (the heat soak)
    assert short["fuse_plug_margin_after_rto_j"] < long["fuse_plug_margin_after_rto_j"]
    assert short["fuse_plug_peak_after_rto_c"] > long["fuse_plug_peak_after_rto_c"]
    assert short["fuse_plug_peak_after_rto_min"] > 5.0
    assert short["fuse_plug_melts_after_rto"] == (short["fuse_plug_margin_after_rto_j"] < 0)
    # with no turnaround at all the wheel is still cool (it lags the stack by many minutes): its plug
    # starts far below the stack and the melt needs energy (a plug started at the stack's temperature
    # peaked at it, its margin minus the RTO's whole energy)
    none = run_turnaround(b737, Turnaround(landing_mass=55_000.0, landing_speed=135 * KT, takeoff_mass=62_000.0,
                                           v1=140 * KT, turnaround=0.0)).summary
    assert none["fuse_plug_peak_after_rto_c"] < none["brake_temp_at_takeoff_c"]
    assert none["fuse_plug_margin_after_rto_j"] > -none["rto_brake_energy_per_brake_j"]
    assert none["fuse_plug_temp_at_takeoff_c"] < none["brake_temp_at_takeoff_c"]
    if none["fuse_plug_melts_after_rto"]:
        assert none["fuse_plug_melt_after_rto_min"] > 1.0
    # the wheel keeps warming for many minutes after the landing (it lags the stack): the plug is
    # warmer at a 10-minute turnaround's takeoff than at none; gear-down in the cold air above the
    # airport cools it, as it cools the stack
    assert short["fuse_plug_temp_at_takeoff_c"] > none["fuse_plug_temp_at_takeoff_c"]
    assert air["fuse_plug_temp_at_takeoff_c"] < short["fuse_plug_temp_at_takeoff_c"]


def test_turnaround_cli(capsys):
    assert main(["turnaround", "--aircraft", "B737-400", "--landing-mass-kg", "58000", "--takeoff-mass-kg", "66000",
                 "--brakes-on-gs-kt", "150", "--turnaround-min", "20"]) == 0
    out = capsys.readouterr().out
    assert "V_MBE at the takeoff" in out
    assert main(["turnaround", "--aircraft", "B737-400", "--landing-mass-kg", "-1", "--takeoff-mass-kg", "66000",
                 "--brakes-on-gs-kt", "150"]) == 2
    assert "--landing-mass-kg = -1" in capsys.readouterr().err
