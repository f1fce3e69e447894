#pragma once
/// \file
/// The paper's Sec. 3.5 and 6 figures beside what the planner's model gives
/// (`rheo paper timing`), with the contradictions spelled out.

#include <string>
#include <vector>

#include "rheo/hw/device.hpp"
#include "rheo/result.hpp"

namespace rheo::hw {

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
