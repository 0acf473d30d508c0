"""The API takes what a pandas or numpy user hands it, and refuses the rest in one line naming the
keyword (a new user's trial): numpy's numbers and booleans, a switch's words, a parameter set in
the physics set it was loaded in; None for a required number, a keyword a function does not take,
a worker count that is not a whole number, a flag given twice, an FMU beyond its stack's limit."""
import subprocess
import sys

import numpy as np
import pytest

import brake_model as bm
from brake_model.errors import KeywordError, ParameterError


def test_numpy_numbers_and_switches_are_numbers_and_switches():
    a = bm.vmbe("B737-400", mass_kg=60_000).summary["vmbe_keas"]
    assert bm.vmbe("B737-400", mass_kg=np.int64(60_000)).summary["vmbe_keas"] == a
    assert bm.vmbe("B737-400", mass_kg=np.float32(60_000)).summary["vmbe_keas"] == a
    d = dict(mass_kg=60_000, brakes_on_gs_kt=100, model="dynamic", braking="max-manual")
    off = bm.stop("B737-400", anti_skid=False, **d).summary["braking_distance_m"]
    assert bm.stop("B737-400", anti_skid=np.False_, **d).summary["braking_distance_m"] == off
    assert bm.stop("B737-400", anti_skid="off", **d).summary["braking_distance_m"] == off


@pytest.mark.parametrize("call,words", [
    (lambda: bm.vmbe("B737-400", mass_kg="60000"), "mass_kg = '60000': expected a number in [1000, 700000] kg, not str"),
    (lambda: bm.vmbe("B737-400", mass_kg=True), "mass_kg = True: expected a number in [1000, 700000] kg, not bool"),
    (lambda: bm.vmbe("B737-400", mass_kg=None), "mass_kg = None: expected a number in [1000, 700000] kg"),
    (lambda: bm.vmbe("B737-400", mass_kg=6e4, taxi_energy_mj=None), "taxi_energy_mj = None: expected a number in ["),
    (lambda: bm.stop("B737-400", mass_kg=6e4, brakes_on_gs_kt=120, slope_pct=None), "slope_pct = None: expected a number"),
    (lambda: bm.stop("B737-400", mass_kg=6e4, brakes_on_gs_kt=120, anti_skid=True),
     "anti_skid = True: expected only with model='dynamic'"),
    (lambda: bm.stop("B737-400", mass_kg=6e4, brakes_on_gs_kt=120, model="dynamic", anti_skid="yes"),
     "anti_skid = 'yes': expected True or False (or 'on', 'off')"),
    (lambda: bm.sweep("scripts/sweeps/vmbe_chart.toml", workers=2.0, out="/proc/none"),
     "workers = 2.0: expected a whole number in [1, "),
])
def test_refused_in_one_line_naming_the_keyword(call, words):
    with pytest.raises(ParameterError) as exc:
        call()
    assert str(exc.value).startswith(words) and "\n" not in str(exc.value)


def test_a_keyword_stop_does_not_take():
    with pytest.raises(KeywordError, match="brakingg is not a keyword of stop: did you mean braking?"):
        bm.stop("B737-400", mass_kg=60_000, brakes_on_gs_kt=120, model="dynamic", brakingg="max-manual")


def test_a_changed_set_runs_in_its_own_physics_set():
    ac = bm.load_aircraft("B737-400").replace({"airplane.design_mbe_ft_lbf": 2.2e8})
    r = bm.vmbe(ac, mass_kg=60_000)
    assert r.summary["physics"] == r.inputs["physics"] == "paper"
    best = bm.load_aircraft("B737-400", physics="best-estimate")
    assert bm.vmbe(best, mass_kg=60_000).summary["physics"] == "best-estimate"
    with pytest.raises(ParameterError, match="loaded in the paper physics set"):
        bm.vmbe(ac, mass_kg=60_000, physics="best-estimate")


