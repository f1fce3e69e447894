#!/usr/bin/env python3
"""Time to read sim.positions (a new (N, 3) float64 copy) on a large lattice,
per engine, beside numpy copying an array of the same size (the floor).

    PYTHONPATH=build/release/python /usr/bin/python3 python/bench/read_positions.py --counts 100 100 100
"""
import argparse
import statistics
import sys
import time
import warnings

import numpy as np

import rheo


def median_ms(f, reps):
    times = []
    for _ in range(reps):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return 1e3 * statistics.median(times), 1e3 * min(times)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--counts", type=int, nargs=3, default=[100, 100, 100])
    ap.add_argument("--engines", nargs="+", default=["reference", "fast"])
    ap.add_argument("--reps", type=int, default=30)
    a = ap.parse_args()
    s = rheo.lattice(tuple(a.counts))
    print(f"lattice {'x'.join(map(str, a.counts))}: {s.vertex_count} vertices, {s.edge_count} edges")
    floor = np.ones((s.vertex_count, 3))
    print("  numpy copy of (N, 3) float64: median %.2f ms, min %.2f ms" % median_ms(floor.copy, a.reps))
    for engine in a.engines:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            sim = rheo.Simulation(s, engine=engine, threads=1, force=True)
        sim.advance(1)
        for name in ("positions", "velocities"):
            med, low = median_ms(lambda: getattr(sim, name), a.reps)
            print(f"  {engine:9s} sim.{name:10s}: median {med:.2f} ms, min {low:.2f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
