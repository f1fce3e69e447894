// The Python module `rheo` (docs/python.md): scenarios, simulations on every
// engine, tools, the hardware planner and the format explorer, over the
// public C++ API (include/rheo/) with numpy arrays.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "errors.hpp"
#include "rheo/engine.hpp"

namespace rheo::python {
void bindScenario(py::module_& m);
void bindSimulation(py::module_& m);
void bindPlanner(py::module_& m);
}  // namespace rheo::python

PYBIND11_MODULE(rheo, m) {
  namespace py = pybind11;
  using namespace rheo::python;
  m.doc() =
      "rheo: real-time simulation of rheological soft objects. Scenarios (Scenario, lattice, mesh), simulations on "
      "the engines (Simulation, engines), tools, the hardware planner (hw.plan) and the format explorer "
      "(fixed.explore). Arrays are numpy float64 (N, 3) in vertex id order, always copies. docs/python.md.";
  m.attr("__version__") = RHEO_VERSION;
  registerErrors(m);
  m.def(
      "engines",
      [] {
        py::dict out;
        for (const auto& [name, description] : rheo::engineList()) out[py::str(name)] = description;
        return out;
      },
      "The engines built in, {name: one-line description}, sorted by name (as `rheo engines`).");
  bindScenario(m);
  bindSimulation(m);
  bindPlanner(m);
}
