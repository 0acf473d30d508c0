"""Benchmark: the coupled JSBSim + brake-model RTO against a bare JSBSim run of the same derived
airplane for the same number of steps with no Python model. Targets: at most 1.5x slower than
bare, and at least 500x faster than real time. Both figures are measured in this one run."""
from __future__ import annotations

import os
import shutil
import tempfile
import time

import jsbsim

from brake_model.jsbsim_adapter import HZ, RtoConditions, _derive_aircraft, _QuietStdout, run_rto
from brake_model.params import load_aircraft
from brake_model.units import KT


def bare(ac, mass: float, steps: int) -> float:
    work = tempfile.mkdtemp()
    try:
        name = _derive_aircraft(ac, mass, work)
        root = jsbsim.get_default_root_dir()
        with _QuietStdout():
            fdm = jsbsim.FGFDMExec(None)
            fdm.set_debug_level(0)
            fdm.load_model_with_paths(name, work, os.path.join(root, "engine"), os.path.join(root, "systems"))
        fdm.set_dt(1.0 / HZ)
        fdm["ic/h-agl-ft"] = 3.3
        fdm["ic/vc-kts"] = 0.0
        fdm.run_ic()
        fdm.get_propulsion().init_running(-1)
        fdm.do_trim(2)
        fdm["fcs/throttle-cmd-norm[0]"] = 1.0
        fdm["fcs/throttle-cmd-norm[1]"] = 1.0
        t0 = time.perf_counter()
        for _ in range(steps):
            fdm.run()
        return time.perf_counter() - t0
    finally:
        shutil.rmtree(work, ignore_errors=True)


def main() -> None:
    ac = load_aircraft("B737-400")
    best_c, best_b, steps, sim = None, None, 0, 0.0
    for _ in range(3):
        r = run_rto(ac, RtoConditions(mass=68_000.0, v1=150 * KT, vef=145 * KT))
        steps, sim = r.summary["steps"], r.summary["steps"] / HZ
        c = r.summary["wall_time_s"]
        b = bare(ac, 68_000.0, steps)
        best_c = c if best_c is None else min(best_c, c)
        best_b = b if best_b is None else min(best_b, b)
    ratio = best_c / best_b
    print(f"coupled RTO: {steps} steps ({sim:.1f} s simulated) in {best_c:.3f} s -> {sim / best_c:,.0f}x real time "
          f"(target 500x: {'OK' if sim / best_c >= 500 else 'NOT MET'})")
    print(f"bare JSBSim, same airplane and steps: {best_b:.3f} s; coupled / bare = {ratio:.2f} "
          f"(target <= 1.5: {'OK' if ratio <= 1.5 else 'NOT MET'})")


if __name__ == "__main__":
    main()
