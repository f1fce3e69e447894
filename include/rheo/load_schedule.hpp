#pragma once
/// \file
/// The model's load schedule seen from an engine: which loads act at step n,
/// and whether that set changed since the engine last looked. Engines rewrite
/// their load storage (float vectors, F_ext words, the circuit's F_ext RAM)
/// only on a change, as the host PC of the paper would.

#include <cstdint>
#include <vector>

#include "rheo/model.hpp"

namespace rheo {

/// The set of active loads of the step an engine is at, remembered between
/// steps. Every engine keeps one and asks it once per step.
class ActiveLoads {
 public:
  /// Moves to step n (t = n h): true when the loads active there differ from
  /// those of the previous call, or on the first call after forget().
  bool changedAt(const Model& model, std::int64_t n);
  /// Forgets the remembered set (after setState): the next changedAt is true.
  void forget() { known_ = false; }
  /// True when at least one load acts at the step of the last changedAt.
  bool any() const;
  /// [n_loads] 1 = load l acts at the step of the last changedAt.
  const std::vector<std::uint8_t>& flags() const { return active_; }

 private:
  std::vector<std::uint8_t> active_;
  bool known_ = false;
};

}  // namespace rheo
