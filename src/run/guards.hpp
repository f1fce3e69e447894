#pragma once
// Guards of the step loop (runner.cpp): the output folder checked and
// cleaned before a run, and stepping in slices short
// enough that Ctrl-C is seen within a fraction of a second.

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>

#include "rheo/engine.hpp"
#include "rheo/scenario.hpp"

namespace rheo::detail {

/// Creates `directory` if needed and refuses one that holds another run's
/// outputs or other files: its files (folders do not count) must be none,
/// include `<name>.pvd` (this scenario's earlier series) or be only
/// metrics.csv and tools.csv.
/// Removes temporary files (`*.tmp.<pid>.<n>`) a killed run left behind.
Status prepareOutputDirectory(const std::string& directory, const Scenario& scenario);

/// Advances an engine in slices of about 20 ms of wall time so that `stop`
/// is polled often, whatever the frame interval.
class SlicedAdvance {
 public:
  /// Advances up to n steps; stops early when *stop becomes true or the
  /// engine blows up. Returns the blow-up, if any; `seconds` gets the time
  /// spent stepping.
  std::optional<BlowUp> operator()(Engine& engine, std::int64_t n, const std::atomic<bool>* stop, double& seconds);

 private:
  std::int64_t slice_ = 1;  ///< steps per slice, adapted to the engine's speed
};

}  // namespace rheo::detail
