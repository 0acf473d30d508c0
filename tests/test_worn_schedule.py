"""The cooling schedule for worn brakes (``--wear``, ``wear=``): every stop, the cooling minutes, the
no-special-procedure limit and the melt zone take the worn heat sink, equal to the heat-soak
components at that wear; less heat sink makes every temperature higher and every limit lower;
the best-estimate caution zone stays the fully worn brake's; the wear is recorded in the summary,
the title and each CSV's leading columns; a wear outside [0, 1] is refused in one line."""
from __future__ import annotations

import subprocess
import sys

import pandas as pd
import pytest

import brake_model as bm
from brake_model.apps.landing import Landing, run_point_mass
from brake_model.errors import BrakeModelError
from brake_model.scenarios import schedule_grid
from brake_model.solvers import heat_soak as hs
from brake_model.units import KT, MFTLB, ZERO_C

GRID = {"oat_c": [15], "pressure_altitude_ft": [0], "brakes_on_kias": [120, 140], "mass_points": 2,
        "cooling_energy_mftlb": [14.5, 18, 22, 26, 30]}
WEARS = (0.0, 0.5, 1.0)


@pytest.fixture(scope="module")
def schedules():
    return {w: bm.cooling_schedule("B737-800", grid=dict(GRID), adjusted=False, wear=w) for w in WEARS}


def test_the_zones_are_the_heat_soak_s_at_the_wear(schedules):
    """The melt zone and the no-special-procedure limit equal the heat-soak components' lowest
    energies at that wear (the heat over the reference stops' heat share), to round-off."""
    ac = bm.load_aircraft("B737-800", physics="best-estimate")
    g = schedule_grid()
    ground = [hs.ground_phase(g.soak_time, g.ground_oat, g.ground_pressure_altitude)]
    for w, r in schedules.items():
        s = r.summary
        share = s["reference_energy"]["heat_share"]
        melt = hs.lowest_melting_energy(ac, ground, g.ground_oat, wear=w)
        nsp = hs.lowest_energy_reaching(ac, ground, g.ground_oat, hs.I, ac.wheel_thermal.dispatch_limit, wear=w)
        assert s["fuse_plug_melt_from_mftlb"] == pytest.approx(melt / share / MFTLB, rel=1e-12)
        assert s["no_special_procedure_max_mftlb"] == pytest.approx(nsp / share / MFTLB, rel=1e-12)
        # the caution zone covers every brake the schedule is used for: the fully worn one's, any wear
        hot = [hs.ground_phase(g.soak_time, g.worst_oat, g.ground_pressure_altitude)]
        caution = hs.lowest_melting_energy(ac, hot, g.worst_oat, wear=1.0)
        assert s["caution_zone_mftlb"][0] == pytest.approx(caution / share / MFTLB, rel=1e-12)


def test_the_stops_are_made_with_the_worn_brakes(schedules):
    """A reference cell is the RTO of brakes at the schedule's wear (its heat sink's temperature
    drives the friction's fade), to round-off."""
    ac = bm.load_aircraft("B737-800", physics="best-estimate")
    ref = schedules[1.0].summary["reference_energy"]
    m, v = ref["mass_kg"][1], ref["brakes_on_kias"][1] * KT
    stop = run_point_mass(ac, Landing(mass=m, touchdown_cas=v, braking="rto-max-manual", oat=15 + ZERO_C,
                                      wear=1.0, soak=False))
    assert ref["energy_mftlb"][1][0][0][1] == pytest.approx(stop["brake_energy_worst_brake_mftlb"], rel=1e-12)


def test_less_heat_sink_is_hotter_and_its_limits_lower(schedules):
    """A worn heat sink has less mass: the same event heats it more, so its indicated peak is
    higher after every energy and each limit comes at a lower energy (Boeing Aero: worn brakes run
    up to 30 % hotter)."""
    s = [schedules[w].summary for w in WEARS]
    for key in ("no_special_procedure_max_mftlb", "fuse_plug_melt_from_mftlb"):
        assert s[0][key] > s[1][key] > s[2][key], key
    for a, b in zip(s, s[1:]):
        for pa, pb in zip(a["cooling"]["indicated_peak_c"], b["cooling"]["indicated_peak_c"]):
            if pa is not None and pb is not None:
                assert pb > pa
    # an event the new brake needs no wait after needs one when the brake is worn
    new, worn = s[0]["cooling"], s[2]["cooling"]
    e = [k for k, x in enumerate(new["energy_mftlb"]) if s[2]["no_special_procedure_max_mftlb"] < x
         < s[0]["no_special_procedure_max_mftlb"]]
    assert e and all(new["ground_min"][k] == 0.0 < worn["ground_min"][k] for k in e)


