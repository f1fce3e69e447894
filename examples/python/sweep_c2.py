#!/usr/bin/env python3
"""Residual dent against c2: scenarios/poke.toml (a 9x9x5 block on a fixed base,
its top centre pressed with 270 N for 1 s, watched until t = 6 s) for a sweep of
the series damper c2, the element that makes the deformation permanent.

For each c2 it records the dent of the top centre at release and at the end
(the residual), writes sweep_c2.csv and plots sweep_c2.png with gnuplot (or
matplotlib; without either it skips the plot). It exits 1 if the dents do not
behave as the three-element model says: a residual dent that is positive,
smaller than the dent at release, and shrinking as c2 grows.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/sweep_c2.py --out out/sweep_c2
"""
import argparse
import pathlib
import shutil
import subprocess
import sys

import rheo

ROOT = pathlib.Path(__file__).resolve().parents[2]


def dents(scenario, c2, engine):
    """(dent at release, residual dent) of the top centre, m, for one c2."""
    s = scenario.copy()
    k1, c1, _ = s.materials[0]
    s.set_material(k1=k1, c1=c1, c2=c2)
    load = s.loads[0]
    centre = int(load["vertices"][len(load["vertices"]) // 2])
    rest_z = s.rest_positions[centre, 2]
    sim = rheo.Simulation(s, engine=engine)
    release = round(load["end"] / s.time_step)
    sim.advance(release)
    at_release = rest_z - sim.positions[centre, 2]
    sim.advance(s.steps - release)
    return at_release, rest_z - sim.positions[centre, 2]


def plot(csv, png):
    """Draws residual and release dents against c2; returns what drew it, or None."""
    if shutil.which("gnuplot"):
        script = f"""set terminal pngcairo size 800,500
set output '{png}'
set datafile separator ','
set logscale x
set xlabel 'c2 (N s/m)'
set ylabel 'dent of the top centre (m)'
plot '{csv}' skip 1 using 1:2 with linespoints title 'at release', '' skip 1 using 1:3 with linespoints title 'residual'
"""
        subprocess.run(["gnuplot"], input=script, text=True, check=True)
        return "gnuplot"
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    import numpy as np
    data = np.loadtxt(csv, delimiter=",", skiprows=1)
    plt.semilogx(data[:, 0], data[:, 1], "o-", label="at release")
    plt.semilogx(data[:, 0], data[:, 2], "o-", label="residual")
    plt.xlabel("c2 (N s/m)")
    plt.ylabel("dent of the top centre (m)")
    plt.legend()
    plt.savefig(png)
    return "matplotlib"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenario", default=str(ROOT / "scenarios" / "poke.toml"))
    ap.add_argument("--engine", default="fast")
    ap.add_argument("--c2", type=float, nargs="+", default=[50, 100, 200, 400, 800, 1600])
    ap.add_argument("--out", default="out/sweep_c2")
    args = ap.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    scenario = rheo.Scenario.load(args.scenario)
    rows = [(c2, *dents(scenario, c2, args.engine)) for c2 in sorted(args.c2)]
    csv = out / "sweep_c2.csv"
    csv.write_text("c2,dent_at_release_m,residual_dent_m\n" + "".join(f"{c},{a:.6g},{r:.6g}\n" for c, a, r in rows))
    for c2, at_release, residual in rows:
        print(f"c2 = {c2:7g} N s/m: dent {at_release:.4f} m at release, {residual:.4f} m residual")
    drawn = plot(csv, out / "sweep_c2.png")
    print(f"wrote {csv}" + (f" and {out / 'sweep_c2.png'} ({drawn})" if drawn else " (no gnuplot or matplotlib: no plot)"))
    problems = [f"c2 = {c:g}: residual {r:.4g} m not in (0, {a:.4g})" for c, a, r in rows if not 0 < r < a]
    problems += [f"residual grows from c2 = {a[0]:g} to {b[0]:g}" for a, b in zip(rows, rows[1:]) if not b[2] < a[2]]
    for p in problems:
        print("unexpected:", p, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
