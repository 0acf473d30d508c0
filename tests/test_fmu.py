"""The brake units of one main gear as an FMI 2.0 co-simulation FMU (issue 17): built, checked by
FMPy, driven by FMPy as the master through a 170 kt, 68 t maximum-braking stop, and equal to the
in-process co-simulation step, step by step."""
import json
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
pytest.importorskip("pythonfmu")

from fmpy import read_model_description  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

from brake_model.apps.fmu import build_fmu, start_values  # noqa: E402
from brake_model.hosts.fmu_gear import PARAMETERS  # noqa: E402
from brake_model.solvers import brake_unit as bu  # noqa: E402
from brake_model.solvers.cosim import GearBrakes  # noqa: E402
from brake_model.units import KT  # noqa: E402

DT = 1.0 / 120.0
ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def fmu_path(tmp_path_factory, b737):
    path, _ = build_fmu(b737, tmp_path_factory.mktemp("fmu") / "gear.fmu", initial_temp=400.0)
    return path


def _master(path, tmp_path, *extra):
    """scripts/fmu_stop.py, FMPy as the master, in a process of its own (pythonfmu 0.7 cannot
    instantiate an FMU again in a process that freed one)."""
    r = subprocess.run([sys.executable, str(ROOT / "scripts" / "fmu_stop.py"), str(path), *extra],
                       capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert r.returncode == 0, r.stderr[-800:]
    return json.loads(r.stdout.strip().splitlines()[-1]), r.stdout


def test_model_description(fmu_path, b737):
    assert validate_fmu(str(fmu_path)) == []
    md = read_model_description(fmu_path)
    by = {v.name: v for v in md.modelVariables}
    start = start_values(b737, initial_temp=400.0)
    for _i, name, unit, *_ in PARAMETERS:
        v = by[name]
        assert v.causality == "parameter" and v.variability == "fixed" and (v.unit or "") == unit
        assert float(v.start) == pytest.approx(start[name], rel=1e-15)
    assert by["ground_speed"].causality == "input" and by["ground_speed"].unit == "m/s"
    assert by["braking_force"].causality == "output" and by["braking_force"].unit == "N"
    assert {u.name for u in md.unitDefinitions} >= {"m/s", "N", "Pa", "K", "J"}
    assert md.coSimulation.needsExecutionTool


def test_stop_driven_by_fmpy_equals_the_cosimulation_step(fmu_path, b737, tmp_path):
    """FMPy is the master of a point-mass plant (two main gears, 91 % of the weight on them, no
    drag): 170 kt, 68 t, full pedal. Every step's inputs, fed to the in-process co-simulation
    step, give the FMU's forces, temperatures and energies to 1e-9."""
    summary, _ = _master(fmu_path, tmp_path, "--record", "steps.npz")
    rec = np.load(tmp_path / "steps.npz")
    cols = list(rec["columns"])
    rows = rec["rows"]
    start = start_values(b737, initial_temp=400.0)
    unit = np.zeros(bu.NU)
    for i, name, *_ in PARAMETERS:
        unit[i] = start[name]
    ref = GearBrakes(unit, DT, 170 * KT, int(start["wheels"]), 400.0)
    c = {k: cols.index(k) for k in cols}
    for row in rows:
        v = row[c["ground_speed_mps"]]
        f = ref.step(v, row[c["normal_load_n"]], b737.friction.max_pressure, row[c["ambient_k"]], airspeed=v)
        want = [f, ref.wheels[0].T, ref.wheels[1].T, sum(w.e_brake for w in ref.wheels),
                sum(w.e_slip for w in ref.wheels), ref.wheels[0].slip, ref.wheels[0].p]
        got = [row[c[k]] for k in ("braking_force", "heat_stack_temperature_1", "heat_stack_temperature_2",
                                   "brake_heat", "tire_slip_energy", "slip", "brake_pressure")]
        assert got == pytest.approx(want, rel=1e-9, abs=1e-9)
    assert 1500 < summary["steps"] < 3000                        # a stop of 13-25 s
    absorbed = 2 * (summary["brake_heat_j"] + summary["tire_slip_energy_j"])   # both gears
    assert absorbed == pytest.approx(summary["kinetic_energy_j"], rel=0.01)      # less the bearings and wheels
    assert rows[:, c["anti_skid_release"]].max() == 1           # the anti-skid worked


def test_bad_parameter_is_refused_at_initialisation(fmu_path, tmp_path):
    """An error in the FMU's log naming the parameter, its value and range, and an FMI status
    (pythonfmu reports a refusal as fmi2Fatal): no crash, the master reports it."""
    summary, out = _master(fmu_path, tmp_path, "--set", "wheel_radius=-0.5")
    assert summary["status"] >= 3 and "fmi2ExitInitializationMode failed" in summary["refused"]
    assert "parameter refused: wheel_radius = -0.5 is outside [0.1, 1.5]" in out


def test_cli_builds_the_fmu(tmp_path):
    r = subprocess.run([sys.executable, "-m", "brake_model", "fmu", "--aircraft", "B737-400", "--variant",
                        "as-computed", "--out", str(tmp_path / "g.fmu"), "--json"], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["aircraft"] == "B737-400:as-computed" and (tmp_path / "g.fmu").stat().st_size > 100_000
    bad = subprocess.run([sys.executable, "-m", "brake_model", "fmu", "--aircraft", "B737-400", "--out",
                          str(tmp_path / "g.zip")], capture_output=True, text=True, timeout=120)
    assert bad.returncode == 2 and ".fmu" in bad.stderr


# ----------------------------------------------------------------------------- issue 24 (and 23's FMU item)
def _master24(path, steps, **kw):
    from catalogue_24 import fmu_master
    return fmu_master(ROOT, path, steps, **kw)


def test_fmpy_defaults_give_a_result(fmu_path):
    """FMPy's simulate_fmu with its defaults (the DefaultExperiment's step, dt) runs to the stop
    time, and FMPy's validation passes (issue 23)."""
    code = (f"import os, fmpy\nr = fmpy.simulate_fmu({str(fmu_path)!r}, stop_time=2.0)\n"
            f"print('END', r['time'][-1], len(r), flush=True)\nos._exit(0)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    end = [ln for ln in r.stdout.splitlines() if ln.startswith("END")]
    assert end, r.stdout[-500:] + r.stderr[-500:]
    t_end, rows = float(end[0].split()[1]), int(end[0].split()[2])
    assert t_end == pytest.approx(2.0, abs=1e-9) and rows == 241           # 2 s at dt = 1/120 s, and t = 0
    assert float(read_model_description(fmu_path).defaultExperiment.stepSize) == pytest.approx(DT, rel=1e-12)


def test_any_communication_step_samples_at_dt(fmu_path, b737):
    """Steps of 4 ms (not a whole number of dt = 8.33 ms): the FMU advances to the internal step
    nearest each step's end, so that after 0.5 s it has taken 60 steps of dt with the inputs
    held, as the in-process gear does."""
    h, n = 0.004, 125
    inputs = {"ground_speed": 60.0, "normal_load": 2e5, "pedal": 0.5, "ambient_temperature": 300.0}
    steps = [[k * h, h, inputs if k == 0 else {}] for k in range(n)]
    res = _master24(fmu_path, steps, read=("braking_force", "heat_stack_temperature_1", "brake_heat"))
    assert res is not None and res["status"] == [0] * n, res
    start = start_values(b737, initial_temp=400.0)
    unit = np.zeros(bu.NU)
    for i, name, *_ in PARAMETERS:
        unit[i] = start[name]
    ref = GearBrakes(unit, DT, 0.0, int(start["wheels"]), 400.0)
    for _ in range(round(n * h / DT)):
        f = ref.step(60.0, 2e5, 0.5 * b737.friction.max_pressure, 300.0, airspeed=0.0)
    assert res["read"] == pytest.approx([f, ref.wheels[0].T, sum(w.e_brake for w in ref.wheels)], rel=1e-9)


@pytest.mark.parametrize("name,value", [("normal_load", -3e5), ("ground_speed", -50.0), ("ground_speed", 1e6),
                                        ("ambient_temperature", 0.0), ("ambient_temperature", -100.0),
                                        ("pressure_command", -1e9), ("pedal", 1.5), ("airspeed", float("nan"))])
def test_an_input_outside_its_physical_range_is_refused(fmu_path, name, value):
    """The step is refused (fmi2Discard: pythonfmu 0.7's only non-fatal failure) and the log names
    the input, its value and its range."""
    dt = DT
    res = _master24(fmu_path, [[0.0, dt, {"ground_speed": 50.0, "normal_load": 2e5}], [dt, dt, {name: value}]])
    assert res is not None and res["status"] == [0, 2], res
    assert f"input {name} = " in res["log"] and "is outside [" in res["log"], res["log"][-800:]


def test_a_pressure_command_above_the_maximum_is_clipped_with_a_warning(fmu_path, b737):
    p_max = b737.friction.max_pressure
    runs = [_master24(fmu_path, [[k * DT, DT, {"ground_speed": 50.0, "normal_load": 2e5, "pressure_command": p}
                                  if k == 0 else {}] for k in range(60)], read=("brake_pressure", "braking_force"))
            for p in (5e7, p_max)]
    assert runs[0]["status"] == [0] * 60 and "clipped to max_pressure" in runs[0]["log"]
    assert runs[0]["read"] == runs[1]["read"] and "clipped" not in runs[1]["log"]


def test_time_jumps_and_long_steps_are_refused_at_once(fmu_path):
    res = _master24(fmu_path, [[0.0, DT, {}], [100.0, DT, {}]])
    assert res["status"] == [0, 2] and "cannot jump in time" in res["log"]
    t0 = time.perf_counter()
    res = _master24(fmu_path, [[0.0, 1e6, {}]], timeout=60)
    assert res is not None and res["status"] == [2] and "max_communication_step" in res["log"]
    assert time.perf_counter() - t0 < 30                 # refused, not run for minutes


def test_a_stack_beyond_its_limit_logs_a_warning(fmu_path, b737):
    """The limit is the B737-400's, 885.7 C (the design MBE's); a stack started above it warns
    once, the step goes on."""
    res = _master24(fmu_path, [[k * DT, DT, {}] for k in range(3)], sets={"initial_brake_temperature": 1200.0})
    assert res["status"] == [0, 0, 0] and res["log"].count("beyond its limit") == 1
    assert b737.max_heat_stack_temp == pytest.approx(885.7 + 273.15, abs=0.05)     # T_ref + MBE / (M c)
    assert f"{b737.max_heat_stack_temp:.1f} K" in res["log"]