def test_the_paper_set_s_caution_zone_takes_the_schedule_s_wear():
    """The paper set's caution zone is the melt energy of its own brake on the hottest day: at the
    schedule's wear."""
    ac = bm.load_aircraft("B737-800", physics="paper")
    r = bm.cooling_schedule("B737-800", grid=dict(GRID), adjusted=False, wear=0.5, physics="paper")
    g = schedule_grid()
    hot = [hs.ground_phase(g.soak_time, g.worst_oat, g.ground_pressure_altitude)]
    share = r.summary["reference_energy"]["heat_share"]
    caution = hs.lowest_melting_energy(ac, hot, g.worst_oat, wear=0.5)
    assert r.summary["caution_zone_mftlb"][0] == pytest.approx(caution / share / MFTLB, rel=1e-12)


def test_the_wear_is_recorded(schedules, tmp_path):
    r = schedules[0.5]
    assert r.summary["conditions"]["wear"] == 0.5 and r.summary["inputs"]["wear"] == 0.5
    assert "brakes 50 % worn" in r.title and "new brakes" in schedules[0.0].title
    r.write(tmp_path)
    for name in ("reference_energy", "cooling"):
        df = pd.read_csv(tmp_path / f"{name}.csv")
        assert list(df.columns[:5]) == ["aircraft", "physics", "model", "wear", "brake_model_version"]
        assert (df["wear"] == 0.5).all()
    assert all(df.attrs["wear"] == 0.5 for df in r.tables().values())
    assert "brakes 50 % worn" in (tmp_path / "cooling_schedule.html").read_text()


def test_a_worn_schedule_goes_to_a_folder_of_its_own(tmp_path):
    """Without --out a worn brakes' schedule is written beside the new brakes', not over it."""
    grid = tmp_path / "grid.toml"
    grid.write_text("".join(f"{k} = {v!r}\n" for k, v in GRID.items()))
    for wear in ("0", "1"):
        p = subprocess.run([sys.executable, "-m", "brake_model", "cooling-schedule", "--aircraft", "B737-800",
                            "--grid", str(grid), "--wear", wear], capture_output=True, text=True, cwd=tmp_path)
        assert p.returncode == 0, p.stderr
    new = pd.read_csv(tmp_path / "out/cooling-schedule/B737-800/cooling.csv")
    worn = pd.read_csv(tmp_path / "out/cooling-schedule/B737-800-wear-1/cooling.csv")
    assert (new["wear"] == 0).all() and (worn["wear"] == 1).all()


@pytest.mark.parametrize("wear", [-0.1, 1.5, float("nan"), "half"])
def test_a_wear_outside_zero_to_one_is_refused_in_one_line(wear):
    with pytest.raises(BrakeModelError) as e:
        bm.cooling_schedule("B737-800", grid=dict(GRID), adjusted=False, wear=wear)
    assert "wear" in str(e.value) and "\n" not in str(e.value)


def test_the_command_line_refuses_a_wear_in_one_line():
    p = subprocess.run([sys.executable, "-m", "brake_model", "cooling-schedule", "--aircraft", "B737-800",
                        "--wear", "1.2"], capture_output=True, text=True)
    assert p.returncode == 2 and p.stderr.count("\n") == 1 and "--wear" in p.stderr and "[0, 1]" in p.stderr


def test_the_worker_processes_make_the_worn_stops(schedules):
    """On two local Dask workers the worn schedule's stops are the worn brakes' (the workers load
    the parameter set themselves; the wear travels with each stop): the same tables as in one
    process."""
    r = bm.cooling_schedule("B737-800", grid=dict(GRID), adjusted=False, wear=1.0, workers=2).summary
    one = schedules[1.0].summary
    assert r["reference_energy"]["energy_mftlb"] == one["reference_energy"]["energy_mftlb"]
    assert r["fuse_plug_melt_from_mftlb"] == one["fuse_plug_melt_from_mftlb"]
