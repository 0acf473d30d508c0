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


@pytest.mark.parametrize("cooling", ["ground", "airborne"])
def test_the_ground_cooling_needed_brings_the_brakes_to_the_limit_at_the_takeoff(b737, cooling):
    """A turnaround on the ground exactly as long as the ground cooling it reports needs takes off
    with the stack at the takeoff limit, the taxi-out's stops heating it after the wait (they were
    left out once: the brakes were above the limit at the takeoff after the stated wait); a longer
    one below it, a shorter one above it."""
    kw = dict(landing_mass=62_000.0, landing_speed=135 * KT, takeoff_mass=66_000.0, v1=140 * KT,
              ambient=40.0 + ZERO_C, initial_temp=90.0 + ZERO_C)
    need = run_turnaround(b737, Turnaround(**kw, turnaround=60.0, cooling=cooling)).summary["ground_cooling_needed_min"]
    assert need > 1.0
    at = run_turnaround(b737, Turnaround(**kw, turnaround=need * 60.0)).summary
    assert at["brake_temp_at_takeoff_c"] == pytest.approx(at["takeoff_limit_c"], abs=0.05)
    assert run_turnaround(b737, Turnaround(**kw, turnaround=need * 60.0 + 120.0)).summary["below_limit_at_takeoff"]
    assert not run_turnaround(b737, Turnaround(**kw, turnaround=need * 60.0 - 120.0)).summary["below_limit_at_takeoff"]
    # the taxi-out heats the brakes: the wait is longer than the gate-to-limit cooling alone
    alone = run_turnaround(b737, Turnaround(**kw, turnaround=60.0, taxi_stops_out=0)).summary
    assert need > alone["ground_cooling_needed_min"] + 1.0


def test_a_high_airport_turnaround(b737):
    """At 8,000 ft the same indicated touchdown is a faster ground speed (the landing puts more heat
    in the brakes, 1/2 M v^2 at the true airspeed) and the heat soaks' still air is thinner (the
    best-estimate set's free convection): the fuse plug peaks higher after the landing; the ISA day
    there is the default OAT; per brake the landing's energy is the airplane's over the brakes."""
    import brake_model as bm
    kw = dict(landing_mass_kg=58_000.0, takeoff_mass_kg=62_000.0, brakes_on_gs_kt=140.0, turnaround_min=40.0)
    sea = bm.turnaround("B737-800", **kw, oat_c=15.0).summary
    high = bm.turnaround("B737-800", **kw, oat_c=15.0, pressure_altitude_ft=8000.0).summary
    n = 4
    assert high["landing_brake_energy_j"] > sea["landing_brake_energy_j"]
    assert high["landing_brake_energy_per_brake_j"] == pytest.approx(high["landing_brake_energy_j"] / n, rel=1e-12)
    assert high["fuse_plug_peak_after_landing_c"] > sea["fuse_plug_peak_after_landing_c"]
    # the ISA day there is colder: at the same pressure the TAS goes as sqrt(T), the landing's energy
    # as T where its brake share is the same (the paper set's constant 80 %)
    isa_temp = 288.15 - 0.0065 * 8000 * 0.3048
    isa, warm = (bm.turnaround("B737-800", **kw, pressure_altitude_ft=8000.0, physics="paper", **t).summary
                 for t in ({}, {"oat_c": 15.0}))
    assert isa["landing_brake_energy_j"] == pytest.approx(warm["landing_brake_energy_j"] * isa_temp / 288.15, rel=1e-9)


def test_no_wait_reaches_a_limit_the_taxi_out_alone_exceeds(b737):
    """A limit 5 K above the OAT with ten taxi-out stops: even brakes cooled to the OAT come out
    hotter than it, so no ground wait reaches it (None), and none is claimed."""
    x = Turnaround(landing_mass=62_000.0, landing_speed=135 * KT, takeoff_mass=70_000.0, v1=140 * KT,
                   ambient=313.15, initial_temp=340.0, takeoff_limit=318.15, taxi_stops_out=10, turnaround=600.0)
    s = run_turnaround(b737, x).summary
    assert s["ground_cooling_needed_min"] is None and not s["below_limit_at_takeoff"]


