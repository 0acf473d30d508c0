"""Benchmark: how long each command takes end to end (a fresh process, as a user runs it) and its
peak memory, against ``python -c "import numpy, jsbsim"`` measured in the same run. Best of
REPEATS runs each, the baseline's runs between them; the compiled kernels are loaded from numba's cache (one run beforehand fills it).

Targets: vmbe, stop (analytic) and cooling <= 0.3 s (ratio <= 3) and <= 80 MB; rto and stop
--model dynamic <= 0.6 s (ratio <= 6); --help <= 0.2 s.

This script imports nothing heavy itself: a child's peak memory (ru_maxrss) starts from its
parent's size at the fork.
"""
from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time

REPEATS = 5
PY = sys.executable
BASE = [PY, "-c", "import numpy, jsbsim"]
BM = [PY, "-m", "brake_model"]
#: what any process that runs one cached numba function pays (the import, the CPU target's set-up,
#: the cache load; the exit as the command line has it): the floor under a command that runs a
#: compiled kernel
FLOOR_SOURCE = ("import gc, numba\n@numba.njit(cache=True)\ndef f(x):\n    return x + 1\nf(1)\ngc.freeze()\n")
#: as a user's shell has it: Python keeps the bytecode of what it imports (a sandbox or CI that
#: sets PYTHONDONTWRITEBYTECODE would make every start parse every module from source)
ENV = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
COMMANDS = [
    ("--help", BM + ["--help"], 0.2, None, None),
    ("vmbe", BM + ["vmbe", "--aircraft", "B737-400", "--mass-kg", "60000", "--json"], 0.3, 3.0, 80.0),
    ("stop (analytic)", BM + ["stop", "--aircraft", "B737-400", "--mass-kg", "60000", "--brakes-on-gs-kt", "150",
                              "--json"], 0.3, 3.0, 80.0),
    ("cooling", BM + ["cooling", "--brake-temp-c", "500", "--oat-c", "20", "--target-temp-c", "200",
                      "--aircraft", "B737-400", "--h-w-m2k", "25", "--json"], 0.3, 3.0, 80.0),
    ("rto", BM + ["rto", "--aircraft", "B737-400", "--mass-kg", "60000", "--v1-kcas", "140", "--json"], 0.6, 6.0,
     None),
    ("stop --model dynamic", BM + ["stop", "--model", "dynamic", "--aircraft", "B737-400", "--mass-kg", "60000",
                                   "--brakes-on-gs-kt", "150", "--json"], 0.6, 6.0, None),
]


def run(argv: list[str]) -> tuple[float, float]:
    """(wall time [s], peak memory [MB]) of one fresh process."""
    t0 = time.perf_counter()
    p = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=ENV)
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t0
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit(f"{' '.join(argv)} failed: {p.stderr.read().decode()[-300:]}")
    return wall, usage.ru_maxrss / 1024.0


def main() -> None:
    for _, argv, *_ in COMMANDS:        # numba's cache filled, the files in the page cache
        run(argv)
    # the baseline is run between the commands' runs (this machine's speed drifts); best of each
    base_runs: list[tuple[float, float]] = []
    results = []
    for name, argv, t_max, ratio_max, mb_max in COMMANDS:
        runs = []
        for _ in range(REPEATS):
            base_runs.append(run(BASE))
            runs.append(run(argv))
        results.append((name, min(r[0] for r in runs), max(r[1] for r in runs), t_max, ratio_max, mb_max))
    with tempfile.TemporaryDirectory() as folder:
        script = os.path.join(folder, "floor.py")
        with open(script, "w") as f:
            f.write(FLOOR_SOURCE)
        run([PY, script])                  # fills numba's cache next to it
        floor = min(run([PY, script])[0] for _ in range(REPEATS))
    base, base_mb = min(r[0] for r in base_runs), max(r[1] for r in base_runs)
    print(f"baseline python -c 'import numpy, jsbsim': {base:.3f} s, {base_mb:.0f} MB")
    print(f"numba floor (one cached trivial njit function):      {floor:.3f} s, ratio {floor / base:.2f}")
    for name, t, mb, t_max, ratio_max, mb_max in results:
        verdict = [f"time {'OK' if t <= t_max else 'NOT MET'} (<= {t_max:g} s)"]
        if ratio_max is not None:
            verdict.append(f"ratio {'OK' if t / base <= ratio_max else 'NOT MET'} (<= {ratio_max:g})")
        if mb_max is not None:
            verdict.append(f"memory {'OK' if mb <= mb_max else 'NOT MET'} (<= {mb_max:g} MB)")
        print(f"{name:<22} {t:6.3f} s  ratio {t / base:5.2f}  {mb:5.0f} MB   " + "; ".join(verdict))


if __name__ == "__main__":
    main()
