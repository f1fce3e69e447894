#pragma once
/// \file
/// The fixed-rate schedule of the stepping thread, as `rheo live` keeps it
/// (apps/rheo/cmd_live.cpp): tick k is released at t0 + k / rate and due one
/// period later; a late tick does not move the schedule, so lateness shows
/// how far the loop fell behind. Unlike `rheo live`, a backlog of more than
/// kMaxBacklog is dropped (the schedule restarts), so a viewer never sees
/// the simulation fast-forward to catch up after a stall.

#include <chrono>

namespace rheo::serve {

class Pacer {
 public:
  using Clock = std::chrono::steady_clock;
  /// A backlog beyond this restarts the schedule, s.
  static constexpr double kMaxBacklog = 0.25;

  /// Restarts the schedule: tick 0 released at `now`, `rate` ticks per second (> 0).
  void anchor(Clock::time_point now, double rate) {
    t0_ = now;
    period_ = std::chrono::duration<double>(1.0 / rate);
    k_ = 0;
  }
  /// When the current tick may start.
  Clock::time_point release() const { return at(k_); }
  /// When the current tick should have finished.
  Clock::time_point due() const { return at(k_ + 1); }
  /// Moves to the next tick; restarts the schedule when `now` is more than
  /// kMaxBacklog behind the next release.
  void next(Clock::time_point now) {
    ++k_;
    if (now - release() > std::chrono::duration<double>(kMaxBacklog)) anchor(now, 1.0 / period_.count());
  }

 private:
  Clock::time_point at(long long k) const {
    return t0_ + std::chrono::duration_cast<Clock::duration>(period_ * static_cast<double>(k));
  }
  Clock::time_point t0_{};
  std::chrono::duration<double> period_{1.0};
  long long k_ = 0;
};

}  // namespace rheo::serve