def test_the_airport_altitude_alone_slows_the_soak(b737):
    """The same landing energy soaked at 8,000 ft instead of sea level (the lumped landing given the
    same ground speed): only the soak's air differs, and the fuse plug peaks higher in the thinner
    air (the best-estimate free convection); the lumped stack's own temperatures do not move."""
    import brake_model as bm
    ac = bm.load_aircraft("B737-800", physics="best-estimate")
    kw = dict(landing_mass=58_000.0, landing_speed=140 * KT, takeoff_mass=62_000.0, v1=140 * KT, turnaround=40 * 60.0)
    sea = run_turnaround(ac, Turnaround(**kw)).summary
    high = run_turnaround(ac, Turnaround(**kw, pressure_altitude=8000 * 0.3048)).summary
    assert high["landing_brake_energy_j"] == sea["landing_brake_energy_j"]
    assert high["brake_temp_at_takeoff_c"] == sea["brake_temp_at_takeoff_c"]
    assert high["fuse_plug_peak_after_landing_c"] > sea["fuse_plug_peak_after_landing_c"] + 0.5


def test_the_best_estimate_turnaround_brakes_as_the_point_mass_model():
    """The best-estimate set's landing and RTO are the point-mass model's stops: per brake the same
    heat and the same brake energy (the certification basis: the heat over the stop's heat share),
    the stacks' heat 1/2 k M v0^2 times the brake share (C11's energy); the books close (the heat is
    the kinetic energy and the engines' work less the drag, rolling, slip, bearings and climb, to
    the stop speed's remainder); the paper set keeps its 80 % and 100 %, all of it heat, and its
    constant decelerations; a V1 at which the airplane would fly is refused."""
    import brake_model as bm
    from brake_model.errors import LiftOffError
    from brake_model.laws import atmosphere
    kw = dict(landing_mass_kg=58_000.0, takeoff_mass_kg=62_000.0, brakes_on_gs_kt=140.0, turnaround_min=40.0,
              brake_temp_c=65.0)
    s = bm.turnaround("B737-800", **kw).summary
    land = bm.landing("B737-800", mass_kg=58_000.0, touchdown_kias=135.0, braking="max-manual", reverse_thrust="off",
                      brake_temp_c=65.0, model="point-mass").summary
    rto = bm.rto("B737-800", model="point-mass", mass_kg=62_000.0, brake_temp_c=65.0,
                 v1_kcas=float(atmosphere.tas_to_cas(140.0 * KT, 0.0)) / KT).summary
    ac = bm.load_aircraft("B737-800", physics="best-estimate")
    for key, stop, mass in (("landing", land, 58_000.0), ("rto", rto, 62_000.0)):
        # the same stop: per brake its heat and its certification-basis energy (each brake alike)
        assert s[f"{key}_brake_heat_per_brake_j"] == pytest.approx(stop["brake_heat_worst_brake_j"], rel=2e-3)
        assert s[f"{key}_brake_energy_per_brake_j"] == pytest.approx(stop["brake_energy_worst_brake_j"], rel=2e-3)
        assert s[f"{key}_decel_mps2"] == pytest.approx(stop["mean_decel_mps2"], rel=1e-9)
        v0 = stop["brakes_on_gs_kt"] * KT
        assert s[f"{key}_brake_heat_j"] == pytest.approx(s[f"{key}_brake_share"] * 0.5 * ac.airplane.k * mass * v0 * v0,
                                                         rel=1e-9)
        books = (stop["kinetic_energy_at_brakes_on_j"] + stop["work_thrust_j"] - stop["energy_drag_j"]
                 - stop["energy_rolling_j"] - stop["energy_tire_slip_j"] - stop["energy_bearings_j"]
                 - stop["energy_potential_j"])
        from brake_model.scenarios import rto_procedure
        left = 0.5 * ac.airplane.k * mass * rto_procedure("rto").stop_speed ** 2      # at the stop speed
        assert -1e-6 * books <= books - stop["energy_brakes_j"] <= left + 1e-6 * books
        assert 0.5 < s[f"{key}_brake_share"] < 1.0 and 0.8 < s[f"{key}_heat_share"] < 1.0
    p = bm.turnaround("B737-800", **kw, physics="paper").summary
    assert (p["landing_brake_share"], p["rto_brake_share"], p["landing_decel_mps2"], p["rto_decel_mps2"],
            p["landing_heat_share"], p["rto_heat_share"]) == (0.8, 1.0, 2.5, 5.6, 1.0, 1.0)
    assert p["landing_brake_energy_j"] == p["landing_brake_heat_j"]
    with pytest.raises(LiftOffError, match="brakes_on_gs_kt = 210 kt"):
        bm.turnaround("B787-8", landing_mass_kg=120_000.0, takeoff_mass_kg=120_000.0, brakes_on_gs_kt=210.0)


