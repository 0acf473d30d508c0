"""Drive the brake FMU (``brake-model fmu``) with FMPy as the master: a point-mass airplane
decelerated by its two main gears (each gear one FMU, both instances of the same physics, so one
FMU stands for both), from a brakes-on speed to a stop at full pedal.

    python scripts/fmu_stop.py GEAR.fmu [--mass-kg 68000] [--speed-kt 170] [--record steps.npz]
    python scripts/fmu_stop.py GEAR.fmu --set wheel_radius=-0.5      # a refused parameter

Prints one JSON object: the stop (steps, time, distance, peak heat-stack temperature, energies)
and the cost of a step through FMPy. ``--record`` saves every step's inputs and outputs.

The plant: m dv/dt = -2 F_gear, the gears carrying 91 % of the weight (no aerodynamics: the
point is the brake units, not the airplane). pythonfmu's FMUs run their model in Python: this
package must be installed in the Python that loads the FMU. pythonfmu 0.7 cannot instantiate an
FMU again in a process that freed one (NTNU-IHB/PythonFMU#228): one instance per process.
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import time

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

KT, G0 = 1852.0 / 3600.0, 9.80665
OUTPUTS = ("braking_force", "heat_stack_temperature_1", "heat_stack_temperature_2", "brake_heat",
           "tire_slip_energy", "slip", "brake_pressure", "anti_skid_release")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("fmu")
    ap.add_argument("--mass-kg", type=float, default=68_000.0)
    ap.add_argument("--speed-kt", type=float, default=170.0)
    ap.add_argument("--ambient-k", type=float, default=300.0)
    ap.add_argument("--record", default=None, help="FILE.npz: every step's inputs and outputs")
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="a parameter to set")
    a = ap.parse_args()
    md = read_model_description(a.fmu, validate=True)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    dt = float(next(v.start for v in md.modelVariables if v.name == "dt"))
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(a.fmu), modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName="gear")
    fmu.instantiate(loggingOn=True)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    v, m = a.speed_kt * KT, a.mass_kg
    fmu.setReal([vr["initial_ground_speed"]], [v])
    for item in a.set:
        name, value = item.split("=")
        fmu.setReal([vr[name]], [float(value)])
    try:
        fmu.exitInitializationMode()
    except Exception as exc:  # noqa: BLE001 - report the FMU's refusal and stop
        print(json.dumps({"refused": str(exc), "status": getattr(exc, "status", None)}), flush=True)
        _exit()
    load = 0.91 * m * G0 / 2
    out_refs = [vr[k] for k in OUTPUTS[:-1]]
    t = x = 0.0
    rows, peak, t0 = [], 0.0, time.perf_counter()
    while v > 0.5:
        fmu.setReal([vr["ground_speed"], vr["normal_load"], vr["pedal"], vr["airspeed"], vr["ambient_temperature"]],
                    [v, load, 1.0, v, a.ambient_k])
        fmu.doStep(t, dt)
        got = fmu.getReal(out_refs) + fmu.getInteger([vr["anti_skid_release"]])
        rows.append([t, v, load, a.ambient_k, *got])
        peak = max(peak, got[1], got[2])
        x += v * dt
        v -= 2.0 * got[0] / m * dt
        t += dt
    wall = time.perf_counter() - t0
    fmu.terminate()
    fmu.freeInstance()
    if a.record:
        np.savez(a.record, columns=np.array(["time_s", "ground_speed_mps", "normal_load_n", "ambient_k", *OUTPUTS]),
                 rows=np.array(rows))
    print(json.dumps({"steps": len(rows), "stop_time_s": t, "braking_distance_m": x, "peak_temp_k": peak,
                      "brake_heat_j": rows[-1][7], "tire_slip_energy_j": rows[-1][8],
                      "kinetic_energy_j": 0.5 * m * (a.speed_kt * KT) ** 2,
                      "us_per_step": wall / len(rows) * 1e6}))
    _exit()


def _exit() -> None:
    """End the process without Python's teardown: pythonfmu 0.7's library can corrupt the heap
    when the interpreter finalises after an FMU was used (NTNU-IHB/PythonFMU#228); the output is
    flushed first."""
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(0)


if __name__ == "__main__":
    main()
