#pragma once
// The time-domain passivity observer and controller of Hannaford and Ryu
// (IEEE T-RO 18(1), 2002) at the device port.
#include "rheo/vec3.hpp"

namespace rheo::haptic {

/// Watches the energy that has flowed into the virtual side through the
/// device port, E_n = T sum_k (F_obj,k . v_k), with F_obj = -F_dev the force
/// the device puts on the coupling and v its velocity. A passive coupling
/// keeps E_n >= 0; when it falls below zero the controller adds a damper
/// alpha = -E_n / (T |v_n|^2) at the port, F_dev -= alpha v_n, which
/// dissipates exactly the excess, and counts an activation.
class PassivityObserver {
 public:
  /// The force to send for F_dev (N) at device velocity v (m/s), tick length
  /// T (s); `limit` (N) is |F| after the controller, at most (the clamp).
  Vec3 apply(const Vec3& deviceForce, const Vec3& velocity, double period, double limit);
  /// Energy into the virtual side so far, J.
  double energy() const { return energy_; }
  /// Ticks in which the controller added damping.
  long long activations() const { return activations_; }
  /// alpha of the last tick, N s/m (0 when it did not act).
  double lastDamping() const { return alpha_; }

 private:
  double energy_ = 0.0;
  double alpha_ = 0.0;
  long long activations_ = 0;
};

/// f scaled down to |f| <= limit; sets `clamped` when it was.
Vec3 clampForce(const Vec3& f, double limit, bool& clamped);

}  // namespace rheo::haptic
