"""Benchmark: cases per second of a 200-case JSBSim RTO sweep with 1 and with 2 local workers, the
2-worker speed-up (target >= 1.8) and the peak memory of each worker (target < 300 MB). Measured in
one run.

Two rates are printed for each: end to end (cluster start-up, each worker's imports and kernel
load included: about 2 s that do not grow with the sweep), and steady (from the first recorded
case to the last), which is what a large sweep runs at. The speed-up target is checked on the
steady rate; both speed-ups are printed."""
from __future__ import annotations

import resource
import tempfile
import time
from pathlib import Path

from brake_model.sweep import load_config, run_sweep

CONFIG = """
[sweep]
name = "bench-jsbsim"
model = "jsbsim"
outputs = ["accelerate_stop_distance_m", "peak_brake_temp_c"]
[grid]
mass_kg = {start = 50000, stop = 68000, num = 10}
v1_kt = {start = 110, stop = 148, num = 20}
"""


def peak_rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def main() -> None:
    rates, steady, mem = {}, {}, {}
    with tempfile.TemporaryDirectory() as d:
        cfg_path = Path(d) / "bench.toml"
        cfg_path.write_text(CONFIG)
        cfg = load_config(cfg_path)
        for n in (1, 2):
            peaks: list[float] = []
            stamps: list[float] = []

            def sample(done: int, client) -> None:
                stamps.append(time.perf_counter())
                if done % 50 == 0 or done == len(cfg.cases):
                    peaks.extend(client.run(peak_rss_mb).values())
            t0 = time.perf_counter()
            run = run_sweep(cfg, Path(d) / f"out{n}", workers=n, progress=False, on_result=sample)
            wall = time.perf_counter() - t0       # includes cluster start-up
            rates[n] = run.ran / wall
            steady[n] = (len(stamps) - 1) / (stamps[-1] - stamps[0])
            mem[n] = max(peaks) if peaks else float("nan")
            print(f"{n} worker(s): {run.ran} cases in {wall:.1f} s -> {rates[n]:.2f} cases/s end to end, "
                  f"{steady[n]:.2f} cases/s steady; peak memory per worker {mem[n]:.0f} MB "
                  f"(target < 300: {'OK' if mem[n] < 300 else 'NOT MET'})")
    s = steady[2] / steady[1]
    print(f"2-worker speed-up, steady: {s:.2f} (target >= 1.8: {'OK' if s >= 1.8 else 'NOT MET'}); "
          f"end to end: {rates[2] / rates[1]:.2f}")


if __name__ == "__main__":
    main()
