// The planner's options to hardware and partition (rheo/hw/options.hpp).
#include <cmath>
#include <sstream>

#include "rheo/hw/options.hpp"
#include "rheo/mesh.hpp"

namespace rheo::hw {
namespace {

std::string text(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

/// The partition.* keys of a scenario's [hw] table.
Status applyPartitionKeys(const ConfigSection& s, std::string& method, PartitionOptions& part) {
  auto m = s.string("partition.method", method);
  auto axis = s.integer("partition.axis", part.axis);
  auto grid = s.numbers("partition.grid", {0, 0, 0});
  auto imb = s.number("partition.imbalance", part.imbalance);
  auto seed = s.integer("partition.seed", part.seed);
  if (!m) return m.error();
  if (!axis) return axis.error();
  if (!grid) return grid.error();
  if (!imb) return imb.error();
  if (!seed) return seed.error();
  if (grid->size() != 3) return Error{s.where("partition.grid") + ": needs 3 counts"};
  method = *m;
  part.axis = static_cast<int>(*axis);
  for (int i = 0; i < 3; ++i) part.grid[i] = static_cast<int>((*grid)[i]);
  part.imbalance = *imb;
  part.seed = static_cast<int>(*seed);
  return s.checkAllUsed();
}

/// --hw, --set, --modules and --clock on top of `hw`, then the check.
Status applyHardwareOptions(const PlanOptions& a, Hardware& hw) {
  if (!a.hwFile.empty()) {
    auto loaded = loadHardwareFile(a.hwFile, hw);
    if (!loaded) return loaded.error();
    hw = *loaded;
  }
  for (const auto& set : a.sets)
    if (auto st = setHardwareValue(hw, set); !st) return st;
  if (a.modules) {
    if (*a.modules < 1) return Error{"--modules: must be >= 1, got " + std::to_string(*a.modules)};
    hw.circuit.modules = *a.modules;
  }
  if (a.clock) {
    if (!(*a.clock > 0) || !std::isfinite(*a.clock)) return Error{"--clock: must be > 0 Hz, got " + text(*a.clock)};
    hw.circuit.clockHz = *a.clock;
  }
  return validateHardware(hw);
}

}  // namespace

Status resolvePlanOptions(const PlanOptions& a, const ConfigSection* hwSection, Hardware& hw, PartitionOptions& part) {
  hw = paperHardware();
  std::string method = "slab";
  if (hwSection != nullptr) {
    if (auto st = applyHardwareSection(*hwSection, hw, "partition."); !st) return st;
    if (auto st = applyPartitionKeys(*hwSection, method, part); !st) return st;
  }
  if (auto st = applyHardwareOptions(a, hw); !st) return st;
  if (!a.partition.empty()) method = a.partition;
  auto m = parsePartitionMethod(method, "--partition");
  if (!m) return m.error();
  part.method = *m;
  if (!a.axis.empty()) {
    if (a.axis != "x" && a.axis != "y" && a.axis != "z") return Error{"--axis: x, y or z, got '" + a.axis + "'"};
    part.axis = a.axis[0] - 'x';
  }
  if (!a.grid.empty()) {
    std::vector<int> g = a.grid;
    if (g.size() == 2) g.push_back(1);
    if (g.size() != 3) return Error{"--grid " + countsText(a.grid) + ": needs 2 or 3 counts"};
    part.grid = {g[0], g[1], g[2]};
    if (a.partition.empty()) part.method = PartitionMethod::Block;
  }
  if (a.imbalance != 1.0) part.imbalance = a.imbalance;
  if (a.seed != 1) part.seed = a.seed;
  part.parts = static_cast<int>(hw.circuit.modules);
  return okStatus();
}

}  // namespace rheo::hw
