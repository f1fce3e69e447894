"""A run through Python equals `rheo run --dump-final` bit for bit (every
position and velocity, and the state hash) for the same scenario, engine and
threads, whatever the advance() calls."""
import re
import subprocess

import numpy as np
import pytest

import rheo

CASES = [  # scenario, engine, threads, steps
    ("poke.toml", "reference", 1, 1500),
    ("poke.toml", "fast", 1, 1500),
    ("poke.toml", "fast", 2, 1500),
    ("poke.toml", "fixed", 1, 800),
    ("press_tool.toml", "reference", 1, 1200),
    ("press_tool.toml", "fast", 2, 1200),
    ("sheet2d.toml", "reference", 1, 1000),
    ("sheet2d.toml", "fast", 1, 1000),
    ("liver_poke.toml", "reference", 1, 300),
    ("liver_poke.toml", "fast", 2, 300),
    ("cube9.toml", "fast", 2, 2000),
]


def cli_final(cli, path, engine, threads, steps, tmp_path):
    dump = tmp_path / "final.csv"
    out = subprocess.run([cli, "run", str(path), "--engine", engine, "--threads", str(threads), "--steps", str(steps),
                          "--no-output", "--dump-final", str(dump)], capture_output=True, text=True, check=True)
    table = np.loadtxt(dump, delimiter=",", skiprows=1, dtype=np.float64)
    return table[:, 1:4], table[:, 4:7], int(re.search(r"state hash ([0-9a-f]{16})", out.stdout).group(1), 16)


def bits(a):
    return np.ascontiguousarray(a).view(np.uint64)


@pytest.mark.parametrize("name, engine, threads, steps", CASES)
def test_python_run_equals_dump_final(cli, scenarios, tmp_path, name, engine, threads, steps):
    path = scenarios / name
    x, v, hash_ = cli_final(cli, path, engine, threads, steps, tmp_path)
    sim = rheo.Simulation(rheo.Scenario.load(str(path)), engine=engine, threads=threads)
    sim.advance(steps // 3)
    sim.advance(steps - steps // 3)
    assert sim.step == steps
    assert np.array_equal(bits(sim.positions), bits(x))
    assert np.array_equal(bits(sim.velocities), bits(v))
    assert sim.hash() == hash_
