"""A sweep's inputs in the API's vocabulary: the switches as words or TOML booleans, ``nan`` for
an input whose default is "not given", the JSBSim model's braking, reverse, fuel and CG, each case
the `rto` command's own run."""
import math
from pathlib import Path

import pytest

from brake_model.apps.sweep_config import load_config
from brake_model.errors import DataFileError, ParameterError

JSBSIM = """
[sweep]
model = "jsbsim"
aircraft = "B737-400"
[grid]
v1_kcas = [130]
{grid}
[fixed]
mass_kg = 60000
{fixed}
"""


def config(tmp_path: Path, grid: str = "", fixed: str = "") -> Path:
    p = tmp_path / "cfg.toml"
    p.write_text(JSBSIM.format(grid=grid, fixed=fixed))
    return p


def skipping(p: Path) -> None:
    """The config at ``p`` with ``invalid_combinations = "skip"`` in its [sweep] table."""
    p.write_text(p.read_text().replace('aircraft = "B737-400"', 'aircraft = "B737-400"\ninvalid_combinations = "skip"'))


def test_switches_take_words_and_booleans_alike(tmp_path):
    cases = load_config(config(tmp_path, 'reverse_thrust = [true, "off"]\nanti_skid = [false, "on"]')).cases
    assert sorted(zip(cases["reverse_thrust"], cases["anti_skid"])) == sorted(
        [("on", "off"), ("on", "on"), ("off", "off"), ("off", "on")])


@pytest.mark.parametrize("line,needle", [
    ('reverse_thrust = ["yes"]', "reverse_thrust = 'yes' is not accepted: give one of 'on', 'off'"),
    ("wind_kt = [nan]", "wind_kt = nan must be a finite number"),
    ("fuel_kg = [40000]", "fuel_kg = 40000 kg (case 0) is not <= mass_kg"),
])
def test_what_a_sweep_refuses(tmp_path, line, needle):
    with pytest.raises(DataFileError, match=needle.replace("(", r"\(").replace(")", r"\)")):
        load_config(config(tmp_path, line))


def test_nan_is_not_given_where_the_default_is(tmp_path):
    cases = load_config(config(tmp_path, "vef_kcas = [nan, 120]\ncg_main_share = [nan, 0.9]")).cases
    assert sorted(math.isnan(v) for v in cases["vef_kcas"]) == [False, False, True, True]
    assert sorted(math.isnan(v) for v in cases["cg_main_share"]) == [False, False, True, True]


@pytest.mark.jsbsim
def test_a_jsbsim_case_is_the_rto_commands_own():
    """Autobrake, reverse thrust, a fuel load and a CG in a sweep case: the `rto` run of the same
    inputs, to the last digit."""
    pytest.importorskip("jsbsim")
    import brake_model as bm
    from brake_model.apps.sweep_cases import run_case
    x = dict(mass_kg=60_000.0, pressure_altitude_ft=0.0, oat_c=float("nan"), wind_kt=0.0, slope_pct=0.0, wear=0.0,
             brake_temp_c=100.0, surface="dry", v1_kcas=130.0, vef_kcas=float("nan"), braking="autobrake",
             anti_skid="on", reverse_thrust="on", fuel_kg=8_000.0, cg_main_share=0.9)
    outputs = ("accelerate_stop_distance_m", "brake_energy_worst_brake_j", "peak_brake_temp_c")
    row = run_case("jsbsim", ("B737-400", "best-estimate"), x, outputs)
    s = bm.rto("B737-400", mass_kg=60_000.0, v1_kcas=130.0, braking="autobrake", reverse_thrust=True,
               fuel_kg=8_000.0, cg_main_share=0.9).summary
    plain = bm.rto("B737-400", mass_kg=60_000.0, v1_kcas=130.0).summary
    assert row["status"] == "ok", row["error"]
    for k in outputs:
        assert row[k] == s[k], k
    # the reverse took a share of the stop: less energy into the brakes than without it
    assert s["brake_energy_worst_brake_j"] < plain["brake_energy_worst_brake_j"]


LANDING = """
[sweep]
model = "{model}"
aircraft = "{aircraft}"
[grid]
braking = {braking}
[fixed]
mass_kg = 60000
touchdown_kias = 135
"""


@pytest.mark.parametrize("model,api_model", [("point-mass-landing", "point-mass"),
                                             pytest.param("jsbsim-landing", "jsbsim", marks=pytest.mark.jsbsim)])
