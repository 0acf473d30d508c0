"""Full-flight-dynamics RTO: JSBSim coupled to the brake model every step (issue 4)."""
from helpers import fig7_config, rto_conditions
import dataclasses
import json
import subprocess
import sys

import numpy as np
import pytest

jsbsim = pytest.importorskip("jsbsim")

from brake_model.solvers.stop import run_stop  # noqa: E402
from brake_model.errors import ParameterError, SolverError  # noqa: E402
from brake_model.scenarios import rto_procedure  # noqa: E402
from brake_model.hosts.jsbsim import RtoConditions, run_rto  # noqa: E402
from brake_model.units import KT, PSI  # noqa: E402

pytestmark = pytest.mark.jsbsim


@pytest.fixture(scope="module")
def rto(b737):
    return run_rto(b737, rto_conditions(mass=68_000.0, v1=150 * KT, vef=145 * KT))


def test_default_rto_stops(rto):
    s, h = rto.summary, rto.history
    assert s["final_ground_speed_kt"] < 0.5                    # the stop criterion
    assert h["ground_speed_mps"].iloc[-1] < 1.0 * KT           # the last recorded step, just before it
    assert s["max_ground_speed_kt"] >= s["brakes_on_gs_kt"]
    assert 1500 < s["accelerate_stop_distance_m"] < 3500
    assert 300 < s["braking_distance_m"] < 1200
    assert len(s["brake_energy_per_brake_j"]) == 4 and min(s["brake_energy_per_brake_j"]) > 1e7
    assert s["peak_brake_temp_c"] > 300
    # the history's units: CAS in knots agrees with the ground speed at sea level in still air
    assert 150.0 <= s["brakes_on_speed_kcas"] < 152.0
    fast = h["ground_speed_mps"] > 30 * KT
    assert np.allclose(h["cas_mps"][fast], h["ground_speed_mps"][fast], rtol=0.03)
    assert np.allclose(np.diff(h["time_s"]), 1 / 120)
    assert h["pressure_cmd_pa"].max() == pytest.approx(3000.0 * PSI, rel=1e-6)


def test_the_allowance_is_two_seconds_at_v1_and_the_summary_is_the_stops(rto):
    """14 CFR 25.109(a): the distance plus 2 s at V1's ground speed (the brakes on at V1 here, so
    V1's ground speed is the brakes-on one); the distances are where the stop ended, before the
    parking brake's hold, in which the airplane creeps."""
    s, h = rto.summary, rto.history
    assert s["v1_time_s"] == s["brakes_on_time_s"]
    assert s["accelerate_stop_distance_with_allowance_m"] - s["accelerate_stop_distance_m"] == pytest.approx(
        2.0 * s["brakes_on_gs_kt"] * KT, rel=1e-12)
    # the stop is one step past the last recorded one: at most that step's travel ahead of it
    ahead = s["accelerate_stop_distance_m"] - h["position_m"].iloc[-1]
    assert 0.0 <= ahead <= h["ground_speed_mps"].iloc[-1] / 120.0


def test_held_by_the_brakes_after_the_stop(rto):
    # the RTO ends below 0.5 kt; the brakes then hold the airplane against the idle thrust for 3 s
    assert rto.summary["hold_max_ground_speed_kt"] < 0.5


def test_wet_runway_stops_longer(b737, rto):
    wet = run_rto(b737, rto_conditions(mass=68_000.0, v1=150 * KT, vef=145 * KT, surface="wet")).summary
    assert wet["braking_distance_m"] > 1.15 * rto.summary["braking_distance_m"]
    assert wet["energy_balance_rel_error"] < 0.01


def test_energy_balance(rto):
    # brake heat + tire slip + bearings + drag + rolling - thrust work = energy change of the airplane;
    # the books use JSBSim's own quadrature (Adams-Bashforth 2 on the velocity), so they close to
    # well under 1e-3 (the rectangle rule would give about 1e-3, the plain trapezoid 1.5e-3)
    assert rto.summary["energy_balance_rel_error"] < 1e-3
    s = rto.summary
    assert s["energy_drag_j"] > 0 and s["energy_rolling_j"] > 0 and s["work_thrust_j"] > 0


def test_pilot_keeps_the_centreline(rto):
    # with one engine failed the asymmetric thrust yaws the airplane; rudder and steering hold it
    assert rto.summary["max_lateral_deviation_m"] < 5.0


