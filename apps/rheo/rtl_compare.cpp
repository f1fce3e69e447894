// `rheo run --engine rtl`: the circuit's measured clocks per step set against
// the planner (include/rheo/hw/): eq. (14)-(16) for one module, with the
// paper's d_te, d_mm and (when they differ) the build's; the slowest module
// of the same partition for P_M Main modules.
#include "rtl_compare.hpp"

#include <fmt/format.h>

#include "rheo/hw/device.hpp"
#include "rheo/hw/model.hpp"
#include "rheo/rtl/engine.hpp"

namespace rheo::cli {

std::vector<std::string> rtlPlannerLines(const Engine& engine, const Model& model) {
  const auto* r = dynamic_cast<const rtl::RtlEngine*>(&engine);
  if (r == nullptr) return {};
  const auto measured = static_cast<double>(r->cyclesLastStep());
  std::vector<std::string> out;
  if (const Partition* p = r->partition()) {
    if (const auto plan = hw::makePlan(*p, hw::paperHardware()))
      out.push_back(
          fmt::format("rtl: planner, slowest module: {} clocks per step (measured - planner = {}); "
                      "eq. (14)-(16) averaged: {}",
                      plan->bottleneck.cyclesTotal, measured - plan->bottleneck.cyclesTotal, plan->model.cyclesTotal));
    return out;
  }
  const rtl::RtlBuild& b = r->build();
  hw::Circuit circuit = hw::paperHardware().circuit;
  const auto nm = model.vertexCount(), ne = model.edgeCount();
  const double paper = hw::paperTiming(nm, ne, 0, 1, circuit).cyclesTotal;
  out.push_back(
      fmt::format("rtl: planner eq. (14)-(16) with the paper's d_te {}, d_mm {}: {} clocks per step "
                  "(measured - planner = {})",
                  circuit.dTe, circuit.dMm, paper, measured - paper));
  if (b.dTe != circuit.dTe || b.dMm != circuit.dMm) {
    circuit.dTe = b.dTe;
    circuit.dMm = b.dMm;
    const double own = hw::paperTiming(nm, ne, 0, 1, circuit).cyclesTotal;
    out.push_back(fmt::format("rtl: planner with this build's d_te {}, d_mm {}: {} (measured - planner = {})", b.dTe,
                              b.dMm, own, measured - own));
  }
  return out;
}

}  // namespace rheo::cli
