#pragma once
// The system benches' harness (system_test.cpp: one module, multi_test.cpp:
// P_M modules): scenarios as the benches load or edit them, and a run of the
// circuit beside the fixed engine compared word for word after every step.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "rheo/fixed/datapath.hpp"
#include "rheo/model.hpp"
#include "rheo/rtl/engine.hpp"
#include "rheo/scenario.hpp"

namespace rheo::rtl::bench {

/// scenarios/<file>, loaded (a test failure when it does not load).
Scenario load(const std::string& file);

/// scenarios/<file> with each `from` text replaced by its `to` (a test
/// failure when one is missing), loaded from a temporary copy.
Scenario loadEdited(const std::string& file, const std::vector<std::pair<std::string, std::string>>& edits);

/// poke.toml with total_force [0, 0, force] in place of its -270 N.
Scenario pokeScaled(const std::string& force);

/// What a compared run saw.
struct Outcome {
  std::uint64_t words = 0, mismatches = 0;
  std::int64_t firstBadStep = -1;
  std::int64_t cycles = 0;     ///< clocks per step (the same at every step, checked)
  std::uint64_t xMoved = 0;    ///< position words that differ from step 0 at the end
  std::int64_t maxDeltaX = 0;  ///< largest |x(n) - x(0)| over every step, LSB
  std::int64_t maxDeltaV = 0;  ///< largest |v| over every step, LSB
  std::int64_t maxDeltaU = 0;  ///< largest |u(n) - u(0)| over every step, LSB
};

/// Runs `circuit` and the fixed engine (one thread, unpartitioned, same
/// model and configuration) `steps` steps, comparing every x, v and u word
/// after every step, and the final state hashes.
Outcome compareWithFixed(const Model& model, const fixed::DatapathConfig& config, RtlEngine& circuit,
                         std::int64_t steps);

}  // namespace rheo::rtl::bench