def test_the_fmu_refuses_a_stack_beyond_its_limit_and_a_coefficient_its_correlation_ignores(tmp_path):
    from brake_model.apps.flags import brakes_on_temp_limit
    from brake_model.units import ZERO_C
    limit_c = brakes_on_temp_limit(bm.load_aircraft("B737-400")) - ZERO_C       # the stack's, as V_MBE's
    hot = float(round(limit_c) + 50)
    with pytest.raises(ParameterError, match=f"brake_temp_c = {hot:g} C is not < {limit_c:.1f} C"):
        bm.fmu("B737-400", out=tmp_path / "g.fmu", brake_temp_c=hot)
    with pytest.raises(ParameterError, match="h_w_m2k .* only with cooling='constant'"):
        bm.fmu("B737-400", out=tmp_path / "g.fmu", cooling="correlation", h_w_m2k=100.0)


def _cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "brake_model", *args], capture_output=True, text=True, timeout=120)


@pytest.mark.parametrize("args,words", [
    (("vmbe", "--aircraft", "B737-400", "--mass-kg", "60000", "--mass-kg", "65000"), "--mass-kg is given twice"),
    (("vmbe", "--aircraft", "B737-400", "--mass-kg", "60000", "--mass-kg=65000"), "--mass-kg is given twice"),
    (("stop", "--model", "dynamic", "--aircraft", "B737-400", "--mass-kg", "60000", "--brakes-on-gs-kt", "120",
      "--anti-skid", "--no-anti-skid"),
     "--no-anti-skid is given as --anti-skid and as --no-anti-skid"),
    (("stop", "--aircraft", "B737-400", "--mass-kg", "60000", "--brakes-on-gs-kt", "120", "--history", "/proc/h.csv"),
     "--history = '/proc/h.csv': expected a writable file"),
])
def test_the_command_line_refuses_before_it_runs(args, words):
    r = _cli(*args)
    assert r.returncode == 2 and words in r.stderr and r.stderr.count("\n") == 1, r.stderr


def test_every_result_records_the_version_that_made_it():
    import tomllib
    from pathlib import Path
    version = tomllib.loads((Path(__file__).parents[1] / "pyproject.toml").read_text())["project"]["version"]
    r = bm.stop("B737-400", mass_kg=60_000, brakes_on_gs_kt=120, history=True)
    assert r.summary["brake_model_version"] == r.history.attrs["brake_model_version"] == bm.__version__ == version


def test_a_result_names_the_values_it_rests_on_that_no_one_published():
    """assumed_parameters: the fields the computation read whose source in the file is marked
    assumed (the 747-400's heat sink, its rating); calibrated_parameters likewise; the paper's
    B737-400 relation reads only published values."""
    from brake_model.params import load_aircraft
    s = bm.vmbe("B747-400", mass_kg=300_000).summary
    assert {"heat_stack.mass_per_brake_kg", "airplane.design_mbe_ft_lbf"} <= set(s["assumed_parameters"])
    src = load_aircraft("B747-400").sources
    assert all(src[f].startswith("assumed") for f in s["assumed_parameters"])
    assert not set(s["assumed_parameters"]) & set(s["unused_parameters"])
    assert bm.vmbe("B737-400", mass_kg=60_000).summary["assumed_parameters"] == []
    cal = bm.stop("B737-800", mass_kg=60_000, brakes_on_gs_kt=120, physics="best-estimate").summary
    ps = load_aircraft("B737-800", physics="best-estimate").sources
    assert cal["calibrated_parameters"] and all(
        (ps.get(f"physics.best-estimate.{f}") or ps[f]).startswith("calibrated") for f in cal["calibrated_parameters"])


def test_the_report_says_what_made_a_file(tmp_path):
    from brake_model.apps.report import write_report
    r = bm.stop("B737-400", mass_kg=60_000, brakes_on_gs_kt=120, history=True)
    path = r.write_history(tmp_path / "h.parquet")
    write_report(path, tmp_path / "rep")
    md = (tmp_path / "rep" / "report.md").read_text()
    assert f"Made by aircraft B737-400, physics paper, model analytic, brake_model_version {bm.__version__}" in md
