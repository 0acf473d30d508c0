"""The cooling schedule on a grid of one's own (``--grid FILE.toml``, ``grid=``): the given keys
replace the shipped grid's, the rest stay, the schedule records what changed, and every bad key or
value is refused in one line."""
from __future__ import annotations

import subprocess
import sys

import pytest

import brake_model as bm
from brake_model.errors import BrakeModelError, ParameterError
from brake_model.scenarios import schedule_grid

SMALL = {"oat_c": [0, 30], "pressure_altitude_ft": [0], "brakes_on_kias": [110, 140], "mass_points": 2,
         "cooling_energy_mftlb": [20, 30]}


def _toml(d: dict) -> str:
    return "".join(f"{k} = {v!r}\n" for k, v in d.items())


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    path = tmp_path_factory.mktemp("grid") / "small.toml"
    path.write_text(_toml(SMALL))
    return path, bm.cooling_schedule("B737-800", grid=str(path), adjusted=False)


def test_the_given_keys_replace_the_shipped_ones(small):
    path, r = small
    s, shipped = r.summary, schedule_grid()
    ref = s["reference_energy"]
    assert ref["oat_c"] == SMALL["oat_c"] and ref["pressure_altitude_ft"] == SMALL["pressure_altitude_ft"]
    assert ref["brakes_on_kias"] == SMALL["brakes_on_kias"] and len(ref["mass_kg"]) == 2
    assert s["cooling"]["energy_mftlb"] == SMALL["cooling_energy_mftlb"]
    # a key not given stays the shipped grid's
    assert s["conditions"]["soak_time_min"] == pytest.approx(shipped.soak_time / 60.0, rel=1e-12)
    assert s["conditions"]["hottest_day_c"] == pytest.approx(shipped.worst_oat - 273.15, rel=1e-12)
    assert f"changed by {path.name}: " + ", ".join(SMALL) in s["conditions"]["grid"]
    assert s["inputs"]["grid"] == str(path)


def test_a_hotter_day_and_a_faster_stop_take_more_energy(small):
    """The same RTO on the hotter day (a higher true airspeed at the same KIAS) and from the faster
    brakes-on speed puts more energy in the brakes."""
    v = small[1].summary["reference_energy"]["energy_mftlb"]       # [mass][oat][altitude][speed]
    for m in range(2):
        assert v[m][1][0][0] > v[m][0][0][0] and v[m][1][0][1] > v[m][0][0][1]
        assert v[m][0][0][1] > v[m][0][0][0]
    assert v[1][0][0][0] > v[0][0][0][0]                           # and the heavier airplane


def test_a_dict_is_the_same_grid_as_its_file(small):
    a = small[1].summary
    b = bm.cooling_schedule("B737-800", grid=dict(SMALL), adjusted=False).summary
    assert b["reference_energy"]["energy_mftlb"] == a["reference_energy"]["energy_mftlb"]
    assert b["cooling"] == a["cooling"]
    assert "changed by the caller" in b["conditions"]["grid"]


@pytest.mark.parametrize("change, message", [
    ({"oatc": 1}, "grid.oatc is not a keyword of the schedule grid: did you mean oat_c?"),
    ({"oat_c": [20, 10]}, r"grid.oat_c = \[20, 10\]: expected a strictly rising list \(a table's axis, in C\)"),
    ({"oat_c": [0, 70]}, r"grid.oat_c = 70 C is outside \[-60, 60\] C"),
    ({"oat_c": []}, r"grid.oat_c = \[\]: expected a list of 1 to 16 numbers in \[-60, 60\] C"),
    ({"mass_points": 2.5}, r"grid.mass_points = 2.5: expected a whole number in \[2, 40\]"),
    ({"soak_time_min": "long"}, r"grid.soak_time_min = 'long': expected a number in \[30, 1440\] min"),
    ({"worst_oat_c": float("nan")}, r"grid.worst_oat_c = nan C is invalid"),
    ({"touchdown_below_vref_kt": [5, 5]}, r"expected a list of different numbers \(in kt\)"),
    ({}, "at least one of the grid's keys"),
    (7, "expected None, a dict of the schedule grid's keys or a .toml file's path"),
    ("grid.txt", "expected a .toml file"),
])
def test_a_bad_grid_is_refused_in_one_line(change, message):
    with pytest.raises(ParameterError, match=message) as e:
        bm.cooling_schedule("B737-800", grid=change, adjusted=False)
    assert "\n" not in str(e.value)


