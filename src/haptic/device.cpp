#include "device.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>

namespace rheo::haptic {

Result<DeviceLogic> DeviceLogic::create(const Script& script, const EmulatorOptions& options) {
  if (script.time.size() < 2) return Error{"the device script needs two keys at least"};
  DeviceLogic d(script);
  d.options_ = options;
  if (!options.csvPath.empty()) {
    d.csv_.reset(std::fopen(options.csvPath.c_str(), "w"));
    if (!d.csv_) return Error{options.csvPath + ": cannot write the log (" + std::strerror(errno) + ")"};
    std::fputs("t_s,phase,x,y,z,fx,fy,fz,f_n,round_trip_us,gain,flags\n", d.csv_.get());
  }
  d.proxy_.position = toVec3(script.point[0]);
  return d;
}

bool DeviceLogic::sample(double t, DeviceSample& proxy) {
  const Script& s = *script_;
  if (t >= s.duration() || (probeHeld_ && t - probeHeldAt_ >= kProbeHold)) return false;
  while (segment_ + 1 < s.time.size() && t >= s.time[segment_]) ++segment_;
  if (!probeHeld_) {
    const Vec3 a = toVec3(s.point[segment_ - 1]), b = toVec3(s.point[segment_]);
    const double t0 = s.time[segment_ - 1], dt = s.time[segment_] - t0;
    proxy_.velocity = (1.0 / dt) * (b - a);
    proxy_.position = a + (t - t0) * proxy_.velocity;
    if (s.phase[segment_] == "probe") probeDirection_ = (1.0 / std::max(norm(b - a), 1e-300)) * (b - a);
  }
  proxy = proxy_;
  return true;
}

double DeviceLogic::threshold(const ForcePacket& latest) const {
  return options_.contactThreshold >= 0 ? options_.contactThreshold : 0.01 * latest.f_max;
}

void DeviceLogic::rendered(double t, const std::array<double, 3>& force, const ForcePacket& latest, double gain,
                           double roundTrip) {
  const Script& s = *script_;
  const std::string& phase = s.phase[segment_];
  const double f = norm(toVec3(force));
  maxForce_ = std::max(maxForce_, f);
  const bool touching = latest.f_max > 0 && f > threshold(latest);
  const Vec3 x = proxy_.position;
  if (touching && !contact0_ && (phase == "approach" || phase == "press")) c0_ = x, contact0_ = true;
  if (touching && !contact1_ && phase == "probe") {
    c1_ = x, contact1_ = true;
    probeHeld_ = true, probeHeldAt_ = t, proxy_.velocity = {};
  }
  if (phase == "hold") holdEndForce_ = f;
  const bool settled = (latest.flags & kForceActive) && !(latest.flags & kForceRamping);
  if (settled && !(latest.flags & kForcePress) && latest.K_local[0] < 0) {
    const Vec3 zero = toVec3(latest.x0) + (-1.0 / latest.K_local[0]) * toVec3(latest.force);
    if (!zeroFirst_) zero0_ = zero, zeroFirst_ = true;
    zero1_ = zero;
  }
  if (csv_)
    std::fprintf(csv_.get(), "%.6f,%s,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.3f,%.6g,%u\n", t, phase.c_str(), x.x, x.y,
                 x.z, force[0], force[1], force[2], f, std::isfinite(roundTrip) ? 1e6 * roundTrip : -1.0, gain,
                 static_cast<unsigned>(latest.flags));
}

EmulatorSummary DeviceLogic::summary(std::int64_t ticks, std::int64_t lost, const ForcePacket& latest) const {
  EmulatorSummary r;
  r.ticks = ticks, r.lost = lost;
  const bool timed = roundTrip_.count() > 0;  // none offline
  r.roundTripP50 = timed ? 1e6 * roundTrip_.percentile(0.5) : NAN;
  r.roundTripP99 = timed ? 1e6 * roundTrip_.percentile(0.99) : NAN;
  r.roundTripMax = timed ? 1e6 * roundTrip_.max() : NAN;
  r.maxForce = maxForce_, r.forceAtHoldEnd = holdEndForce_;
  r.residualDent = NAN;
  if (latest.flags & kForcePress) {
    if (contact0_ && contact1_) r.residualDent = dot(c1_ - c0_, probeDirection_);
  } else if (zeroFirst_) {
    r.residualDent = norm(zero1_ - zero0_);
  }
  r.observerActivations = latest.observer_activations;
  return r;
}

std::string EmulatorSummary::json() const {
  char out[512];
  auto num = [](double v, char* buf, std::size_t n) {
    if (std::isfinite(v))
      std::snprintf(buf, n, "%.9g", v);
    else
      std::snprintf(buf, n, "null");
    return buf;
  };
  char a[32], b[32], c[32], d[32], e[32], f[32];
  std::snprintf(out, sizeof out,
                "{\"ticks\": %lld, \"lost\": %lld, \"round_trip_us_p50\": %s, \"round_trip_us_p99\": %s, "
                "\"round_trip_us_max\": %s, \"max_force_n\": %s, \"force_at_hold_end_n\": %s, \"residual_dent_m\": %s, "
                "\"observer_activations\": %lld}",
                static_cast<long long>(ticks), static_cast<long long>(lost), num(roundTripP50, a, sizeof a),
                num(roundTripP99, b, sizeof b), num(roundTripMax, c, sizeof c), num(maxForce, d, sizeof d),
                num(forceAtHoldEnd, e, sizeof e), num(residualDent, f, sizeof f),
                static_cast<long long>(observerActivations));
  return out;
}

}  // namespace rheo::haptic
