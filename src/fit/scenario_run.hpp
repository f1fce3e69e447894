#pragma once
// One forward run of a scenario fit: the scenario from rest on an engine,
// the observed quantity sampled at the data times. Internal to src/fit.
#include <optional>
#include <string>
#include <vector>

#include "fit/observe.hpp"
#include "rheo/engine.hpp"

namespace rheo::fit {

/// The observed values of one run, or where it blew up.
struct Sampled {
  std::vector<double> y;         ///< [times] the observed quantity (SI)
  std::optional<BlowUp> blowUp;  ///< set when the run blew up (y incomplete)
};

/// Runs `s` on `engine` (with its tools) from the rest state up to the last
/// of `t` (s, increasing, <= the duration) and samples `o` there, linear
/// between the two steps around each time. An Error when the engine refuses
/// the scenario (its family, its tools, its engine table).
Result<Sampled> sampleRun(const Scenario& s, const Observable& o, const std::vector<double>& t, const std::string& engine,
                          int threads);

}  // namespace rheo::fit
