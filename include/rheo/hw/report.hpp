#pragma once
/// \file
/// Reports of the hardware planner: a plan, `rheo hw max` and `rheo hw chips`
/// as JSON or text. The paper's Sec. 6 figures are in rheo/paper/timing.hpp.

#include <string>
#include <vector>

#include "rheo/hw/model.hpp"
#include "rheo/hw/search.hpp"

namespace rheo::hw {

/// A plan as a JSON object. Top-level keys: masses, edges, edges_internal,
/// edges_crossing, cycles_tem, cycles_mpm, cycles_total, step_time_s,
/// max_rate_hz (eq. (14)-(16)), bram_per_module, bram_total, fits, and the
/// objects bottleneck, partition, fit, modules_detail, links, device, circuit.
/// Whole numbers print as integers.
std::string planJson(const Plan& plan, const Hardware& hw, const std::string& object);
/// The same as readable text (one screen).
std::string planText(const Plan& plan, const Hardware& hw, const std::string& object);

/// `rheo hw max` as JSON and text.
std::string largestJson(const LargestLattice& result, double rateHz, const Hardware& hw, TimingKind kind);
std::string largestText(const LargestLattice& result, double rateHz, const Hardware& hw, TimingKind kind);

/// `rheo hw chips` as JSON and text.
std::string chipsJson(const ChipCount& result, double rateHz, const Hardware& hw, const std::string& object);
std::string chipsText(const ChipCount& result, double rateHz, const Hardware& hw, const std::string& object);

}  // namespace rheo::hw
