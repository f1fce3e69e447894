#!/usr/bin/python3
"""Speed of `rheo serve` with and without a watching client, in one run
(docs/live.md "Speed"). Not a test: it prints JSON.

    bench/serve_bench.py RHEO [SCENARIO] [--engine fast] [--threads 2] [--phase 5]
                         [--rounds 3] [--rate HZ | --unpaced] [--out FILE]

One server runs for the whole benchmark; phases alternate idle (no client)
and watch (one WebSocket client that reads every message), `rounds` of each,
`phase` seconds each; the ratio is the median over rounds of watch / idle
(short alternating phases, so that other work on a shared machine hits both). A phase's step rate is the step difference of two
GET /api/state answers over their monotonic time difference. Frame latency
is measured twice: by the server (step finished -> frame written to the
socket, its exit line over the whole run) and by the client (step finished
-> frame received, from the frame's steady-clock wall time; same machine).
"""
import argparse
import asyncio
import http.client
import json
import platform
import re
import signal
import struct
import subprocess
import sys
import time

import websockets


def state(port):
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=30)
    c.request("GET", "/api/state")
    j = json.loads(c.getresponse().read())
    c.close()
    return j


def rate_over(port, seconds, during=None):
    s0, t0 = state(port)["step"], time.monotonic()
    if during is None:
        time.sleep(seconds)
    else:
        during(seconds)
    s1, t1 = state(port)["step"], time.monotonic()
    return (s1 - s0) / (t1 - t0)


def percentile(values, p):
    v = sorted(values)
    return v[min(len(v) - 1, max(0, int(-(-p * len(v) // 1)) - 1))] if v else 0.0


async def watch(port, seconds, latencies, counts):
    async with websockets.connect(f"ws://127.0.0.1:{port}/ws", max_size=None) as ws:
        t0 = time.monotonic()
        frames = 0
        while time.monotonic() - t0 < seconds:
            m = await asyncio.wait_for(ws.recv(), 10)
            if isinstance(m, bytes):
                wall = struct.unpack_from("<d", m, 24)[0]
                latencies.append(time.monotonic() - wall)
                frames += 1
        counts.append(frames / (time.monotonic() - t0))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("rheo")
    ap.add_argument("scenario", nargs="?", default="bench/results/lattice15x15x16.toml")
    ap.add_argument("--engine", default="fast")
    ap.add_argument("--threads", default="2")
    ap.add_argument("--phase", type=float, default=3.0)
    ap.add_argument("--rounds", type=int, default=8)
    ap.add_argument("--rate", default=None, help="steps/s (default: --unpaced)")
    ap.add_argument("--out", default=None)
    a = ap.parse_args()

    pacing = ["--rate", a.rate] if a.rate else ["--unpaced"]
    cmd = [a.rheo, "serve", a.scenario, "--engine", a.engine, "--threads", a.threads, "--port", "0",
           "--duration", str(2 * a.rounds * a.phase + 60), *pacing]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        first = proc.stdout.readline()
        port = int(re.search(r"http://127\.0\.0\.1:(\d+)/", first).group(1))
        time.sleep(1.0)  # warm-up
        idle, watched, latencies, frame_rates = [], [], [], []
        for _ in range(a.rounds):
            idle.append(rate_over(port, a.phase))
            watched.append(rate_over(port, a.phase,
                                     lambda s: asyncio.run(watch(port, s, latencies, frame_rates))))
    finally:
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=30)
    summary = (first + out).strip().splitlines()
    server = re.search(r"frame latency p50 ([\d.]+) ms, p99 ([\d.]+) ms, max ([\d.]+) ms", out)
    ratios = [w / i for w, i in zip(watched, idle)]
    result = {
        "command": " ".join(["bench/serve_bench.py"] + sys.argv[1:]),
        "serve_command": " ".join(cmd),
        "machine": platform.node(),
        "cpus": len(__import__("os").sched_getaffinity(0)),
        "loadavg_1min": float(open("/proc/loadavg").read().split()[0]),
        "idle_steps_per_s": idle,
        "watched_steps_per_s": watched,
        "watched_over_idle_median": percentile(ratios, 0.5),
        "watched_over_idle_per_round": ratios,
        "median_idle_steps_per_s": percentile(idle, 0.5),
        "median_watched_steps_per_s": percentile(watched, 0.5),
        "frames_per_s_received": frame_rates,
        "client_frame_latency_ms": {"p50": 1e3 * percentile(latencies, 0.5), "p99": 1e3 * percentile(latencies, 0.99),
                                    "max": 1e3 * max(latencies), "frames": len(latencies)},
        "server_frame_latency_ms": dict(zip(("p50", "p99", "max"), map(float, server.groups()))) if server else None,
        "server_output": summary,
        "server_stderr": err.strip().splitlines(),
        "exit_code": proc.returncode,
    }
    text = json.dumps(result, indent=2)
    print(text)
    if a.out:
        with open(a.out, "w") as f:
            f.write(text + "\n")
    return 0 if proc.returncode == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
