#!/usr/bin/env python3
"""Binding overhead of sim.advance(n) against the same engine driven directly
in C++ (librheo_bench_direct.so: the library calls the module makes, loaded
with ctypes into this interpreter). Both engines step the same scenario from
rest side by side, call for call (C++, Python, C++, ...), so that a busy
machine slows both alike; it reports the median time of a call on each side.

    PYTHONPATH=build/release/python /usr/bin/python3 python/bench/overhead.py \\
        --direct build/release/python/librheo_bench_direct.so bench/results/lattice15x15x16.toml
"""
import argparse
import ctypes
import statistics
import sys
import time

import rheo


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scenario")
    ap.add_argument("--direct", required=True, help="librheo_bench_direct.so of the same build")
    ap.add_argument("--engine", default="fast")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--n", type=int, default=1000, help="steps per advance call")
    ap.add_argument("--calls", type=int, default=200, help="timed calls per side")
    ap.add_argument("--warm", type=int, default=2000, help="steps before the timed calls")
    a = ap.parse_args()
    lib = ctypes.CDLL(a.direct)  # a CDLL call releases the GIL, as sim.advance does
    lib.rheo_direct_open.restype = ctypes.c_void_p
    lib.rheo_direct_open.argtypes = [ctypes.c_char_p, ctypes.c_char_p, ctypes.c_int]
    lib.rheo_direct_advance.argtypes = [ctypes.c_void_p, ctypes.c_longlong]
    lib.rheo_direct_close.argtypes = [ctypes.c_void_p]
    direct = lib.rheo_direct_open(a.scenario.encode(), a.engine.encode(), a.threads)
    assert direct, "rheo_direct_open refused the scenario or engine"
    sim = rheo.Simulation(rheo.Scenario.load(a.scenario), engine=a.engine, threads=a.threads)
    assert lib.rheo_direct_advance(direct, a.warm) == 0
    sim.advance(a.warm)
    cc, py = [], []
    for _ in range(a.calls):
        t0 = time.perf_counter()
        assert lib.rheo_direct_advance(direct, a.n) == 0
        t1 = time.perf_counter()
        sim.advance(a.n)
        t2 = time.perf_counter()
        cc.append(t1 - t0)
        py.append(t2 - t1)
    lib.rheo_direct_close(direct)
    mc, mp = statistics.median(cc), statistics.median(py)
    ratios = sorted(p / c for p, c in zip(py, cc))
    print(f"{a.scenario}, engine {a.engine}, {a.threads} thread(s), advance({a.n}) x {a.calls} per side:")
    print(f"  C++ direct: median {mc * 1e6:.2f} us per call ({mc / a.n * 1e6:.3f} us/step), min {min(cc) * 1e6:.2f} us")
    print(f"  Python    : median {mp * 1e6:.2f} us per call ({mp / a.n * 1e6:.3f} us/step), min {min(py) * 1e6:.2f} us")
    print(f"  overhead  : {100 * (mp / mc - 1):+.2f} % (medians), {100 * (statistics.median(ratios) - 1):+.2f} % "
          f"(median of the per-pair ratios), {(mp - mc) * 1e6:+.2f} us per call")
    return 0


if __name__ == "__main__":
    sys.exit(main())
