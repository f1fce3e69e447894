// Passivity observer/controller and the force clamp.
#include "observer.hpp"

namespace rheo::haptic {

namespace {
constexpr double kMinSpeed2 = 1e-12;  // (m/s)^2: below it the port carries no power to damp
}

Vec3 clampForce(const Vec3& f, double limit, bool& clamped) {
  const double n = norm(f);
  clamped = n > limit;
  return clamped && n > 0 ? (limit / n) * f : f;
}

Vec3 PassivityObserver::apply(const Vec3& deviceForce, const Vec3& velocity, double period, double limit) {
  bool clamped = false;
  Vec3 f = clampForce(deviceForce, limit, clamped);
  alpha_ = 0.0;
  const double energy = energy_ - period * dot(f, velocity);  // F_obj = -F_dev
  const double v2 = dot(velocity, velocity);
  if (energy < 0 && v2 > kMinSpeed2) {
    alpha_ = -energy / (period * v2);
    f = clampForce(f - alpha_ * velocity, limit, clamped);
    ++activations_;
  }
  energy_ -= period * dot(f, velocity);
  return f;
}

}  // namespace rheo::haptic
