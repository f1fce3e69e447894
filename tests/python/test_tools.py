"""Tools through Python: set_tool (pull, press, force), remove_tool,
tool_force, the scenario's [[tool]] tables, and their errors."""
import numpy as np
import pytest

import rheo


def block():
    """scenarios/poke.toml's block without its load: 9x9x5, base fixed."""
    s = rheo.lattice((9, 9, 5))
    s.set_material(k1=250.0, c1=20.0, c2=400.0)
    s.fixed = s.rest_positions[:, 2] < 0.1
    return s


def vertex(i, j, k):
    return i + 9 * (j + 9 * k)


def test_pull_first_steps_are_closed_form():
    """From rest the edges pull nothing: v_1 = h K (p - x_0) / m, x_2 = x_0 + h v_1."""
    s = block()
    sim = rheo.Simulation(s)
    v = vertex(4, 4, 4)
    x0 = s.rest_positions[v]
    p = x0 + (0.3, -0.2, 1.0)
    sim.set_tool(7, "pull", vertex=v, position=p, stiffness=500.0)
    assert sim.tool_ids == [7]
    sim.advance(1)
    v1 = 0.001 * 500.0 * (p - x0)
    assert np.array_equal(sim.positions[v], x0)
    assert sim.velocities[v] == pytest.approx(v1, abs=1e-15)
    assert sim.tool_force(7) == pytest.approx(500.0 * (p - x0), abs=1e-12)
    sim.advance(1)
    assert sim.positions[v] == pytest.approx(x0 + 0.001 * v1, abs=1e-15)


def test_press_leaves_a_dent_and_only_pushes():
    s = block()
    sim = rheo.Simulation(s)
    path = [(0.0, 4, 4, 5.2), (0.3, 4, 4, 4.4), (1.0, 4, 4, 4.4), (1.3, 4, 4, 7.0)]
    sim.set_tool(0, "press", position=(4, 4, 5.2), radius=1.0, stiffness=5000.0, damping=50.0, path=path)
    peak = 0.0
    for _ in range(100):
        sim.advance(10)
        fz = sim.tool_force(0)[2]
        assert fz <= 1e-12
        peak = max(peak, -fz)
    assert peak > 0
    sim.advance(4000)
    assert not sim.tool_force(0).any()
    assert np.linalg.norm(sim.positions - s.rest_positions, axis=1).max() > 0.02


def test_force_tool_and_remove():
    s = block()
    a, b = rheo.Simulation(s), rheo.Simulation(s)
    a.set_tool(2, "force", vertices=[vertex(4, 4, 4), vertex(1, 1, 4)], forces=[(0, 0, -30.0), (5.0, 0, 0)])
    f = np.zeros((s.vertex_count, 3))
    f[vertex(4, 4, 4)] = (0, 0, -30.0)
    f[vertex(1, 1, 4)] = (5.0, 0, 0)
    b.external_forces = f
    a.advance(300)
    b.advance(300)
    assert a.hash() == b.hash()
    assert a.tool_force(2).tolist() == [5.0, 0.0, -30.0]
    assert a.remove_tool(2) and not a.remove_tool(2)
    assert b.remove_tool(-1) and not b.external_forces.any()
    a.advance(100)
    b.advance(100)
    assert a.hash() == b.hash()


def test_fast_engine_follows_the_reference_with_tools():
    s = block()
    ref, fast = rheo.Simulation(s), rheo.Simulation(s, engine="fast", threads=2)
    for sim in (ref, fast):
        sim.set_tool(0, "press", position=(4, 4, 4.6), radius=1.0, stiffness=4000.0, damping=40.0)
        sim.set_tool(1, "pull", vertex=vertex(2, 2, 4), position=(1, 1, 6), stiffness=800.0, damping=20.0)
        sim.advance(600)
    scale = np.linalg.norm(ref.positions - s.rest_positions, axis=1).max()
    assert scale > 0.1
    assert np.abs(ref.positions - fast.positions).max() < 1e-4 * scale


def test_scenario_tools_are_set(scenarios):
    sim = rheo.Simulation(rheo.Scenario.load(str(scenarios / "press_tool.toml")))
    assert sim.tool_ids == [0]
    sim.advance(400)
    assert sim.tool_force(0)[2] < 0


def test_tool_errors():
    sim = rheo.Simulation(block())
    cases = [
        (dict(id=0, kind="pull", vertex=10, position=(0, 0, 0), stiffness=1e7), "tool 0: tool stiffness 1e+07 N/m is too stiff for the step: h sqrt(K/m)"),
        (dict(id=0, kind="pull", vertex=405), "set_tool: vertex: vertex 405 out of range (the object has 405 vertices)"),
        (dict(id=0, kind="pull"), "set_tool: a pull needs vertex"),
        (dict(id=0, kind="press", radius=0.0), "tool 0: tool radius must be finite and > 0"),
        (dict(id=0, kind="grab"), "set_tool: kind must be \"pull\", \"press\" or \"force\""),
        (dict(id=-1, kind="pull", vertex=1), "set_tool: tool id must be >= 0 (-1 holds external_forces)"),
        (dict(id=0, kind="press", radius=1.0, path=[(0, 1, 2)]), "set_tool: path: expected shape (n, 4), got (1, 3)"),
        (dict(id=0, kind="press", radius=1.0, path=[(1, 0, 0, 0), (1, 0, 0, 1)]), "tool path: times must increase"),
        (dict(id=0, kind="force", vertices=[1, 2], forces=[(0, 0, 1)]), "set_tool: forces: expected shape (2, 3), got (1, 3)"),
        (dict(id=0, kind="force", vertices=[1]), "set_tool: a force needs vertices and forces"),
        (dict(id=0, kind="pull", vertex=1, position=(0, 0)), "set_tool: position: expected shape (3,), got (2,)"),
    ]
    for kwargs, needle in cases:
        with pytest.raises(rheo.Error) as info:
            sim.set_tool(**kwargs)
        assert needle in str(info.value), (kwargs, str(info.value))
    assert sim.tool_ids == []
    fixed = rheo.Simulation(block(), engine="fixed")
    with pytest.raises(rheo.Error, match="engine 'fixed' does not take tools"):
        fixed.set_tool(0, "pull", vertex=1, position=(0, 0, 0))
