#pragma once
/// \file
/// Compile-time fixed-point type Fixed<Width, Frac> in the style of ac_fixed:
/// products and sums widen exactly (no bit is lost), and precision or range is
/// lost only by store<Width, Frac>(), which quantizes like a register. The
/// datapath itself uses runtime formats (the explorer sweeps them, see
/// datapath.hpp); this type states the same rules in the type system and is
/// the convenient form for fixed configurations such as the paper's Q7.8.

#include <algorithm>
#include <cstdint>

#include "rheo/fixed/format.hpp"

namespace rheo::fixed {

/// A two's complement word of Width bits (sign included) with Frac fraction bits.
template <int Width, int Frac>
struct Fixed {
  static_assert(Width >= 2 && Width <= kMaxWideBits, "width out of range");
  static constexpr int kWidth = Width;
  static constexpr int kFrac = Frac;
  static constexpr std::int64_t kMaxRaw = (std::int64_t{1} << (Width - 1)) - 1;
  static constexpr std::int64_t kMinRaw = -(std::int64_t{1} << (Width - 1));

  std::int64_t raw = 0;  ///< value * 2^Frac, always in [kMinRaw, kMaxRaw]

  static constexpr Fixed fromRaw(std::int64_t r) { return Fixed{r}; }
  /// The runtime Format of this type with the given store modes.
  static constexpr Format format(Rounding r = Rounding::HalfUp, Overflow o = Overflow::Wrap) {
    return Format{Width, Frac, r, o};
  }
  double toDouble() const { return fixed::toDouble(raw, Frac); }
  friend constexpr bool operator==(const Fixed&, const Fixed&) = default;
};

/// Exact product: widths and fraction bits add.
template <int W1, int F1, int W2, int F2>
constexpr Fixed<W1 + W2, F1 + F2> operator*(Fixed<W1, F1> a, Fixed<W2, F2> b) {
  return {a.raw * b.raw};
}

namespace detail {
template <int W1, int F1, int W2, int F2>
inline constexpr int kSumFrac = std::max(F1, F2);
template <int W1, int F1, int W2, int F2>
inline constexpr int kSumWidth = std::max(W1 - F1, W2 - F2) + std::max(F1, F2) + 1;
}  // namespace detail

/// Exact sum: aligned to the larger fraction, one more integer bit.
template <int W1, int F1, int W2, int F2>
constexpr Fixed<detail::kSumWidth<W1, F1, W2, F2>, detail::kSumFrac<W1, F1, W2, F2>> operator+(
    Fixed<W1, F1> a, Fixed<W2, F2> b) {
  constexpr int f = detail::kSumFrac<W1, F1, W2, F2>;
  return {(a.raw << (f - F1)) + (b.raw << (f - F2))};
}

/// Exact difference, same widening as the sum.
template <int W1, int F1, int W2, int F2>
constexpr Fixed<detail::kSumWidth<W1, F1, W2, F2>, detail::kSumFrac<W1, F1, W2, F2>> operator-(
    Fixed<W1, F1> a, Fixed<W2, F2> b) {
  constexpr int f = detail::kSumFrac<W1, F1, W2, F2>;
  return {(a.raw << (f - F1)) - (b.raw << (f - F2))};
}

/// Stores a value into a register of Width x Frac: the only lossy operation.
template <int Width, int Frac, Rounding R = Rounding::HalfUp, Overflow O = Overflow::Wrap, int W2, int F2>
constexpr Fixed<Width, Frac> store(Fixed<W2, F2> value, bool* overflowed = nullptr) {
  bool ovf = false;
  const std::int64_t q = quantize(value.raw, F2, Format{Width, Frac, R, O}, ovf);
  if (overflowed != nullptr) *overflowed = ovf;
  return {q};
}

/// The paper's word, Q7.8.
using Q7_8 = Fixed<16, 8>;

}  // namespace rheo::fixed
