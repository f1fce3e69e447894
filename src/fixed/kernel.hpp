#pragma once
// The stores and sums of the datapath with every shift precomputed from the
// configuration, and the per-worker overflow counters. Internal to src/fixed.
#include <algorithm>
#include <array>
#include <cstdint>

#include "rheo/fixed/datapath.hpp"
#include "rheo/fixed/format.hpp"

namespace rheo::fixed::detail {

/// Overflow events and peaks of one worker; merged after each pass.
struct Counters {
  std::array<std::uint32_t, kRegCount> overflows{};
  std::array<std::int64_t, kRegCount> peak{};
};

/// Rounding and overflow modes fixed at compile time (kRuntime: read from
/// the format). The engine instantiates its kernels for the usual case of one
/// mode everywhere, so the hot loop has no mode switch.
inline constexpr int kRuntime = -1;

/// A register store with its input alignment known: quantize(raw, fin, f).
struct Store {
  Format f;
  int fin = 0;   // fraction bits of the wide input
  Reg reg = Reg::X;

  template <int RM, int OM, bool Profile>
  std::int64_t put(std::int64_t raw, Counters& c) const {
    const int shift = fin - f.frac;
    std::int64_t q = raw;
    if (shift > 0) {
      constexpr auto kMode = static_cast<Rounding>(RM < 0 ? 0 : RM);
      q = roundShift(raw, shift, RM == kRuntime ? f.rounding : kMode);
    } else if (shift < 0) {
      q = static_cast<std::int64_t>(static_cast<std::uint64_t>(raw) << -shift);
    }
    if constexpr (Profile) {
      auto& p = c.peak[static_cast<int>(reg)];
      p = std::max(p, q < 0 ? -q : q);  // before the fit: how wide it must be
    }
    if (q < f.minRaw() || q > f.maxRaw()) [[unlikely]] {
      ++c.overflows[static_cast<int>(reg)];
      constexpr auto kMode = static_cast<Overflow>(OM < 0 ? 0 : OM);
      const Overflow mode = OM == kRuntime ? f.overflow : kMode;
      if (mode == Overflow::Saturate) return q < 0 ? f.minRaw() : f.maxRaw();
      const int unused = 64 - f.width;
      return static_cast<std::int64_t>(static_cast<std::uint64_t>(q) << unused) >> unused;
    }
    return q;
  }
};

/// A two-operand sum aligned to the larger fraction: (a << sa) + (b << sb).
struct Align {
  int sa = 0, sb = 0, frac = 0;
  static Align of(const Format& a, const Format& b) {
    const int f = std::max(a.frac, b.frac);
    return {f - a.frac, f - b.frac, f};
  }
  std::int64_t add(std::int64_t a, std::int64_t b) const {
    return static_cast<std::int64_t>((static_cast<std::uint64_t>(a) << sa) + (static_cast<std::uint64_t>(b) << sb));
  }
  std::int64_t sub(std::int64_t a, std::int64_t b) const {
    return static_cast<std::int64_t>((static_cast<std::uint64_t>(a) << sa) - (static_cast<std::uint64_t>(b) << sb));
  }
};

}  // namespace rheo::fixed::detail
