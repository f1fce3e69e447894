"""rheo.Scenario, rheo.lattice, rheo.mesh: loading, building in code,
array attributes (copies, shapes, dtypes) and errors."""
import copy

import numpy as np
import pytest

import rheo


def test_load_and_from_toml_agree(scenarios):
    path = scenarios / "poke.toml"
    a = rheo.Scenario.load(str(path))
    b = rheo.Scenario.from_toml(path.read_text(), str(path))
    assert a.name == b.name == "poke"
    assert (a.vertex_count, a.edge_count, a.steps) == (405, 1940, 6000)
    assert np.array_equal(a.rest_positions, b.rest_positions)
    assert np.array_equal(a.materials, b.materials)
    assert a.materials[0].tolist() == [250.0, 20.0, 400.0]
    assert a.fixed.sum() == 81 and a.fixed.dtype == np.bool_
    assert len(a.loads) == 1 and a.loads[0]["force"].tolist() == [0.0, 0.0, -30.0]


def test_default_is_the_paper_cube():
    s = rheo.Scenario.default()
    assert (s.vertex_count, s.edge_count, s.time_step, s.steps) == (729, 3672, 0.001, 30000)
    assert s.origin == "<built-in default>"


def test_lattice_defaults_and_shapes():
    s = rheo.lattice((4, 3, 2), 0.5)
    assert (s.vertex_count, s.dimension) == (24, 3)
    assert s.rest_positions.shape == (24, 3) and s.rest_positions.dtype == np.float64
    assert s.rest_positions[23].tolist() == [1.5, 1.0, 0.5]
    assert s.edges.shape == (s.edge_count, 2) and s.edges.dtype == np.uint32
    assert (s.edges[:, 0] < s.edges[:, 1]).all()
    assert s.cells.shape[1] == 4
    assert s.materials.shape == (s.edge_count, 3)
    assert s.masses.tolist() == [1.0] * 24 and s.time_step == 0.001 and s.steps == 0
    sheet = rheo.lattice((5, 4))
    assert sheet.dimension == 2 and (sheet.cells[:, 3] == 0xFFFFFFFF).all()


def test_attributes_are_copies():
    s = rheo.lattice((3, 3, 3))
    x = s.rest_positions
    x[:] = 7.0
    assert s.rest_positions[0, 0] == 0.0
    m = s.masses
    m[0] = 99.0
    assert s.masses[0] == 1.0


def test_build_in_code():
    s = rheo.lattice((5, 5, 3))
    s.set_material(k1=300.0, c1=25.0, c2=150.0)
    assert (s.materials == [300.0, 25.0, 150.0]).all()
    s.materials = np.tile([200.0, 10.0, 50.0], (s.edge_count, 1))
    assert s.materials[-1].tolist() == [200.0, 10.0, 50.0]
    s.masses = 2.0
    assert (s.masses == 2.0).all()
    s.masses = np.arange(1, 76, dtype=np.float64)
    assert s.masses[74] == 75.0
    s.fixed = s.rest_positions[:, 2] < 0.1
    assert s.fixed.sum() == 25
    s.fix([74])
    assert s.fixed[74]
    s.add_load([70, 71], (0.0, 0.0, -5.0), start=0.0, end=0.5)
    s.add_load(s.rest_positions[:, 0] > 3.5, [1, 0, 0])
    assert [len(l["vertices"]) for l in s.loads] == [2, 15]
    assert s.loads[1]["end"] == float("inf")
    s.clear_loads()
    assert s.loads == []
    s.time_step = 0.002
    s.steps = 10
    s.integrator = "symplectic"
    assert (s.time_step, s.steps, s.integrator) == (0.002, 10, "symplectic")
    assert s.max_stable_step > 0.002
    c = copy.deepcopy(s)
    c.steps = 3
    assert s.steps == 10


def test_mesh(test_data):
    path = test_data / "meshes" / "ellipsoid_fine.msh"
    s = rheo.mesh(str(path))
    assert s.dimension == 3 and s.vertex_count > 100 and s.origin == str(path)


@pytest.mark.parametrize(
    "build, needle",
    [
        (lambda: rheo.Scenario.load("nope.toml"), "nope.toml: cannot open scenario file"),
        (lambda: rheo.Scenario.from_toml("[object]\nlattice = [3, 3]\n", "t.toml"), "t.toml: missing required table"),
        (lambda: rheo.Scenario.from_toml("[time]\nstepz = 1\n", "u.toml"), "u.toml"),
        (lambda: rheo.lattice((1, 3, 3)), "lattice vertex counts must be >= 2"),
        (lambda: rheo.lattice((3, 3), mass=-1.0), "mass must be a finite number > 0"),
        (lambda: rheo.mesh("missing.msh"), "missing.msh"),
    ],
)
def test_bad_input_is_rheo_error(build, needle):
    with pytest.raises(rheo.Error, match=None) as info:
        build()
    assert needle in str(info.value)
    assert isinstance(info.value, ValueError)
    assert "\n" not in str(info.value)


def test_wrong_shapes_and_dtypes_are_value_errors():
    s = rheo.lattice((3, 3, 3))
    cases = [
        ("masses", np.ones(5), "masses: expected shape (27,), got (5,)"),
        ("materials", np.ones((4, 3)), "expected shape"),
        ("materials", ["a", "b", "c"], "expected real numbers"),
        ("fixed", np.ones(27, dtype=np.float64), "expected booleans"),
        ("fixed", np.ones(26, dtype=bool), "expected shape (27,), got (26,)"),
    ]
    for name, value, needle in cases:
        with pytest.raises(ValueError) as info:
            setattr(s, name, value)
        assert needle in str(info.value), (name, str(info.value))
    with pytest.raises(rheo.Error, match="vertex 27 out of range"):
        s.add_load([27], (0, 0, 1))
    with pytest.raises(rheo.Error, match="expected vertex ids"):
        s.add_load([1.5], (0, 0, 1))
    with pytest.raises(rheo.Error, match="end must be greater than start"):
        s.add_load([1], (0, 0, 1), start=1.0, end=0.5)
    with pytest.raises(rheo.Error, match="force: expected shape"):
        s.add_load([1], (0, 1))
    with pytest.raises(rheo.Error, match="integrator"):
        s.integrator = "rk4"
    with pytest.raises(rheo.Error, match="unknown section 'fastt'"):
        s.set("fastt.path", '"general"')
    with pytest.raises(rheo.Error, match="steps: must be >= 0"):
        s.steps = -1


def test_engines_lists_the_registry():
    e = rheo.engines()
    assert {"reference", "fast", "fixed", "hybrid"} <= set(e)
    assert all(isinstance(v, str) and v for v in e.values())
    assert list(e) == sorted(e)


def test_every_name_has_a_docstring():
    """Every public name of the module carries a docstring beyond its signature."""
    objects = [(rheo, "rheo"), (rheo.Scenario, "Scenario"), (rheo.Simulation, "Simulation"), (rheo.hw, "hw"),
               (rheo.fixed, "fixed")]
    missing = []
    for obj, prefix in objects:
        for name in dir(obj):
            if name.startswith("_") and name not in ("__init__",):
                continue
            attr = getattr(obj, name)
            if name == "__init__" and obj is rheo.Scenario:
                continue  # built by load, from_toml, default, lattice, mesh: no constructor
            doc = getattr(attr, "__doc__", None) or ""
            text = "\n".join(line for line in doc.splitlines() if "(" not in line.split(" ")[0] or "->" not in line)
            if len(text.strip()) < 10:
                missing.append(f"{prefix}.{name}")
    assert rheo.__doc__ and not missing, missing
