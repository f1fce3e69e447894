"""rheo.hw.plan and rheo.fixed.explore: the same dicts as the CLI's --json,
and the CLI's messages for bad options."""
import json
import subprocess

import pytest

import rheo
import rheo.hw
from rheo.fixed import explore


def cli_json(cli, *args, cwd=None):
    out = subprocess.run([cli, *args, "--json"], capture_output=True, text=True, cwd=cwd)
    assert out.returncode in (0, 2), out.stderr
    return json.loads(out.stdout)


@pytest.mark.parametrize(
    "kwargs, args",
    [
        (dict(lattice=(9, 9, 9), modules=1, clock=33e6), ["--lattice", "9x9x9", "--modules", "1", "--clock", "33e6"]),
        (dict(lattice=(15, 15, 16), modules=4, clock=66e6, partition="slab"),
         ["--lattice", "15x15x16", "--modules", "4", "--clock", "66e6", "--partition", "slab"]),
        (dict(lattice=(15, 15, 16), modules=4, grid=(2, 2)), ["--lattice", "15x15x16", "--modules", "4", "--grid", "2x2"]),
        (dict(lattice=(16, 16, 16)), ["--lattice", "16x16x16"]),
        (dict(), []),
        (dict(sets=["device.bram_count=288"], modules=2, axis="x"),
         ["--set", "device.bram_count=288", "--modules", "2", "--axis", "x"]),
    ],
)
def test_plan_equals_the_cli(cli, kwargs, args):
    assert rheo.hw.plan(**kwargs) == cli_json(cli, "hw", "plan", *args)


def test_plan_of_a_mesh_and_a_scenario(cli, test_data, scenarios):
    mesh = str(test_data / "meshes" / "ellipsoid_fine.msh")
    metis = rheo.hw.plan(mesh=mesh, modules=8, partition="metis")
    assert metis == cli_json(cli, "hw", "plan", "--mesh", mesh, "--modules", "8", "--partition", "metis")
    assert metis["edges_crossing"] < rheo.hw.plan(mesh=mesh, modules=8, partition="slab")["edges_crossing"]
    path = str(scenarios / "poke.toml")
    assert rheo.hw.plan(rheo.Scenario.load(path), modules=2) == cli_json(cli, "hw", "plan", path, "--modules", "2")


def test_plan_keys_and_figures():
    p = rheo.hw.plan(lattice=(9, 9, 9), modules=1, clock=33e6)
    for key in ("masses", "edges", "edges_internal", "edges_crossing", "cycles_tem", "cycles_mpm", "cycles_total",
                "step_time_s", "max_rate_hz", "bram_per_module", "bram_total", "fits"):
        assert key in p
    assert p["cycles_total"] == 4499 and p["fits"] is True
    big = rheo.hw.plan(lattice=(16, 16, 16))
    assert big["fits"] is False and "over" in big["fit"]["problem"]


@pytest.mark.parametrize(
    "kwargs, needle",
    [
        (dict(lattice=(9, 9, 9), modules=0), "--modules: must be >= 1, got 0"),
        (dict(lattice=(9, 9, 9), clock=0.0), "--clock: must be > 0 Hz, got 0"),
        (dict(lattice=(9, 9, 9), partition="random"), "--partition"),
        (dict(lattice=(9, 9, 9), axis="w"), "--axis: x, y or z, got 'w'"),
        (dict(lattice=(9, 9, 9), grid=(2, 2, 2, 2)), "--grid 2x2x2x2: needs 2 or 3 counts"),
        (dict(lattice=(9, 9, 9), sets=["device.bram_count=0"]), "device.bram_count"),
        (dict(lattice=(9,)), "lattice 9: lattice needs 2 (triangles) or 3 (tetrahedra) vertex counts"),
        (dict(lattice=(9, 9, 9), mesh="x.msh"), "hw.plan: give one of scenario, lattice or mesh"),
    ],
)
def test_plan_errors(kwargs, needle):
    with pytest.raises(rheo.Error) as info:
        rheo.hw.plan(**kwargs)
    assert needle in str(info.value)


def test_explore_equals_the_cli(cli, tmp_path):
    s = rheo.Scenario.default()
    got = explore(s, quick=True, steps=150, out=str(tmp_path / "py"))
    want = cli_json(cli, "fixed", "explore", "--quick", "--steps", "150", "--out", str(tmp_path / "cli"))
    for j in (got, want):
        assert j.pop("csv").endswith("/explore.csv") and j.pop("png").endswith("/explore.png")
    assert got == want
    assert got["experiment"] == "explore" and got["steps"] == 150 and len(got["candidates"]) > 5
    assert (tmp_path / "py" / "explore.csv").exists()


def test_explore_errors(tmp_path):
    s = rheo.Scenario.default()
    s.set("fixed.rounding", '"sideways"')
    with pytest.raises(rheo.Error, match="rounding"):
        explore(s, quick=True, steps=10, out=str(tmp_path))