def test_a_landing_case_is_the_landing_commands_own(tmp_path, model, api_model):
    """A landing sweep's case (autobrake 2, reverse thrust, the soak asked for): `landing`'s run of
    the same inputs, to the last digit."""
    if api_model == "jsbsim":
        pytest.importorskip("jsbsim")
    import brake_model as bm
    from brake_model.apps.sweep_cases import run_case
    p = tmp_path / "cfg.toml"
    p.write_text(LANDING.format(model=model, aircraft="B737-800", braking='["autobrake-2"]'))
    cfg = load_config(p)
    x = dict(cfg.cases.iloc[0], reverse_thrust="on")
    outputs = ("braking_distance_m", "brake_energy_worst_brake_j", "peak_brake_temp_c", "fuse_plug_margin_j")
    row = run_case(model, ("B737-800", cfg.physics), x, outputs)
    s = bm.landing("B737-800", mass_kg=60_000, touchdown_kias=135, braking="autobrake-2", reverse_thrust=True,
                   model=api_model).summary
    assert row["status"] == "ok", row["error"]
    for k in outputs:
        assert row[k] == s[k], k


def test_a_landing_sweep_refuses_a_setting_the_airplane_lacks(tmp_path):
    p = tmp_path / "cfg.toml"
    p.write_text(LANDING.format(model="point-mass-landing", aircraft="A320", braking='["max-manual", "autobrake-3"]'))
    with pytest.raises(DataFileError, match="braking = 'autobrake-3' is not one of max-manual, autobrake-"):
        load_config(p)


def test_a_dataset_of_another_version_is_not_resumed(tmp_path):
    """One dataset, one version: a resume by another version of the package would mix rows that
    two versions computed (a mended bug, a renamed output) without a word."""
    import json
    from brake_model.apps.sweep import run_sweep
    from brake_model.errors import BrakeModelError
    p = tmp_path / "cfg.toml"
    p.write_text('[sweep]\nmodel = "analytic"\n[grid]\nmass_kg = [50000, 60000]\n')
    out = tmp_path / "out"
    run_sweep(load_config(p), out, workers=1, limit=1, progress=False)
    meta = json.loads((out / "_sweep.json").read_text())
    (out / "_sweep.json").write_text(json.dumps(dict(meta, brake_model_version="0.2.0")))
    with pytest.raises(BrakeModelError, match="holds results of brake-model 0.2.0, this is .*choose another --out"):
        run_sweep(load_config(p), out, workers=1, progress=False)
    (out / "_sweep.json").write_text(json.dumps(meta))
    assert run_sweep(load_config(p), out, workers=1, progress=False).ran == 1     # its own version resumes


def test_a_point_mass_rto_case_is_the_rto_commands_own(tmp_path):
    """A `point-mass-rto` sweep case (reverse thrust on, the soak asked for): `rto --model
    point-mass`'s run of the same inputs, to the last digit."""
    import brake_model as bm
    from brake_model.apps.sweep_cases import run_case
    p = tmp_path / "cfg.toml"
    p.write_text('[sweep]\nmodel = "point-mass-rto"\naircraft = "B737-800"\n[grid]\nv1_kcas = [130, 140]\n'
                 '[fixed]\nmass_kg = 60000\nreverse_thrust = "on"\n')
    cfg = load_config(p)
    assert cfg.physics == "best-estimate"
    x = dict(cfg.cases.iloc[1])
    outputs = ("braking_distance_m", "brake_energy_worst_brake_j", "brakes_on_speed_kcas", "fuse_plug_margin_j")
    row = run_case("point-mass-rto", ("B737-800", cfg.physics), x, outputs)
    s = bm.rto("B737-800", mass_kg=60_000, v1_kcas=140, reverse_thrust=True, model="point-mass").summary
    assert row["status"] == "ok", row["error"]
    for k in outputs:
        assert row[k] == s[k], k