def test_the_command_line_names_the_flag_of_an_rto_that_would_fly(capsys):
    """The refusal of an RTO the airplane would fly through names the flag the user typed."""
    assert main(["turnaround", "--aircraft", "B737-800", "--landing-mass-kg", "60000", "--takeoff-mass-kg", "42000",
                 "--brakes-on-gs-kt", "200"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--brakes-on-gs-kt = 200 kt" in err and "brakes_on_gs_kt" not in err


def test_a_turnaround_whose_plugs_melt_after_the_landing_is_not_fit_for_the_takeoff():
    """The verdict: a heavy, fast landing at a hot, high airport melts the plugs in its soak; the
    airplane is then not fit for the takeoff, whatever its stack and V_MBE say; a light landing
    with a long wait is."""
    import brake_model as bm
    hot = bm.turnaround("B787-8", landing_mass_kg=170_000.0, takeoff_mass_kg=227_000.0, brakes_on_gs_kt=160.0,
                        touchdown_kias=140.0, pressure_altitude_ft=5000.0, oat_c=40.0).summary
    assert hot["fuse_plug_melts_after_landing"] and not hot["fit_for_takeoff"]
    easy = bm.turnaround("B737-800", landing_mass_kg=50_000.0, takeoff_mass_kg=60_000.0, brakes_on_gs_kt=120.0,
                         touchdown_kias=125.0, turnaround_min=240.0).summary
    assert not easy["fuse_plug_melts_after_landing"] and easy["below_limit_at_takeoff"] and easy["v1_within_vmbe"]
    assert easy["fit_for_takeoff"]


def test_a_gear_down_turnaround_on_a_hot_day_cools_in_that_days_air():
    """Gear down above a 5,000 ft airport on a 40 C day the air is the day's (ISA + 35 K there too):
    no part of the brake comes out colder than the air it cooled in."""
    import brake_model as bm
    s = bm.turnaround("B747-400", landing_mass_kg=260_000.0, takeoff_mass_kg=300_000.0, brakes_on_gs_kt=150.0,
                      pressure_altitude_ft=5000.0, oat_c=40.0, turnaround_cooling="gear-down",
                      turnaround_min=60.0).summary
    assert s["fuse_plug_temp_at_takeoff_c"] >= 40.0 and s["wheel_temp_at_takeoff_c"] >= 40.0


def _network_turnaround(**kw):
    import brake_model as bm
    base = dict(landing_mass_kg=58_000.0, takeoff_mass_kg=66_000.0, brakes_on_gs_kt=150.0, turnaround_min=30.0)
    return bm.turnaround("B737-800", **{**base, **kw})


def test_the_best_estimate_turnaround_follows_the_heat_network():
    """The best-estimate set takes the brake through the heat network (the cooling schedule's
    calibrated heat path): the landing's stack is the heat-stack law's adiabatic temperature after
    its heat, the available energy and V_MBE at the takeoff are Eq 24's and the V_MBE search's at the
    network's stack, the limit is judged on the sensor's reading, and the history ends the
    turnaround's soak where the summary's stack is; the paper set keeps its lumped stack."""
    import brake_model as bm
    from brake_model.paper.analytic import energy_budget
    from brake_model.solvers import heat_soak as hs
    ac = bm.load_aircraft("B737-800", physics="best-estimate")
    r = _network_turnaround()
    s = r.summary
    assert s["takeoff_limit_on"] == "indicated"
    heat = s["landing_brake_heat_per_brake_j"]
    brake_temp = 65.0 + ZERO_C                              # the API's default stack before the landing
    assert s["peak_brake_temp_after_landing_c"] + ZERO_C == pytest.approx(hs.stack_temp_after(ac, heat, brake_temp),
                                                                          rel=1e-12)
    t = s["brake_temp_at_takeoff_c"] + ZERO_C
    assert s["available_energy_at_takeoff_j"] == pytest.approx(energy_budget(ac, 0.0, t).abe, rel=1e-12)
    assert s["vmbe_at_takeoff_gs_kt"] * KT == pytest.approx(
        float(vmbe_for(ac, 66_000.0, brake_temp=t, wear=0.0).result.ground_speed), rel=1e-12)
    assert s["below_limit_at_takeoff"] is (s["judged_temp_at_takeoff_c"] <= s["takeoff_limit_c"])
    assert s["judged_temp_at_takeoff_c"] >= s["indicated_temp_at_takeoff_c"]
    h = r.history
    before_rto = h[h.event == "taxi-out"].brake_temp_c.iloc[-1]
    assert before_rto == pytest.approx(s["brake_temp_at_takeoff_c"], rel=1e-12)
    # the finding that made it: after a short turnaround the paper's lumped stack, cooling at its
    # constant coefficient, is far colder than the calibrated network's stack and its sensor
    p = _network_turnaround(physics="paper").summary
    assert p["takeoff_limit_on"] == "heat-stack"
    assert s["brake_temp_at_takeoff_c"] > p["brake_temp_at_takeoff_c"] + 50.0
    assert s["vmbe_at_takeoff_gs_kt"] < p["vmbe_at_takeoff_gs_kt"]


def test_the_ground_cooling_needed_brings_the_reading_to_the_limit():
    """The wait the best-estimate turnaround asks for is the one after which the sensor's reading
    from the takeoff on (its peak to come, the taxi-out's heat in it) is the limit: a turnaround of
    that length is judged at it (to the soak's step), a longer one below it, a shorter one above."""
    limit = 200.0
    need = _network_turnaround(takeoff_limit_c=limit).summary["ground_cooling_needed_min"]
    assert need is not None and need > 30.0
    at = _network_turnaround(takeoff_limit_c=limit, turnaround_min=need).summary
    assert at["judged_temp_at_takeoff_c"] == pytest.approx(limit, abs=0.5)
    assert at["indicated_temp_at_takeoff_c"] <= at["judged_temp_at_takeoff_c"]
    assert _network_turnaround(takeoff_limit_c=limit, turnaround_min=need + 10).summary["below_limit_at_takeoff"]
    assert not _network_turnaround(takeoff_limit_c=limit, turnaround_min=need - 10).summary["below_limit_at_takeoff"]


def test_a_reading_that_still_rises_is_waited_out():
    """The sensor lags the stack: right after a heavy landing it reads below a limit it passes a few
    minutes later. The limit judges the reading's peak to come, and the wait asked for is after it:
    no turnaround shorter than the wait is below the limit or fit, whatever the reading at the
    takeoff; one as long is."""
    kw = dict(taxi_stops_in=0, taxi_stops_out=0, takeoff_limit_c=150.0, brakes_on_gs_kt=120.0)
    s = _network_turnaround(turnaround_min=0.0, **kw).summary
    assert s["indicated_temp_at_takeoff_c"] < 150.0 < s["judged_temp_at_takeoff_c"]      # not yet warm
    assert not s["below_limit_at_takeoff"] and not s["fit_for_takeoff"] and s["v1_within_vmbe"]
    need = s["ground_cooling_needed_min"]
    assert need > 20.0
    for m in (5.0, 15.0, need - 5.0):
        r = _network_turnaround(turnaround_min=m, **kw).summary
        assert not r["below_limit_at_takeoff"] and not r["fit_for_takeoff"], m
    assert _network_turnaround(turnaround_min=need + 0.1, **kw).summary["fit_for_takeoff"]


def test_the_plugs_after_the_landing_take_the_taxi_in_stops():
    """The fuse plugs' check after the landing soaks the brake as it is at the gate, its taxi-in
    stops' heat in it: its peak is never below what the plug reaches in the turnaround's own
    history (the network's, every node in it) until the taxi-out; the default limit is the file's dispatch
    limit where the set has one (the B737-800's 192.1 C reading), else the A320 FCTM's 150 C."""
    r = _network_turnaround(turnaround_min=20.0)
    s, h = r.summary, r.history
    assert {"housing_temp_c", "wheel_temp_c", "fuse_plug_temp_c", "indicated_temp_c"} <= set(h.columns)
    to_the_taxi_out = h[h.time_s <= s["turnaround_end_s"]]        # (the taxi-out's stops add their own heat)
    assert s["fuse_plug_peak_after_landing_c"] >= to_the_taxi_out["fuse_plug_temp_c"].max() - 1e-6
    assert to_the_taxi_out["fuse_plug_temp_c"].max() > h[h.event == "landing"].fuse_plug_temp_c.iloc[0] + 20.0
    assert s["indicated_temp_at_takeoff_c"] == pytest.approx(h[h.event == "taxi-out"].indicated_temp_c.iloc[-1],
                                                             rel=1e-12)
    assert s["takeoff_limit_c"] == pytest.approx(192.1, abs=1e-9)
    assert _network_turnaround(physics="paper").summary["takeoff_limit_c"] == 150.0


def test_a_turnaround_draws_its_history(tmp_path):
    """r.plot() draws the temperatures through the sequence: the stack's line holds the history's
    values, the network's nodes beside it, the takeoff limit on what it judges."""
    r = _network_turnaround()
    fig = r.plot(tmp_path / "t.png")
    ax = fig.axes[0]
    lines = {ln.get_label(): ln for ln in ax.get_lines()}
    assert {"heat stack", "indicated", "fuse plug", "takeoff limit on the reading"} <= set(lines)
    assert list(lines["heat stack"].get_ydata()) == list(r.history["brake_temp_c"])
    assert (tmp_path / "t.png").stat().st_size > 10_000


def test_worn_brakes_run_the_network_turnaround_hotter():
    """Fully worn heat sinks take the same landing's heat hotter (less mass): a higher stack after
    the landing and at the takeoff, and less available energy there, so a lower V_MBE."""
    new, worn = (_network_turnaround(wear=w).summary for w in (0.0, 1.0))
    assert worn["peak_brake_temp_after_landing_c"] > new["peak_brake_temp_after_landing_c"] + 50.0
    assert worn["brake_temp_at_takeoff_c"] > new["brake_temp_at_takeoff_c"]
    assert worn["available_energy_at_takeoff_j"] < new["available_energy_at_takeoff_j"]
    assert worn["vmbe_at_takeoff_gs_kt"] < new["vmbe_at_takeoff_gs_kt"]


def test_the_wait_until_fit_makes_the_turnaround_fit():
    """The ground wait until fit is the longer of the limit's and V_MBE's: worn brakes and a fast V1
    need V_MBE's, longer than the limit's; a turnaround of that length is fit (the plugs whole, the
    reading below its limit, V1 within V_MBE), a minute shorter is not, in either physics set."""
    kw = dict(landing_mass_kg=62_000.0, takeoff_mass_kg=70_000.0, brakes_on_gs_kt=152.0, taxi_stops_in=0,
              taxi_stops_out=0, wear=1.0)
    for physics in ("best-estimate", "paper"):
        s = _network_turnaround(turnaround_min=35.0, physics=physics, **kw).summary
        fit = s["ground_cooling_until_fit_min"]
        assert fit >= s["ground_cooling_needed_min"]
        if physics == "best-estimate":
            assert fit > s["ground_cooling_needed_min"] + 5.0          # V_MBE's wait, the longer
        assert _network_turnaround(turnaround_min=fit + 0.1, physics=physics, **kw).summary["fit_for_takeoff"]
        late = _network_turnaround(turnaround_min=fit - 1.0, physics=physics, **kw).summary
        assert not late["fit_for_takeoff"]


def test_a_plug_that_peaks_in_a_long_taxi_in_counts():
    """A plug that peaks during a long taxi-in (a hundred stops on a hot day, worn brakes) is
    reported at that peak after the landing, not at the lower one of its soak from the gate."""
    r = _network_turnaround(landing_mass_kg=66_000.0, touchdown_kias=165.0, takeoff_mass_kg=70_000.0,
                            brakes_on_gs_kt=130.0, turnaround_min=10.0, taxi_stops_in=100, wear=1.0, oat_c=45.0)
    s, h = r.summary, r.history
    gate = h[h.event == "turnaround"].time_s.iloc[0]
    assert s["fuse_plug_peak_after_landing_c"] == pytest.approx(h[h.time_s < gate].fuse_plug_temp_c.max(), rel=1e-12)


def test_the_reading_at_the_takeoff_on_the_737ng_display():
    """The B737-800's reading at the takeoff on its BTMS display: the 737NG's scale, 0.0 to 9.9 over
    100 to 1,200 F, linear; none for an airplane without a display scale (the A320's file)."""
    s = _network_turnaround().summary
    f = s["indicated_temp_at_takeoff_c"] * 9.0 / 5.0 + 32.0
    # (the file gives the scale's ends in C to a hundredth: 37.78 and 648.89 C)
    assert s["indicated_btms_at_takeoff"] == pytest.approx((f - 100.0) * 9.9 / 1100.0, abs=2e-4)
    import brake_model as bm
    a320 = bm.turnaround("A320", landing_mass_kg=58_000.0, takeoff_mass_kg=66_000.0, brakes_on_gs_kt=140.0).summary
    assert a320["indicated_btms_at_takeoff"] is None
