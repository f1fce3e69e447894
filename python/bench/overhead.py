#!/usr/bin/env python3
"""Binding overhead of sim.advance(n) against the C++ engine driven directly
(rheo_bench_advance, the same calls without Python), side by side in one run:
rounds alternate a C++ process and the same steps in this interpreter; each
side reports the median wall time of advance(n) over all its reps.

    PYTHONPATH=build/release/python /usr/bin/python3 python/bench/overhead.py \\
        --direct build/release/python/rheo_bench_advance bench/results/lattice15x15x16.toml
"""
import argparse
import statistics
import subprocess
import sys
import time

import rheo


def python_side(path, engine, threads, n, reps, warm):
    sim = rheo.Simulation(rheo.Scenario.load(path), engine=engine, threads=threads)
    sim.advance(warm)
    times = []
    for _ in range(reps):
        t0 = time.perf_counter()
        sim.advance(n)
        times.append(time.perf_counter() - t0)
    return times


def direct_side(binary, path, engine, threads, n, reps, warm):
    out = subprocess.run([binary, path, engine, str(threads), str(n), str(reps), str(warm)],
                         capture_output=True, text=True, check=True)
    return [float(line) for line in out.stdout.split()]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scenario")
    ap.add_argument("--direct", required=True, help="the rheo_bench_advance program of the same build")
    ap.add_argument("--engine", default="fast")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--n", type=int, default=1000, help="steps per advance call")
    ap.add_argument("--reps", type=int, default=20, help="advance calls per round and side")
    ap.add_argument("--warm", type=int, default=2000, help="steps before the timed calls")
    ap.add_argument("--rounds", type=int, default=8)
    a = ap.parse_args()
    py, cc = [], []
    for _ in range(a.rounds):
        cc += direct_side(a.direct, a.scenario, a.engine, a.threads, a.n, a.reps, a.warm)
        py += python_side(a.scenario, a.engine, a.threads, a.n, a.reps, a.warm)
    mp, mc = statistics.median(py), statistics.median(cc)
    print(f"{a.scenario}, engine {a.engine}, {a.threads} thread(s), advance({a.n}) x {len(py)} per side:")
    print(f"  C++ direct: median {mc * 1e6:.2f} us per call ({mc / a.n * 1e6:.3f} us/step), min {min(cc) * 1e6:.2f} us")
    print(f"  Python    : median {mp * 1e6:.2f} us per call ({mp / a.n * 1e6:.3f} us/step), min {min(py) * 1e6:.2f} us")
    print(f"  overhead  : {100 * (mp / mc - 1):+.2f} % (median), {100 * (min(py) / min(cc) - 1):+.2f} % (min), "
          f"{(mp - mc) * 1e6:+.2f} us per call (median)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