def test_invalid_combinations_are_refused_or_skipped(tmp_path):
    """A grid whose engine failures include speeds above V1: refused by default, naming the first
    case and the key that skips; with ``invalid_combinations = "skip"`` exactly the cases with VEF
    above V1 (and those whose fuel leaves less than the operating empty mass) are left out, each
    with its reason, the rest keep their case ids."""
    grid = "vef_kcas = [nan, 120, 140]\nfuel_kg = [5000, 30000]"
    with pytest.raises(DataFileError, match=r"vef_kcas = 140 KCAS \(case \d+\) is not <= v1_kcas = 130 KCAS.*"
                                            r"invalid_combinations = 'skip'"):
        load_config(config(tmp_path, grid))
    p = config(tmp_path, grid)
    skipping(p)
    cfg = load_config(p)
    every = 3 * 2
    oew = 33_189.0          # the B737-400's operating empty mass (Boeing ACAP, its parameter file)
    broken = [(v, f) for v in (math.nan, 120.0, 140.0) for f in (5000.0, 30000.0) if v > 130 or 60_000 - f < oew]
    assert len(cfg.cases) + len(cfg.skipped) == every and len(cfg.skipped) == len(broken) == 4
    assert set(cfg.cases.index).isdisjoint(cfg.skipped.index)
    assert not ((cfg.cases["vef_kcas"] > 130) | (60_000 - cfg.cases["fuel_kg"] < oew)).any()
    vef, fuel = "vef_kcas above v1_kcas", "mass_kg - fuel_kg below 33189 kg"
    both = cfg.skipped[(cfg.skipped["vef_kcas"] > 130) & (60_000 - cfg.skipped["fuel_kg"] < oew)]
    assert len(both) == 1 and both["reason"].iloc[0] == f"{vef}; {fuel}"     # a case that breaks both names both
    assert set(cfg.skipped["reason"]) == {vef, fuel, f"{vef}; {fuel}"}


def test_a_config_of_invalid_combinations_only_is_refused(tmp_path):
    p = config(tmp_path, "vef_kcas = [140]")
    skipping(p)
    with pytest.raises(DataFileError, match="every one of the config's 1 cases breaks a rule"):
        load_config(p)
    p.write_text(p.read_text().replace('"skip"', '"drop"'))
    with pytest.raises(DataFileError, match="sweep.invalid_combinations = 'drop' is not one of 'refuse', 'skip'"):
        load_config(p)


def test_a_sweep_says_what_it_left_out(tmp_path):
    """The run's summary and the dataset's _sweep.json count the cases left out, by reason (a case
    that breaks two rules once in the count, under both in the reasons)."""
    import json

    import brake_model as bm
    p = config(tmp_path, "vef_kcas = [nan, 120, 140]")
    skipping(p)
    s = bm.sweep(p, out=tmp_path / "out", limit=0).summary
    assert (s["cases"], s["skipped"], s["skipped_reasons"]) == (2, 1, {"vef_kcas above v1_kcas": 1})
    assert json.loads((tmp_path / "out" / "_sweep.json").read_text())["skipped"] == 1
    # a case that breaks both rules is one case left out, counted under each rule
    p = config(tmp_path, "vef_kcas = [nan, 120, 140]\nfuel_kg = [5000, 30000]")
    skipping(p)
    s = bm.sweep(p, out=tmp_path / "out2", limit=0).summary
    assert (s["cases"], s["skipped"]) == (2, 4)
    assert s["skipped_reasons"] == {"vef_kcas above v1_kcas": 2, "mass_kg - fuel_kg below 33189 kg": 3}


def test_a_script_that_sweeps_at_its_top_level_is_told_to_guard_it(tmp_path):
    """Dask's local workers import the calling script again: a top-level bm.sweep() would run in
    each of them. Each worker stops with one line saying how to guard the call, and the sweep says
    its workers did not start and why, instead of the dataset's lock naming the script's own process."""
    import subprocess
    import sys
    cfg = config(tmp_path, "")
    script = tmp_path / "run.py"
    script.write_text(f"import brake_model as bm\nbm.sweep({str(cfg)!r}, out={str(tmp_path / 'out')!r}, limit=1)\n")
    r = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=240, cwd=tmp_path)
    assert r.returncode != 0
    assert 'put the call under  if __name__ == "__main__":' in r.stderr
    assert "the local Dask workers did not start" in r.stderr and "is being written by" not in r.stderr


