// rheo.hw.plan and rheo.fixed.explore: the planner's and the explorer's JSON
// reports (the library's, the same keys as `--json`), as dicts.
#include <pybind11/stl.h>

#include "errors.hpp"
#include "rheo/paper/experiments.hpp"
#include "rheo/hw/options.hpp"
#include "rheo/hw/report.hpp"
#include "rheo/hw/search.hpp"
#include "rheo/mesh.hpp"
#include "rheo/scenario.hpp"

namespace rheo::python {

using namespace pybind11::literals;

namespace {

py::object fromJson(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

/// The object of a plan: a scenario, a lattice, a mesh or the default.
struct PlanObject {
  Mesh mesh;
  std::string name;
  const ConfigSection* hwSection = nullptr;
};

PlanObject planObject(const Scenario* scenario, const std::optional<std::vector<int>>& lattice,
                      const std::optional<std::string>& mesh, Scenario& fallback) {
  if ((scenario != nullptr) + lattice.has_value() + mesh.has_value() > 1)
    throw BadInput("hw.plan: give one of scenario, lattice or mesh");
  if (lattice) {
    const std::string text = countsText(*lattice);
    auto m = makeLattice(*lattice, 1.0);
    if (!m) throw BadInput("lattice " + text + ": " + m.error().message);
    return {std::move(*m), text};
  }
  if (mesh) return {take(readGmsh(*mesh)), *mesh};
  const Scenario& s = scenario != nullptr ? *scenario : (fallback = defaultScenario());
  const auto hw = s.sections.find("hw");
  return {s.model.mesh, s.origin, hw == s.sections.end() ? nullptr : &hw->second};
}

py::object plan(const Scenario* scenario, const std::optional<std::vector<int>>& lattice,
                const std::optional<std::string>& mesh, const hw::PlanOptions& options) {
  Scenario fallback;
  const PlanObject object = planObject(scenario, lattice, mesh, fallback);
  hw::Hardware hardware;
  PartitionOptions part;
  check(hw::resolvePlanOptions(options, object.hwSection, hardware, part));
  const hw::Plan p = take(hw::planMesh(object.mesh, hardware, part));
  return fromJson(hw::planJson(p, hardware, object.name));
}

py::object explore(const Scenario& scenario, bool quick, std::int64_t steps, int threads, const std::string& out) {
  Scenario s = scenario;
  const fixed::DatapathConfig base = take(fixed::DatapathConfig::fromSection(&s.section("fixed")));
  fixed::ExploreOptions o;
  o.steps = steps;
  o.threads = threads;
  o.quick = quick;
  Result<fixed::ExploreReport> report = Error{};
  {
    py::gil_scoped_release release;
    report = fixed::explore(s, base, o, out);
  }
  return fromJson(fixed::exploreJson(take(std::move(report)), s.origin));
}

}  // namespace

void bindPlanner(py::module_& m) {
  py::module_ hwModule = m.def_submodule("hw", "The hardware planner (docs/hardware-planner.md).");
  hwModule.def(
      "plan",
      [](const Scenario* scenario, std::optional<std::vector<int>> lattice, std::optional<std::string> mesh,
         std::optional<std::int64_t> modules, std::optional<double> clock, std::string partition, std::string axis,
         std::vector<int> grid, double imbalance, int seed, std::string hw, std::vector<std::string> sets) {
        hw::PlanOptions o{std::move(hw),   std::move(sets), modules,   clock, std::move(partition),
                          std::move(axis), std::move(grid), imbalance, seed};
        return plan(scenario, lattice, mesh, o);
      },
      "scenario"_a = py::none(), py::kw_only(), "lattice"_a = py::none(), "mesh"_a = py::none(),
      "modules"_a = py::none(), "clock"_a = py::none(), "partition"_a = "", "axis"_a = "",
      "grid"_a = std::vector<int>{}, "imbalance"_a = 1.0, "seed"_a = 1, "hw"_a = "",
      "sets"_a = std::vector<std::string>{},
      "`rheo hw plan --json` as a dict, with the same keys: clocks, step time, Block RAMs and fit of an object (a "
      "Scenario, lattice=(nx, ny, nz) or mesh=PATH; none: the built-in cube) on `modules` Main modules at `clock` "
      "(Hz). partition \"slab\", \"block\" or \"metis\", axis \"x\"|\"y\"|\"z\", grid (2 or 3 counts), imbalance, "
      "seed, hw (a device file) and sets ([\"device.bram_count=288\", ...]) are the CLI's options. A plan that does "
      "not fit returns with fits False and fit.problem (the CLI then exits 2). rheo.Error for bad options.");
  py::module_ fixedModule = m.def_submodule("fixed", "The fixed-point circuit model (docs/fixed-point.md).");
  fixedModule.def("explore", &explore, "scenario"_a, "quick"_a = false, py::kw_only(), "steps"_a = -1, "threads"_a = 1,
                  "out"_a = "out/explore",
                  "`rheo fixed explore --json` as a dict: sweeps fixed-point formats against float on `scenario` "
                  "(its [fixed] table is the base), `steps` per run (-1: the scenario's), `quick` a smaller sweep; "
                  "writes its CSV and PNG files into `out` like the CLI. Runs with the GIL released and cannot be "
                  "interrupted. rheo.Error for a bad [fixed] table or output directory.");
  // `import rheo.hw` and `from rheo.fixed import explore` work too.
  py::module_::import("sys").attr("modules")["rheo.hw"] = hwModule;
  py::module_::import("sys").attr("modules")["rheo.fixed"] = fixedModule;
}

}  // namespace rheo::python
