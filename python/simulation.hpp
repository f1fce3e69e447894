#pragma once
// rheo.Simulation: one engine stepping its own copy of a scenario. The
// binding's only state: the copy, the engine, the forces set through
// `external_forces`, and the chunk size that keeps Ctrl-C responsive.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rheo/engine.hpp"
#include "rheo/scenario.hpp"

namespace rheo::python {

/// The tool id that `external_forces` occupies in the engine's ToolSet.
inline constexpr int kExternalForcesTool = -1;

class Simulation {
 public:
  /// Checks the model (validateModel) and the step against the stability
  /// estimate (refused unless `force`, then a RuntimeWarning), creates the
  /// engine, sets the scenario's [[tool]] tables and the rest state; as
  /// `rheo run` does. BadInput on any refusal.
  Simulation(const Scenario& scenario, const std::string& engine, int threads, bool force);
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Advances `steps` steps with the GIL released, in chunks of about 50 to
  /// 250 ms; between chunks it takes the GIL and runs Python's signal
  /// handlers (Ctrl-C raises KeyboardInterrupt at a whole step). Throws
  /// BlewUp when the engine stops at a non-finite value.
  void advance(std::int64_t steps);

  /// The engine; throws when another thread is inside advance().
  Engine& engine();
  const Engine& engine() const;
  const Scenario& scenario() const { return *scenario_; }
  const Model& model() const { return scenario_->model; }
  const std::string& engineName() const { return engineName_; }

  /// The engine's tools; BadInput when the engine refuses tools.
  ToolSet& tools();
  /// Per-vertex forces (N) from the next step on, held until changed; all
  /// zero (or empty) removes them. Rows of zeros are not handed to the tool.
  void setExternalForces(std::vector<Vec3> forces);
  const std::vector<Vec3>& externalForces() const { return externalForces_; }

 private:
  std::unique_ptr<const Scenario> scenario_;  // the engine keeps a reference to its model
  std::string engineName_;
  std::unique_ptr<Engine> engine_;
  std::vector<Vec3> externalForces_;  // [n_m] N, or empty
  std::int64_t chunk_ = 1;            // steps per GIL-free chunk
  bool busy_ = false;                 // inside advance(), GIL released
};

}  // namespace rheo::python