def test_a_point_mass_rto_dataset_closes_its_energy_books(tmp_path):
    """Every term of the books can be asked for: per case, the kinetic energy at brakes on and the
    engines' work equal what the brakes, the tire's slip, the drag, the rolling, the bearings and the
    height take, less the kinetic energy still there at the stop speed; each part says the version
    that wrote it."""
    import pyarrow.parquet as pq

    import brake_model as bm
    from brake_model._version import __version__
    books = ["energy_brakes_j", "energy_tire_slip_j", "energy_drag_j", "energy_rolling_j", "energy_bearings_j",
             "energy_potential_j", "work_thrust_j", "kinetic_energy_at_brakes_on_j"]
    p = tmp_path / "cfg.toml"
    p.write_text('[sweep]\nmodel = "point-mass-rto"\naircraft = "B737-800"\noutputs = ' + repr(books).replace("'", '"')
                 + '\n[grid]\nv1_kcas = [120, 150]\nslope_pct = [0, 1]\n[fixed]\nmass_kg = 60000\n')
    r = bm.sweep(p, out=tmp_path / "out", workers=1)
    df = r.dataset()
    assert len(df) == 4 and (df["status"] == "ok").all()
    from brake_model.scenarios import rto_procedure
    into = df["kinetic_energy_at_brakes_on_j"] + df["work_thrust_j"]
    out = df[books[:6]].sum(axis=1)
    # what is left when the stop ends: the kinetic energy at the procedure's stop speed (0.5 kt)
    left = 0.5 * bm.load_aircraft("B737-800").airplane.k * 60_000.0 * rto_procedure("rto").stop_speed ** 2
    assert (into - out).between(-1e-6 * into, left + 1e-6 * into).all()
    assert (df.loc[df["slope_pct"] > 0, "energy_potential_j"] > 0).all()       # uphill: the stop climbs
    part = next((tmp_path / "out").glob("part-*.parquet"))
    assert pq.read_schema(part).metadata[b"brake_model.brake_model_version"].decode() == __version__


def test_a_sweep_says_whether_its_brake_had_the_energy(tmp_path):
    """The RTO's available energy and verdict as sweep outputs: each case's the command's own
    (a hot, worn brake at a fast reject runs out; a new, cool one at a slow reject does not)."""
    import brake_model as bm
    p = tmp_path / "cfg.toml"
    p.write_text('[sweep]\nmodel = "point-mass-rto"\naircraft = "B737-800"\n'
                 'outputs = ["brake_energy_worst_brake_j", "available_energy_per_brake_j", "within_available_energy"]\n'
                 '[grid]\nv1_kcas = [120, 175]\n[fixed]\nmass_kg = 70000\nwear = 1.0\nbrake_temp_c = 300\n')
    df = bm.sweep(p, out=tmp_path / "out", workers=1).dataset().sort_values("v1_kcas")
    for v1, row in zip((120.0, 175.0), df.itertuples()):
        s = bm.rto("B737-800", model="point-mass", mass_kg=70_000.0, v1_kcas=v1, wear=1.0, brake_temp_c=300.0).summary
        assert row.available_energy_per_brake_j == s["available_energy_per_brake_j"]
        assert row.within_available_energy == s["within_available_energy"]
    assert list(df["within_available_energy"]) == [True, False]


def test_a_config_dict_is_its_file(tmp_path):
    """A dict of the config's tables is the config its TOML file is: the same cases and digest (a
    dataset the file made resumes from the dict), its grid axes may be tuples or numpy arrays; a
    table that is not one, or a key that is not text, is refused in one line naming it."""
    import numpy as np

    import brake_model as bm
    text = ('[sweep]\nmodel = "point-mass-rto"\naircraft = "B737-800"\nname = "d"\n'
            '[grid]\nv1_kcas = [120, 150]\nslope_pct = [0, 1]\n[fixed]\nmass_kg = 60000\n')
    p = tmp_path / "cfg.toml"
    p.write_text(text)
    as_dict = {"sweep": {"model": "point-mass-rto", "aircraft": "B737-800", "name": "d"},
               "grid": {"v1_kcas": (120, 150), "slope_pct": np.array([0, 1])}, "fixed": {"mass_kg": np.float64(60000)}}
    a, b = load_config(p), load_config(as_dict)
    assert a.digest == b.digest and a.cases.equals(b.cases)
    out = tmp_path / "out"
    bm.sweep(p, out=out, workers=1)
    again = bm.sweep(as_dict, out=out, workers=1).summary
    assert (again["already_done"], again["ran"]) == (4, 0)
    with pytest.raises(DataFileError, match=r"^config: \[fixed\] must be a table$"):
        load_config({**as_dict, "fixed": [1]})
    with pytest.raises(ParameterError, match=r"config.grid\[1\]") as e:
        load_config({**as_dict, "grid": {1: [2]}})
    assert "\n" not in str(e.value)
    assert load_config({**as_dict, "sweep": {"model": "point-mass-rto", "aircraft": "B737-800"}}).name == "config"


