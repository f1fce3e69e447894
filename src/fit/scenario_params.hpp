#pragma once
// The material parameters a scenario fit varies (`--fit k1,region[0].c2`,
// docs/materials.md), read from the scenario's own TOML and written back into
// it for every simulation. Internal to src/fit.
#include <memory>
#include <string>
#include <vector>

#include "rheo/result.hpp"
#include "rheo/scenario.hpp"

namespace rheo::fit {

/// A scenario whose named material parameters can be set.
class ScenarioParams {
 public:
  /// Resolves `names` against the scenario text and its parse `base`: a name
  /// is a parameter of the family ("k1": the [material] table's) or
  /// "region[i].NAME" (the i-th [[region]] table's); the table must set it.
  /// An Error names the parameter and why it cannot be fitted.
  static Result<ScenarioParams> resolve(const std::string& text, const Scenario& base, const std::vector<std::string>& names);

  /// The names as given.
  const std::vector<std::string>& names() const { return names_; }
  /// The scenario's own values of the named parameters (SI).
  const std::vector<double>& start() const { return start_; }
  /// The scenario with the named parameters set to `values` (SI), parsed
  /// again from its text (so regions and checks apply as in the file), with
  /// the engine tables of `base` (--set). An Error when the scenario refuses
  /// the values (a negative spring, a tool step bound).
  Result<Scenario> with(const std::vector<double>& values) const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
  std::vector<std::string> names_;
  std::vector<double> start_;
};

}  // namespace rheo::fit