def test_the_command_line_refuses_a_bad_grid_file_in_one_line(tmp_path):
    for text, message in (("oat_c = [10, 5]\n", "oat_c = [10, 5]: expected a strictly rising list"),
                          ("oat_c = [10\n", "not valid TOML"), ("zzz = 1\n", "zzz is not a keyword of the schedule grid")):
        f = tmp_path / "g.toml"
        f.write_text(text)
        r = subprocess.run([sys.executable, "-m", "brake_model", "cooling-schedule", "--aircraft", "B737-800", "--grid",
                            str(f)], capture_output=True, text=True, timeout=120)
        assert r.returncode == 2 and r.stderr.count("\n") == 1 and message in r.stderr, r.stderr
    r = subprocess.run([sys.executable, "-m", "brake_model", "cooling-schedule", "--aircraft", "B737-800", "--grid",
                        str(tmp_path / "none.toml")], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "--grid = " in r.stderr and "no such file" in r.stderr


def test_the_errors_are_the_package_s():
    with pytest.raises(BrakeModelError):
        bm.cooling_schedule("B737-800", grid={"oat_c": "hot"})


def test_the_shipped_grid_passes_its_own_checks():
    """Every key of the shipped table is a key the checks know, and its value lies in their ranges:
    given whole as changes, it makes the shipped grid again."""
    from brake_model.apps.schedule_grid import GRID_KEYS, grid_from
    from brake_model.scenarios import SCHEDULE_KEYS, SCHEDULE_OPTIONAL, _table
    assert set(GRID_KEYS) == set(SCHEDULE_KEYS) | set(SCHEDULE_OPTIONAL)
    shipped = {k: v for k, v in _table("schedule", "cooling", SCHEDULE_KEYS, SCHEDULE_OPTIONAL).items()
               if k in GRID_KEYS}
    again = grid_from(shipped)
    assert again.oat == schedule_grid().oat and again.touchdown_below_vref == schedule_grid().touchdown_below_vref
    assert again.cooling_energy == schedule_grid().cooling_energy and again.soak_time == schedule_grid().soak_time


def test_an_energy_beyond_the_heat_sink_is_a_blank_row(tmp_path):
    """A cooling row far past the melt zone (300 M ft-lb, beyond steel's specific-heat law) has
    no cooling time, as the melt zone's rows have none; a copied [schedule.cooling] header is taken."""
    f = tmp_path / "g.toml"
    f.write_text("[schedule.cooling]\n" + _toml({**SMALL, "cooling_energy_mftlb": [10, 300], "oat_c": [15]}))
    c = bm.cooling_schedule("B737-800", grid=f, adjusted=False).summary["cooling"]
    assert c["energy_mftlb"] == [10, 300] and c["ground_min"][1] is None and c["indicated_peak_c"][1] is None
    assert c["ground_min"][0] is not None
    (tmp_path / "e.toml").write_text("")
    with pytest.raises(ParameterError, match="e.toml': expected a file of at least one of the grid's keys"):
        bm.cooling_schedule("B737-800", grid=tmp_path / "e.toml")


def test_a_high_airport_cools_its_brakes_slower(small):
    """The best-estimate still air cools by free convection, which weakens with the air's density:
    at 8,000 ft every ground wait is longer and the plugs melt from a lower energy; the paper set's
    constant floor does not see the altitude (its minutes and zones are the sea level's)."""
    sea = small[1].summary
    high = bm.cooling_schedule("B737-800", grid={**SMALL, "ground_pressure_altitude_ft": 8000}, adjusted=False).summary
    for a, b in zip(sea["cooling"]["ground_min"], high["cooling"]["ground_min"]):
        assert b > a > 0.0
    assert high["fuse_plug_melt_from_mftlb"] < sea["fuse_plug_melt_from_mftlb"]
    assert "8,000 ft" in high["conditions"]["ground_cooling"]
    paper = {k: bm.cooling_schedule("B737-400", physics="paper", grid={**SMALL, "ground_pressure_altitude_ft": alt},
                                    adjusted=False).summary for k, alt in (("sea", 0), ("high", 8000))}
    assert paper["high"]["cooling"]["ground_min"] == paper["sea"]["cooling"]["ground_min"]
    assert paper["high"]["fuse_plug_melt_from_mftlb"] == paper["sea"]["fuse_plug_melt_from_mftlb"]


@pytest.mark.parametrize("progress", [False, None, True])
def test_progress_takes_a_switch_as_the_other_commands_do(progress, capsys):
    r = bm.cooling_schedule("B737-800", grid={**SMALL, "mass_points": 2, "brakes_on_kias": [120]}, adjusted=False,
                            progress=progress)
    assert r.summary["cooling"]["energy_mftlb"] == SMALL["cooling_energy_mftlb"]


def test_a_progress_that_is_neither_is_refused_in_one_line():
    with pytest.raises(ParameterError, match="progress = 'yes'.*True, False, None or a function"):
        bm.cooling_schedule("B737-800", grid=dict(SMALL), adjusted=False, progress="yes")


def test_the_tables_own_masses():
    """``mass_kg`` names the rows (as the published table's 40-80 t do): the schedule's rows are those
    masses (the B737-800 from its 41.4-t empty mass), heavier ones taking more energy; with lowest_mass_fraction or mass_points beside it, or
    a mass outside the airplane's range, refused in one line."""
    r = bm.cooling_schedule("B737-800", grid={**{k: v for k, v in SMALL.items() if k != "mass_points"},
                                             "mass_kg": [45000, 60000, 79000]}, adjusted=False).summary
    ref = r["reference_energy"]
    assert ref["mass_kg"] == [45000.0, 60000.0, 79000.0]
    v = ref["energy_mftlb"]
    assert v[0][0][0][1] < v[1][0][0][1] < v[2][0][0][1]
    one = bm.cooling_schedule("B737-800", grid={**{k: v for k, v in SMALL.items() if k != "mass_points"},
                                               "mass_kg": [60000]}, adjusted=False).summary
    assert one["reference_energy"]["mass_kg"] == [60000.0]
    assert one["reference_energy"]["energy_mftlb"][0] == v[1]          # the same row as in the three
    with pytest.raises(ParameterError, match="grid.mass_points = 3: expected not given with mass_kg"):
        bm.cooling_schedule("B737-800", grid={"mass_kg": [40000, 60000], "mass_points": 3})
    with pytest.raises(ParameterError, match=r"grid.mass_kg = 500000 kg is outside \["):
        bm.cooling_schedule("B737-800", grid={"mass_kg": [45000, 500000]}, adjusted=False)


def test_a_mass_outside_the_airplane_is_named_as_the_file_names_it(tmp_path):
    """The airplane's own mass range is checked once the airplane is known: the refusal names the
    key as every other refusal of a grid file does (the file, then the key)."""
    path = tmp_path / "heavy.toml"
    path.write_text("mass_kg = [45000, 500000]\n")
    with pytest.raises(ParameterError, match=r"heavy.toml: mass_kg = 500000 kg is outside \[") as e:
        bm.cooling_schedule("B737-800", grid=str(path), adjusted=False)
    assert "\n" not in str(e.value)


def test_a_scenario_folder_whose_hottest_day_is_colder_is_refused_in_one_line(tmp_path):
    """A scenario folder's own grid is held to the relation a grid file is: the caution zone's
    hottest day no colder than the ground cooling's day (else the zone would start above the
    melt zone)."""
    from helpers import coarse_scenarios
    env = coarse_scenarios(tmp_path / "sc", worst_oat_c="10.0")
    p = subprocess.run([sys.executable, "-m", "brake_model", "cooling-schedule", "--aircraft", "B737-800", "--json"],
                       capture_output=True, text=True, env=env)
    assert p.returncode == 2 and p.stderr.count("\n") == 1
    assert "worst_oat_c = 10 C is below ground_oat_c = 15 C" in p.stderr and "paper.toml" in p.stderr


def test_a_scenario_folder_s_grid_value_of_the_wrong_kind_is_refused_in_one_line(tmp_path):
    """A value of the wrong kind in a scenario folder's grid is refused in one line naming the
    file, the table and the key, not a traceback."""
    from helpers import coarse_scenarios
    env = coarse_scenarios(tmp_path / "sc", worst_oat_c='"hot"')
    p = subprocess.run([sys.executable, "-m", "brake_model", "cooling-schedule", "--aircraft", "B737-800", "--json"],
                       capture_output=True, text=True, env=env)
    assert p.returncode == 2 and p.stderr.count("\n") == 1, p.stderr
    assert "[schedule.cooling] worst_oat_c = 'hot': expected a number in [-60, 60] C" in p.stderr
    assert "paper.toml" in p.stderr
    # a command that takes the folder's grid without a grid of its own (the turnaround's gear-down air)
    p = subprocess.run([sys.executable, "-m", "brake_model", "turnaround", "--aircraft", "B737-800",
                        "--landing-mass-kg", "58000", "--takeoff-mass-kg", "66000", "--brakes-on-gs-kt", "150",
                        "--turnaround-cooling", "gear-down"], capture_output=True, text=True, env=env)
    assert p.returncode == 2 and p.stderr.count("\n") == 1 and "worst_oat_c = 'hot' is not a number" in p.stderr


@pytest.mark.parametrize("key, value, words", [("worst_oat_c", "[40]", "worst_oat_c = [40]: expected a number"),
                                               ("oat_c", "20", "oat_c = 20: expected a list of 1 to 16"),
                                               ("mass_points", "[2, 3]", "mass_points = [2, 3]: expected a number"),
                                               ("soak_time_min", "-5", "soak_time_min = -5")])
def test_a_scenario_folder_s_grid_of_the_wrong_form_or_range_is_refused_in_one_line(tmp_path, key, value, words):
    from helpers import coarse_scenarios
    env = coarse_scenarios(tmp_path / "sc", **{key: value})
    p = subprocess.run([sys.executable, "-m", "brake_model", "cooling-schedule", "--aircraft", "B737-800", "--json"],
                       capture_output=True, text=True, env=env)
    assert p.returncode == 2 and p.stderr.count("\n") == 1, p.stderr
    assert words in p.stderr and "paper.toml" in p.stderr and "[schedule.cooling]" in p.stderr


def test_a_data_file_s_keys_are_not_named_as_flags(tmp_path):
    """A scenario file's own key in its refusal stays the file's word, though a flag shares it."""
    from helpers import coarse_scenarios
    env = coarse_scenarios(tmp_path / "sc")
    text = (tmp_path / "sc" / "paper.toml").read_text()
    (tmp_path / "sc" / "paper.toml").write_text(text.replace("\noat_c = [20]\n", "\n", 1))
    p = subprocess.run([sys.executable, "-m", "brake_model", "cooling-schedule", "--aircraft", "B737-800",
                        "--oat-c", "15"] if False else
                       [sys.executable, "-m", "brake_model", "turnaround", "--aircraft", "B737-800",
                        "--landing-mass-kg", "58000", "--takeoff-mass-kg", "66000", "--brakes-on-gs-kt", "150",
                        "--turnaround-cooling", "gear-down"], capture_output=True, text=True, env=env)
    assert p.returncode == 2 and "missing key oat_c" in p.stderr and "--oat-c" not in p.stderr, p.stderr


def test_the_sweep_s_config_argument_is_named_as_its_usage_line_has_it(tmp_path):
    p = subprocess.run([sys.executable, "-m", "brake_model", "sweep", str(tmp_path / "none.toml")],
                       capture_output=True, text=True)
    assert p.returncode == 2 and "CONFIG = " in p.stderr and "--config" not in p.stderr, p.stderr