def test_gear_loads(rto, b737):
    h = rto.history
    m = 68_000.0
    # JSBSim's runway is at the equator of its WGS84 earth: normal gravity there less the centrifugal
    # acceleration of the earth's rotation (omega^2 a) is what the gears and the lift carry
    g_eff = 9.7803253359 - (7.292115e-5) ** 2 * 6_378_137.0
    on = (h["time_s"] > 1.0).to_numpy()
    total = (h["normal_load_nose_n"] + h["normal_load_left_n"] + h["normal_load_right_n"]).to_numpy()
    # JSBSim's gear are springs: the airframe heaves and pitches on them (when the brakes bite, when
    # the spoilers deploy); the vertical balance closes with the airframe's vertical inertia
    a_z = np.gradient(h["vertical_speed_mps"].to_numpy(), 1 / 120)
    residual = (total + h["lift_n"].to_numpy() - m * g_eff - m * a_z) / (m * g_eff)
    assert np.percentile(np.abs(residual[on]), 99) < 3e-3
    assert np.abs(residual[on]).max() < 1e-2
    braking = h["braking_force_left_n"] > 5e4
    mains = (h["normal_load_left_n"] + h["normal_load_right_n"])
    assert mains[braking].iloc[-1] > mains[braking].iloc[0]      # the main-gear load rises under braking


def test_engine_failure_and_spoilers(rto):
    h, s = rto.history, rto.summary
    t_fail = s["engine_failure_time_s"]
    before = h[(h["time_s"] < t_fail) & (h["time_s"] > t_fail - 1)]
    after = h[(h["time_s"] > t_fail + 3)]
    assert before["thrust_0_n"].mean() > 50_000
    assert after["thrust_0_n"].max() < 0.05 * before["thrust_0_n"].mean()   # the engine really stopped
    assert h["spoiler_position_norm"].iloc[-1] > 0.99
    deployed = h[h["spoiler_position_norm"] > 0.99]
    pre = h[(h["spoiler_position_norm"] < 0.01) & (h["time_s"] > t_fail)]
    # lift coefficient falls when the spoilers are out (compare lift per dynamic pressure ~ v^2)
    cl_pre = (pre["lift_n"] / pre["ground_speed_mps"] ** 2).iloc[-1]
    cl_dep = (deployed["lift_n"] / deployed["ground_speed_mps"] ** 2).iloc[0]
    assert cl_pre > 0 and cl_dep < 0.7 * cl_pre


def test_jsbsim_and_point_mass_agree_on_brake_energy(rto, b737):
    s = rto.summary
    pm = run_stop(b737, 68_000.0, s["brakes_on_gs_kt"] * KT, fig7_config(braking="max-manual",
                  initial_temp=100.0 + 273.15, ambient=288.15)).summary
    assert s["energy_brakes_j"] == pytest.approx(pm["energy_brakes_j"], rel=0.05)


def test_two_parallel_processes():
    code = ("import json; from brake_model.params import load_aircraft; from brake_model.hosts.jsbsim import "
            "run_rto, RtoConditions; r = run_rto(load_aircraft('B737-400'), RtoConditions(mass=60000.0, "
            "v1=70.0, start_speed=60.0, brake_temp=373.15, alpha=100.0)); "
            "print(json.dumps({'d': r.summary['braking_distance_m']}))")
    procs = [subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
             for _ in range(2)]
    outs = [p.communicate(timeout=120) for p in procs]
    for p, (_, err) in zip(procs, outs):
        assert p.returncode == 0, err
        assert "Could not bind" not in err
    d = [json.loads(o.strip().splitlines()[-1])["d"] for o, _ in outs]
    assert d[0] == pytest.approx(d[1], rel=1e-12)


def test_bad_input(b737):
    short = dataclasses.replace(rto_procedure(), time_limit=20.0)
    with pytest.raises(SolverError, match="did not reach V1"):
        run_rto(b737, rto_conditions(mass=68_000.0, v1=125.0, procedure=short))
    with pytest.raises(ParameterError, match="vef"):
        run_rto(b737, rto_conditions(mass=68_000.0, v1=70.0, vef=75.0))
    with pytest.raises(ParameterError, match="more than 1.5 x the MSTOW"):
        run_rto(b737, rto_conditions(mass=150_000.0, v1=70.0))


