#pragma once
/// \file
/// The divergence test of every stepping loop (`rheo run`, `live`, `serve`,
/// `haptic`, `bench`): growth that never reaches a non-finite value (an
/// unstable step with --force ends at 1e118 m) is a blow-up once a vertex is
/// displaced beyond a bound the user can set (--max-displacement), and a run
/// that stays within it says so at the end.

#include <cstdint>
#include <optional>
#include <string>

#include "rheo/engine.hpp"

namespace rheo {

/// The displacement bound of a run, m: `requested` when > 0, else 1000 times
/// the object's bounding-box diagonal (at least 1 m).
double divergenceBound(const Model& model, double requested);

/// Watches one stepping loop: check() tests a state against the bound and
/// keeps the largest displacement seen; poll() fetches the engine's state
/// only once `every` steps have passed since the last test, so that a loop
/// stepping one step at a time pays one getState per `every` steps.
class DivergenceWatch {
 public:
  /// `requested`: the bound, m (<= 0: divergenceBound's default); `every`:
  /// steps between the tests of poll() (>= 1).
  DivergenceWatch(const Model& model, double requested, std::int64_t every = 1000);
  /// m, the bound the loop is held to.
  double bound() const { return bound_; }
  /// m, the largest displacement of any vertex in the states tested so far.
  double largest() const { return largest_; }
  /// A BlowUp naming the first vertex displaced beyond the bound (its
  /// displacement, the bound and --max-displacement in `what`), if any.
  std::optional<BlowUp> check(const State& state);
  /// check() of the engine's state when `every` steps have passed since the
  /// last test, or the engine was set back to an earlier step (a reset), or
  /// `now`; else nothing.
  std::optional<BlowUp> poll(const Engine& engine, bool now = false);
  /// "divergence test: max displacement 0.0123 m within the bound 3464.1 m (--max-displacement)".
  std::string verdict() const;

 private:
  const Model* model_;
  double bound_;
  std::int64_t every_;
  std::int64_t nextTest_;         ///< poll() tests at this step index or later
  double largest_ = 0.0;
  State scratch_;                 ///< poll()'s copy of the engine's state
};

}  // namespace rheo
