"""Medians of bench/dist/scaling.sh's CSV (docs/distributed.md).

usage: summarize.py SCALING.csv

Per object and configuration: the median wall time per step over the rounds,
the load averages seen, and for 2-rank runs the median per rank of computing,
computing while the words fly, waiting for ghosts and the blow-up check (us per
step) and the bytes sent per step.
"""
import csv
import statistics
import sys


def med(rows, key):
    values = [float(r[key]) for r in rows if r[key]]
    return statistics.median(values) if values else float("nan")


def main():
    rows = list(csv.DictReader(open(sys.argv[1])))
    groups = {}
    for r in rows:
        groups.setdefault((r["object"], r["config"], r["rank"]), []).append(r)
    print("object,config,rank,runs,median_us_per_step,load1_min,load1_max,compute_us,overlapped_us,wait_us,check_us,bytes_per_step")
    for (obj, config, rank), g in groups.items():
        loads = [float(r["load1"]) for r in g]
        print(f"{obj},{config},{rank},{len(g)},{med(g, 'us_per_step'):.4g},{min(loads):.1f},{max(loads):.1f},"
              f"{med(g, 'compute_us'):.4g},{med(g, 'overlapped_us'):.4g},{med(g, 'wait_us'):.4g},"
              f"{med(g, 'check_us'):.4g},{g[0]['bytes_per_step']}")


main()