def test_cli_rto(tmp_path):
    r = subprocess.run([sys.executable, "-m", "brake_model", "rto", "--aircraft", "B737-400", "--mass-kg", "60000",
                        "--v1-kcas", "130", "--start-speed-kcas", "120", "--json", "--history", str(tmp_path / "h.csv")],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    for k in ("accelerate_stop_distance_m", "braking_distance_m", "stop_time_s", "max_ground_speed_kt",
              "brakes_on_speed_kcas", "brake_energy_per_brake_j", "peak_brake_temp_c", "fuse_plug_margin_j",
              "energy_balance_rel_error", "wall_time_s"):
        assert k in out
    assert out["accelerate_stop_distance_m"] is None
    r = subprocess.run([sys.executable, "-m", "brake_model", "rto", "--aircraft", "A380", "--mass-kg", "6e4",
                        "--v1-kcas", "130"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and r.stderr.count("\n") == 1


def test_reverse_thrust_cg_and_fuel(b737):
    base = dict(mass=62_000.0, v1=70.0, start_speed=65.0)
    ref = run_rto(b737, rto_conditions(**base))
    rev = run_rto(b737, rto_conditions(reverse_thrust=True, **base))
    # reversers take part of the energy: a shorter stop and less brake energy
    assert rev.summary["braking_distance_m"] < ref.summary["braking_distance_m"]
    assert rev.summary["energy_brakes_j"] < ref.summary["energy_brakes_j"]
    assert rev.history["thrust_n"].min() < -10_000            # thrust really reverses
    assert rev.summary["energy_balance_rel_error"] < 0.01
    # the CG set per run: the static main-gear share follows it (the loads at rest, the first step)
    for share in (0.88, 0.94):
        h = run_rto(b737, rto_conditions(main_gear_share=share, fuel=8_000.0, mass=62_000.0, v1=40.0)).history
        mains = h["normal_load_left_n"].iloc[0] + h["normal_load_right_n"].iloc[0]
        total = mains + h["normal_load_nose_n"].iloc[0]
        assert mains / total == pytest.approx(share, abs=0.002)
    with pytest.raises(ParameterError, match="fuel"):
        run_rto(b737, rto_conditions(fuel=70_000.0, **base))


def test_summary_only_run_is_the_same_stop(b737, rto):
    """A run without the history (the brake units catch up at brakes-on) gives the same stop."""
    lean = run_rto(b737, rto_conditions(mass=68_000.0, v1=150 * KT, vef=145 * KT, history=False)).summary
    full = rto.summary
    for k in ("accelerate_stop_distance_m", "braking_distance_m", "stop_time_s", "peak_brake_temp_c",
              "energy_brakes_j", "max_ground_speed_kt"):
        assert lean[k] == pytest.approx(full[k], rel=1e-6), k
    # at brakes-on the wheels of the lean run roll free at that speed, those of the full run still
    # lag a little behind the accelerating airplane (I dw/dt): the tire-slip energy of the first
    # milliseconds differs by that, about 1e-4 of a wheel's slip
    assert lean["energy_tire_slip_j"] == pytest.approx(full["energy_tire_slip_j"], rel=2e-5)
    assert lean["energy_balance_rel_error"] < 1e-3


def test_rolls_straight_until_the_pilot_steers(b737):
    """The pilot steers from the engine failure or V1: before, the thrust is symmetric and the
    airplane rolls straight (the offset, tracked from then on, starts at zero)."""
    s = run_rto(b737, rto_conditions(mass=60_000.0, v1=140 * KT, history=False)).summary
    assert s["max_lateral_deviation_m"] < 0.01


def test_takeoff_roll_carries_the_wheels(b737):
    """On the takeoff roll the free-rolling main wheels take I a / R^2 + tau_f / R each (Eq 2 with
    no brake torque): doubling their inertia and bearing torque delays the engine failure by
    sum dt (n I / (m R^2) + n tau_f / (R m a)) over the roll (first order in the small terms)."""
    cond = rto_conditions(mass=68_000.0, v1=140 * KT, vef=135 * KT)
    base = run_rto(b737, cond)
    wh = b737.wheel
    heavy = dataclasses.replace(b737, wheel=dataclasses.replace(wh, inertia=2 * wh.inertia,
                                                                bearing_torque=2 * wh.bearing_torque))
    late = run_rto(heavy, dataclasses.replace(cond, history=False)).summary
    h = base.history
    t_fail = base.summary["engine_failure_time_s"]
    roll = h[(h["time_s"] < t_fail) & (h["time_s"] > 1.0)]
    accel = -roll["decel_mps2"].to_numpy()
    n, m, R = b737.airplane.braked_wheels, 68_000.0, b737.tire.dynamic_radius
    dt = roll["time_s"].diff().median()
    predicted = float(np.sum(dt * (n * wh.inertia / (m * R ** 2) + n * wh.bearing_torque / (R * m * accel))))
    predicted += 1.0 * n * wh.inertia / (m * R ** 2)      # the first second, at the same added mass
    delay = late["engine_failure_time_s"] - t_fail
    assert predicted > 0.1                              # the effect is many steps
    assert delay == pytest.approx(predicted, rel=0.08)


def test_reused_instance_gives_the_fresh_run(b737):
    """A sweep worker reuses the loaded airplane: a run after others (an engine failure, reverse
    thrust, wind, a hot day, the autobrake; a start at speed) is the run on a freshly loaded one."""
    from brake_model.hosts.jsbsim import clear_instances
    case = rto_conditions(mass=60_000.0, v1=140 * KT, vef=136 * KT, history=False)
    other = rto_conditions(mass=66_000.0, v1=150 * KT, vef=150 * KT, reverse_thrust=True, headwind=8 * KT,
                           oat=310.0, braking="autobrake", fuel=9_000.0, history=False)
    clear_instances()
    fresh = run_rto(b737, case).summary
    run_rto(b737, other)
    run_rto(b737, rto_conditions(mass=62_000.0, v1=70.0, start_speed=65.0, history=False))
    reused = run_rto(b737, case).summary
    clear_instances()
    for k, v in fresh.items():
        if k != "wall_time_s" and isinstance(v, float):
            assert reused[k] == pytest.approx(v, rel=1e-9, abs=1e-12), k


def test_command_line_rto_runs_the_plain_kernel_to_the_same_numbers(b737):
    """`brake-model rto` runs its brake kernel as plain Python (one run: cheaper than loading numba);
    it is the same source, so the numbers are those of the compiled kernel in this process."""
    r = subprocess.run([sys.executable, "-m", "brake_model", "rto", "--aircraft", "B737-400", "--mass-kg", "60000",
                        "--v1-kcas", "120", "--vef-kcas", "116", "--physics", "paper", "--json"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    cli = json.loads(r.stdout)
    from brake_model.hosts.jsbsim import clear_instances
    from brake_model.scenarios import thermal_conditions
    clear_instances()          # a freshly loaded host, as the command line's (the kernels are compared)
    own = run_rto(b737, RtoConditions(mass=60_000.0, v1=120 * KT, vef=116 * KT, brake_temp=373.15,
                                      alpha=thermal_conditions("figure7").alpha, history=False)).summary
    for k in ("accelerate_stop_distance_m", "peak_brake_temp_c", "energy_brakes_j", "energy_tire_slip_j"):
        assert cli[k] == pytest.approx(own[k], rel=1e-12), k


def test_the_bearing_smoothing_is_reported_where_it_acts():
    """wheel.friction_smoothing_speed_radps smooths the bearing's Coulomb friction of the wheels
    rolling free (the takeoff roll); the brake units take it set-valued. A JSBSim landing braked
    from the touchdown never rolls free: the field is listed unused there, and no value of it
    changes the landing; an RTO rolls free to V1: the field is used, and a change moves the RTO."""
    import brake_model.api as api
    from brake_model.params import load_aircraft
    ac = load_aircraft("B737-400", physics="best-estimate")
    key = "wheel.friction_smoothing_speed_radps"
    smoother = ac.replace({key: 1.0})        # the top of its range (the file's is 0.05 rad/s)

    def results(s: dict) -> dict:
        return {k: v for k, v in s.items() if k not in ("unused_parameters", "wall_time_s")}
    land = api.landing(ac, mass_kg=55000, touchdown_kias=135).summary
    assert key in land["unused_parameters"]
    assert results(api.landing(smoother, mass_kg=55000, touchdown_kias=135).summary) == results(land)
    rto = api.rto(ac, mass_kg=60000, v1_kcas=130).summary
    assert key not in rto["unused_parameters"]
    assert api.rto(smoother, mass_kg=60000, v1_kcas=130).summary["accelerate_stop_distance_m"] != \
        rto["accelerate_stop_distance_m"]


@pytest.mark.parametrize("pressure_altitude_ft, oat_c", [(0.0, 15.0), (10_000.0, 50.0), (5_000.0, -20.0),
                                                          (-1_000.0, 45.0), (14_000.0, None)])
def test_the_host_runway_has_the_requested_air(pressure_altitude_ft, oat_c):
    """JSBSim's standard atmosphere moves the pressure at an elevation with its temperature bias
    (at 10,000 ft on a 50 C day by 1,600 ft of pressure altitude): the host's runway is placed
    where its pressure is ISA's at the pressure altitude and its temperature the OAT."""
    from brake_model.hosts.jsbsim.run import host_atmosphere
    from brake_model.laws.atmosphere import isa_pressure, isa_temperature
    from brake_model.units import FT, ZERO_C
    fdm = jsbsim.FGFDMExec(None)
    fdm.set_debug_level(0)
    fdm.load_model("737")
    h_p = pressure_altitude_ft * FT
    oat = None if oat_c is None else oat_c + ZERO_C
    elevation_ft, bias_r = host_atmosphere(h_p, oat)
    fdm["ic/terrain-elevation-ft"] = elevation_ft
    fdm["ic/h-agl-ft"] = 0.0
    fdm["atmosphere/delta-T"] = bias_r
    fdm["ic/vc-kts"] = 0.0
    fdm.run_ic()
    assert fdm["atmosphere/P-psf"] * 47.880258888889 == pytest.approx(float(isa_pressure(h_p)), rel=2e-5)
    want = float(isa_temperature(h_p)) if oat is None else oat
    assert fdm["atmosphere/T-R"] / 1.8 == pytest.approx(want, abs=1e-6)
