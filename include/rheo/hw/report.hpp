#pragma once
/// \file
/// Reports of the hardware planner: a plan as JSON or text, and the paper's
/// Sec. 6 figures beside what the model gives (`rheo paper timing`).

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

/// One figure of the paper's Sec. 3.5 / 6 and what the model gives for it.
struct PaperFigure {
  std::string topic;      ///< "9x9x9, 1 module, 33 MHz"
  std::string quantity;   ///< "step time"
  std::string partition;  ///< "single", "slab z", ...; empty when not partitioned
  std::string paper;      ///< the paper's figure as printed ("0.137"), "-" when none
  double model = 0;       ///< eq. (14)-(16) or the counted value
  double bottleneck = 0;  ///< slowest-module timing; NaN when not a timing
  std::string unit;       ///< "ms", "clocks", "edges", "x", ...
  std::string note;       ///< how the two relate
};

/// The whole report.
struct PaperTiming {
  std::vector<PaperFigure> figures;
  std::vector<std::string> findings;  ///< the contradictions, each explained in a sentence
};

/// Runs every figure on `hw` (the paper's XC2V6000 by default: 33 MHz for
/// one module, 66 MHz for four).
Result<PaperTiming> paperTiming(const Hardware& hw);
std::string paperTimingJson(const PaperTiming& report);
std::string paperTimingMarkdown(const PaperTiming& report);

}  // namespace rheo::hw
