"""The validation suite (issue 5): `validate --quick` passes, can fail, and the notebook runs."""
import json
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def quick(tmp_path_factory):
    out = tmp_path_factory.mktemp("validation")
    r = subprocess.run([sys.executable, "-m", "brake_model", "validate", "--quick", "--out", str(out),
                        "--no-progress"], capture_output=True, text=True, timeout=300)
    return r, out


def test_quick_validation_passes(quick):
    r, out = quick
    assert r.returncode == 0, r.stdout + r.stderr
    s = pd.read_csv(out / "summary.csv")
    assert list(s.columns) == ["figure", "item", "reference_value", "model_value", "unit", "rel_error", "tolerance", "criterion",
                               "passed", "basis", "known_deviation", "note"]
    known = s["known_deviation"].fillna("") != ""
    assert len(s) >= 30 and (s["passed"] | known).all()
    # the paper's rows and the physics checks hold; predictions of published data may be known
    # deviations, each with its reason; a calibrated row only where one value cannot reach the
    # criterion ("the calibration's limit"), and only beside a passing row of the same calibration
    # that guards it (the calibrated value still beats the assumed one)
    assert s.loc[s["basis"].isin(["paper", "physics"]), "passed"].all()
    assert set(s.loc[known, "basis"]) <= {"predicted", "calibrated"} and not (known & s["passed"]).any()
    limited = s[known & (s["basis"] == "calibrated")]
    assert limited["known_deviation"].str.startswith("the calibration's limit").all()
    guards = s[(s["basis"] == "calibrated") & s["passed"]]
    assert set(limited["note"]) <= set(guards["note"]), "a calibration that misses must have a passing guard row"
    assert s.loc[(s["basis"] == "calibrated") & ~known, "passed"].all()
    assert {"paper", "physics", "calibrated", "predicted"} <= set(s["basis"])
    # every row states what it checks: a relative tolerance, a bound, or a physical property
    assert s["criterion"].notna().all()
    bounds = s[s["criterion"].str.contains("bound")]
    assert len(bounds) >= 2 and bounds["tolerance"].isna().all()
    rel = s[s["criterion"].str.startswith("rel. error")]
    assert (rel["rel_error"] <= rel["tolerance"]).all()
    for name in ("fig04_vmbe", "fig05_afm_comparison", "fig06_wind_slope", "fig07_new_brakes", "fig08_worn_brakes",
                 "table3", "fig09_cooling", "fig10_energy_budget", "figA1_slip_curve", "figA2_friction_speed",
                 "figB2_fade"):
        assert (out / f"{name}.png").stat().st_size > 10_000
    md = (out / "report.md").read_text()
    assert "The paper's inconsistencies" in md and "118.86" in md and "Deviations" in md
    assert "data:image/png;base64" in (out / "report.html").read_text()


def test_validation_can_fail(tmp_path):
    # a heat stack with 10 % more specific heat: Table 3's peaks move beyond their tolerances
    text = (ROOT / "aircraft" / "B737-400" / "parameters.toml").read_text()
    bad = tmp_path / "parameters.toml"
    bad.write_text(text.replace("specific_heat_j_kgk = 480", "specific_heat_j_kgk = 528"))
    r = subprocess.run([sys.executable, "-m", "brake_model", "validate", "--quick", "--out", str(tmp_path / "o"),
                        "--aircraft", str(bad), "--no-progress", "--only", "table3"], capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 1, r.stdout + r.stderr
    assert "failing rows" in r.stdout and "peak" in r.stdout
    s = pd.read_csv(tmp_path / "o" / "summary.csv")
    assert not s["passed"].all()


def test_report_of_a_history(tmp_path):
    h = tmp_path / "h.csv"
    r = subprocess.run([sys.executable, "-m", "brake_model", "stop", "--model", "dynamic", "--aircraft", "B737-400",
                        "--mass-kg", "60000", "--brakes-on-gs-kt", "140", "--history", str(h), "--json"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    r = subprocess.run([sys.executable, "-m", "brake_model", "report", str(h), "--out", str(tmp_path / "rep")],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    md = (tmp_path / "rep" / "report.md").read_text()
    row = next(line for line in md.splitlines() if line.startswith("| brake_temp_0_c |"))
    assert row.split("|")[2].strip() == "C"          # the unit column of the temperature's row
    assert any(p.suffix == ".png" for p in (tmp_path / "rep").iterdir())


@pytest.mark.slow
def test_notebook_runs():
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    nb = nbformat.read(ROOT / "validation" / "validation.ipynb", as_version=4)
    assert all(not c.get("outputs") for c in nb.cells if c.cell_type == "code")   # committed without outputs
    nbclient.NotebookClient(nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(ROOT)}}).execute()
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])]
    assert any("image/png" in o.get("data", {}) for o in outputs)          # the plots show inline
    text = " ".join(o.get("text", "") + str(o.get("data", {}).get("text/plain", "")) for o in outputs)
    assert "JSBSim Flight Dynamics Model" not in text and "Traceback" not in text


def test_partial_run_keeps_the_full_report(tmp_path):
    """validate --only writes its own folder by default (the full report stays), and a run into a
    folder removes the report files of an earlier run there (no stale picture beside the report)."""
    full = tmp_path / "out" / "validation"
    full.mkdir(parents=True)
    (full / "summary.csv").write_text("the full run's\n")
    r = subprocess.run([sys.executable, "-m", "brake_model", "validate", "--quick", "--only", "table3", "--json"],
                       capture_output=True, text=True, cwd=tmp_path, timeout=600)
    assert r.returncode == 0, r.stderr
    assert (full / "summary.csv").read_text() == "the full run's\n"
    part = tmp_path / "out" / "validation-quick-table3"
    assert json.loads(r.stdout)["summary_csv"] == str(Path("out") / "validation-quick-table3" / "summary.csv")
    (part / "fig04_vmbe.png").write_bytes(b"stale")
    r = subprocess.run([sys.executable, "-m", "brake_model", "validate", "--quick", "--only", "table3", "--out",
                        str(part)], capture_output=True, text=True, cwd=tmp_path, timeout=600)
    assert r.returncode == 0, r.stderr
    assert not (part / "fig04_vmbe.png").exists() and (part / "table3.png").exists()


def test_refused_run_leaves_the_report(tmp_path):
    """A run refused for its airplane removes nothing of the report already in its folder."""
    (tmp_path / "summary.csv").write_text("the full run's\n")
    r = subprocess.run([sys.executable, "-m", "brake_model", "validate", "--aircraft", "A380", "--out", str(tmp_path)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "--aircraft = 'A380'" in r.stderr
    assert (tmp_path / "summary.csv").read_text() == "the full run's\n"
