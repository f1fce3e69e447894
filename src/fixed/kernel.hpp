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

/// A register store with its input alignment known: quantize(raw, fin, f),
/// with the shifts precomputed. The hot path reads three bytes: shift, up and
/// unused (the range check is "sign-extending the low width bits changes q").
struct Store {
  std::int8_t shift = 0;   // fin - f.frac when >= 0 (bits dropped)
  std::int8_t up = 0;      // f.frac - fin when > 0 (bits appended)
  std::int8_t unused = 0;  // 64 - width
  Reg reg = Reg::X;
  std::int64_t half = 0;   // 2^(shift-1), or 0: the half-up rounding constant
  Format f;
  int fin = 0;             // fraction bits of the wide input

  static Store make(const Format& f, int fin, Reg reg) {
    Store s;
    s.f = f;
    s.fin = fin;
    s.reg = reg;
    s.shift = static_cast<std::int8_t>(fin >= f.frac ? fin - f.frac : 0);
    s.up = static_cast<std::int8_t>(fin < f.frac ? f.frac - fin : 0);
    s.unused = static_cast<std::int8_t>(64 - f.width);
    s.half = s.shift > 0 ? std::int64_t{1} << (s.shift - 1) : 0;
    return s;
  }

  template <int RM, int OM, bool Profile>
  [[gnu::always_inline]] std::int64_t put(std::int64_t raw, Counters& c) const {
    std::int64_t q;
    if (up == 0) [[likely]] {
      if constexpr (RM == static_cast<int>(Rounding::HalfUp)) {
        q = (raw + half) >> shift;
      } else if constexpr (RM == static_cast<int>(Rounding::Truncate)) {
        q = raw >> shift;
      } else {
        const Rounding mode = RM == kRuntime ? f.rounding : static_cast<Rounding>(RM < 0 ? 0 : RM);
        q = shift == 0 ? raw : roundShift(raw, shift, mode);
      }
    } else {
      q = static_cast<std::int64_t>(static_cast<std::uint64_t>(raw) << up);
    }
    if constexpr (Profile) {
      auto& p = c.peak[static_cast<int>(reg)];
      p = std::max(p, q < 0 ? -q : q);  // before the fit: how wide it must be
    }
    const std::int64_t wrapped = static_cast<std::int64_t>(static_cast<std::uint64_t>(q) << unused) >> unused;
    if (wrapped != q) [[unlikely]] {
      ++c.overflows[static_cast<int>(reg)];
      const Overflow mode = OM == kRuntime ? f.overflow : static_cast<Overflow>(std::max(OM, 0));
      if (mode == Overflow::Saturate) return q < 0 ? f.minRaw() : f.maxRaw();
      return wrapped;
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
    if ((sa | sb) == 0) [[likely]] return a + b;
    return static_cast<std::int64_t>((static_cast<std::uint64_t>(a) << sa) + (static_cast<std::uint64_t>(b) << sb));
  }
  std::int64_t sub(std::int64_t a, std::int64_t b) const {
    if ((sa | sb) == 0) [[likely]] return a - b;
    return static_cast<std::int64_t>((static_cast<std::uint64_t>(a) << sa) - (static_cast<std::uint64_t>(b) << sb));
  }
};

}  // namespace rheo::fixed::detail