@pytest.mark.parametrize("change, message", [
    ({"sweep": None}, r"config: sweep = None must be a table"),
    ({"sweep": {"model": "point-mass-rto", "aircraft": "B737-800", "outputs": []}},
     r"sweep.outputs = \[\] must be a non-empty list"),
    ({"random": {"count": 3}}, r"random.count = 3 draws nothing without random.ranges"),
    ({"grid": {"v1_kcas": [120, 120]}}, r"grid.v1_kcas gives 120.0 twice"),
    ({"grid": {"v1_kcas": 120}}, r"grid.v1_kcas = 120 must be a non-empty list"),
    ({"grid": {"v1_kcas": [[110, 120]]}}, r"grid.v1_kcas = \[\[110, 120\]\] must be a list of values"),
    ({"grid": {"v1_kcas": {"start": 120, "stop": 120, "num": 3}}}, r"gives one value 3 times"),
    ({"grid": {"v1_kcas": [120, 150], "oat_c": [float("nan"), float("nan")]}}, r"grid.oat_c gives nan twice"),
])
def test_a_config_that_would_run_nothing_or_twice_is_refused_in_one_line(change, message):
    """Configs that would make an empty dataset or the same case more than once are refused, each
    in one line naming the key and the value."""
    base = {"sweep": {"model": "point-mass-rto", "aircraft": "B737-800"}, "grid": {"v1_kcas": [120, 150]},
            "fixed": {"mass_kg": 60000}}
    with pytest.raises(DataFileError, match=message) as e:
        load_config({**base, **change})
    assert "\n" not in str(e.value)


def test_a_sweep_records_its_dict_config_as_plain_values(tmp_path):
    """The summary's inputs hold a dict config as plain lists and numbers (a range, a pandas Series
    and a numpy array as lists): JSON of the config, not its repr; anything else is refused."""
    import json

    import numpy as np
    import pandas as pd

    import brake_model as bm
    cfg = {"sweep": {"model": "point-mass-rto", "aircraft": "B737-800"},
           "grid": {"v1_kcas": range(120, 160, 20), "slope_pct": pd.Series([0.0, 1.0]),
                    "wind_kt": np.array([0.0])}, "fixed": {"mass_kg": np.int64(60000)}}
    s = bm.sweep(cfg, out=tmp_path / "out", limit=0).summary
    assert s["cases"] == 4
    assert s["inputs"]["config"]["grid"] == {"v1_kcas": [120, 140], "slope_pct": [0.0, 1.0], "wind_kt": [0.0]}
    json.dumps(s["inputs"])
    for bad in (None, [cfg], 3):
        with pytest.raises(ParameterError, match=r"config = \(a (NoneType|list|int)\): expected a .toml file.s path or a "
                                                 "dict of its tables$"):
            bm.sweep(bad, out=tmp_path / "out")


def test_a_config_that_holds_itself_and_one_draw_without_ranges():
    """A dict that holds itself is refused in one line; one draw without ranges is just the grid."""
    base = {"sweep": {"model": "point-mass-rto", "aircraft": "B737-800"}, "grid": {"v1_kcas": [120, 150]},
            "fixed": {"mass_kg": 60000}}
    loop = dict(base)
    loop["fixed"] = {"mass_kg": 60000, "again": loop}
    with pytest.raises(ParameterError, match=r"^config = \(a config that holds itself\)") as e:
        load_config(loop)
    assert "\n" not in str(e.value)
    assert len(load_config({**base, "random": {"count": 1}}).cases) == 2


def test_a_dataset_of_another_config_says_which_key_differs(tmp_path):
    """The refusal to resume another config's dataset names the first key that differs and both
    values (the dataset's _sweep.json keeps its config)."""
    import brake_model as bm
    from brake_model.errors import BrakeModelError
    cfg = {"sweep": {"model": "point-mass-rto", "aircraft": "B737-800", "name": "k"}, "grid": {"v1_kcas": [120, 150]},
           "fixed": {"mass_kg": 60000}}
    bm.sweep(cfg, out=tmp_path / "out", limit=0)
    other = {**cfg, "grid": {"v1_kcas": [120, 140]}}
    with pytest.raises(BrakeModelError, match=r"grid.v1_kcas is \[120, 150\] there, \[120, 140\] here\); choose "
                                              r"another --out$") as e:
        bm.sweep(other, out=tmp_path / "out", limit=0)
    assert "\n" not in str(e.value)
    with pytest.raises(BrakeModelError, match=r"fixed.mass_kg is 60000 there, 61000 here"):
        bm.sweep({**cfg, "fixed": {"mass_kg": 61000}}, out=tmp_path / "out", limit=0)
