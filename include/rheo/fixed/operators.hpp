#pragma once
/// \file
/// The circuit's non-trivial operators, defined bit by bit so an RTL module
/// can match them exactly (docs/fixed-point.md, "Operators"):
///  - the square root of stage (3) (digit-by-digit recurrence, one result
///    bit per iteration, correctly rounded),
///  - the divider of stage (3) (restoring division, one quotient bit per
///    iteration, correctly rounded),
///  - the constant multiplier with the static decimal point of eq. (11)-(13).
/// Each has an iterative form (the specification, as the RTL computes it) and
/// a fast form used by the engine; tests prove they agree.

#include <cmath>
#include <cstdint>
#include <string>

#include "rheo/fixed/format.hpp"

namespace rheo::fixed {

/// Latencies of the paper's cores in clocks (Sec. 6.2): CORDIC square root
/// and divider. Used by the cycle model; they do not change any bit.
inline constexpr int kSqrtLatency = 33;
inline constexpr int kDividerLatency = 32;

/// floor(sqrt(radicand)) and radicand - root^2.
struct SqrtResult {
  std::uint64_t root = 0;
  std::uint64_t remainder = 0;
};

/// Restoring digit-by-digit square root of an unsigned radicand of
/// `radicandBits` bits (even, <= 62): radicandBits/2 iterations, one root bit
/// each, most significant first. Iteration i (i = n-1 .. 0):
///   rem = (rem << 2) | next two radicand bits;  trial = (root << 2) | 1;
///   if rem >= trial { rem -= trial; root = (root << 1) | 1 } else root <<= 1.
SqrtResult sqrtIterative(std::uint64_t radicand, int radicandBits);

/// The same result for any radicand < 2^62 (double square root, then an exact
/// integer correction).
inline SqrtResult sqrtFast(std::uint64_t radicand) {
  auto root = static_cast<std::uint64_t>(__builtin_sqrt(static_cast<double>(radicand)));
  while (root * root > radicand) --root;               // at most one step either way
  while ((root + 1) * (root + 1) <= radicand) ++root;  // for radicand < 2^62
  return {root, radicand - root * root};
}

/// floor(dividend / divisor) and the remainder.
struct DivResult {
  std::uint64_t quotient = 0;
  std::uint64_t remainder = 0;
};

/// Restoring division, `quotientBits` iterations (<= 62), one quotient bit
/// each, most significant first. Iteration i (i = q-1 .. 0):
///   rem = (rem << 1) | bit i of dividend;
///   if rem >= divisor { rem -= divisor; quotient bit i = 1 }.
/// Requires dividend < 2^quotientBits and divisor > 0.
DivResult divideIterative(std::uint64_t dividend, std::uint64_t divisor, int quotientBits);

/// Rounds a quotient by its remainder: truncate keeps q; half-up adds 1 when
/// 2 rem >= divisor; half-even when 2 rem > divisor, or equal and q odd.
inline std::int64_t roundQuotient(const DivResult& r, std::uint64_t divisor, Rounding mode) {
  const auto q = static_cast<std::int64_t>(r.quotient);
  const std::uint64_t twice = 2 * r.remainder;
  switch (mode) {
    case Rounding::Truncate: return q;
    case Rounding::HalfUp: return q + (twice >= divisor ? 1 : 0);
    case Rounding::HalfEven: return q + ((twice > divisor || (twice == divisor && (q & 1) != 0)) ? 1 : 0);
  }
  return q;
}

/// Square root of stage (3): len = sqrt(lensq). The input word (format `in`,
/// non-negative) is aligned to 2*out.frac fraction bits (exact: requires
/// 2*out.frac >= in.frac), its integer square root is taken and rounded by
/// out.rounding (half-up and half-even coincide: no ties exist), then fitted
/// into `out`. A negative input (an overflowed sum) gives 0 and an overflow.
struct SqrtOperator {
  Format in, out;
  int alignShift = 0;    ///< 2*out.frac - in.frac
  int radicandBits = 0;  ///< even; iterations = radicandBits / 2

  static SqrtOperator make(const Format& in, const Format& out);
  int iterations() const { return radicandBits / 2; }
  /// Fast form (engine).
  std::int64_t apply(std::int64_t raw, bool& overflowed) const {
    if (raw < 0) {
      overflowed = true;
      return 0;
    }
    const std::uint64_t radicand = static_cast<std::uint64_t>(raw) << alignShift;
    std::int64_t root;
    if (radicand < (std::uint64_t{1} << 40)) {
      // Exact without correction: for R < 2^40, sqrt(R) is at least 2^-21 away
      // from any integer it is not equal to and at least 2^-23 away from any
      // half-integer, far more than the rounding error of the double sqrt.
      const double s = __builtin_sqrt(static_cast<double>(static_cast<std::int64_t>(radicand)));
      root = static_cast<std::int64_t>(out.rounding == Rounding::Truncate ? s : s + 0.5);
    } else {
      const SqrtResult r = sqrtFast(radicand);
      // sqrt(R) >= root + 1/2  <=>  R - root^2 > root (R integer: never a tie).
      const std::uint64_t up = (out.rounding != Rounding::Truncate && r.remainder > r.root) ? 1u : 0u;
      root = static_cast<std::int64_t>(r.root + up);
    }
    return fitWord(root, out, overflowed);
  }
  /// Iterative form (specification); same result as apply().
  std::int64_t applyIterative(std::int64_t raw, bool& overflowed) const;
};

/// Divider of stage (3): linv = 1 / len. Dividend N = 2^(in.frac + out.frac)
/// (the constant 1 aligned), divisor D = the len word; q = floor(N / D) with
/// remainder rem, rounded by out.rounding (half-up: +1 if 2 rem >= D;
/// half-even: +1 if 2 rem > D, or 2 rem = D and q odd), fitted into `out`.
/// D <= 0 (division by zero) gives out's largest word and an overflow.
struct ReciprocalOperator {
  Format in, out;
  int quotientBits = 0;  ///< in.frac + out.frac + 1 iterations

  static ReciprocalOperator make(const Format& in, const Format& out);
  /// Fast form (engine).
  std::int64_t apply(std::int64_t raw, bool& overflowed) const {
    if (raw <= 0) {
      overflowed = true;
      return out.maxRaw();
    }
    const int nBits = in.frac + out.frac;
    const auto d = static_cast<std::uint64_t>(raw);
    if (nBits <= 50) {
      // N = 2^nBits <= 2^50: the double quotient y = fl(N/D) is within
      // N/D * 2^-53 < 1/(4D) of N/D, while N/D is an integer, a half-integer
      // or at least 1/(2D) away from both; so floor(y) and floor(y + 1/2) are
      // exact (y < 2^34 keeps y + 1/2 exact), and y - floor(y) == 1/2 exactly
      // at a tie.
      const double y = static_cast<double>(std::int64_t{1} << nBits) / static_cast<double>(raw);
      if (y < 17179869184.0) {
        std::int64_t q = 0;
        switch (out.rounding) {
          case Rounding::Truncate: q = static_cast<std::int64_t>(y); break;
          case Rounding::HalfUp: q = static_cast<std::int64_t>(std::floor(y + 0.5)); break;  // y > 0
          case Rounding::HalfEven: {
            q = static_cast<std::int64_t>(std::floor(y + 0.5));
            if (static_cast<double>(q) - y == 0.5 && (q & 1) != 0) --q;
            break;
          }
        }
        return fitWord(q, out, overflowed);
      }
    }
    const std::uint64_t n = std::uint64_t{1} << nBits;
    const std::uint64_t q = n / d;
    return fitWord(roundQuotient({q, n - q * d}, d, out.rounding), out, overflowed);
  }
  /// Iterative form (specification); same result as apply().
  std::int64_t applyIterative(std::int64_t raw, bool& overflowed) const;
};

/// A multiplier by a constant, Fig. 7: the constant is a `width`-bit word with
/// w fraction bits (w may differ from the datapath's: the static decimal
/// point); the product with an input of f fraction bits has f + w fraction
/// bits and is quantized into the output register.
struct ConstantMultiplier {
  std::string name;      ///< "h", "minv", "a", "b", "c2", "h_tem"
  double value = 0.0;    ///< the real constant (scaled units)
  int width = 16;        ///< bits of the constant word
  int w = 8;             ///< fraction bits of the constant word
  std::int64_t raw = 0;  ///< the constant word
  bool overflowed = false;  ///< the constant did not fit (only when w was forced)

  /// Eq. (13) generalised to a `width`-bit constant: w = (width - 2) -
  /// floor(log2|c|), at most `width` (eq. 11); lowered by one when the
  /// converted word would still not fit (eq. 12). For width 16:
  /// w = 14 - floor(log2|c|), capped at 16.
  static int optimalPoint(double value, int width, Rounding conversion);
  /// Converts `value` with w fraction bits by `conversion` (the paper truncates).
  static ConstantMultiplier make(std::string name, double value, int width, int w, Rounding conversion);

  /// The value the circuit really multiplies by.
  double quantized() const;
  /// (quantized - value) / value; 0 for a zero constant.
  double relativeError() const;
  /// The exact product word (xFrac + w fraction bits), before the register.
  std::int64_t product(std::int64_t x) const { return raw * x; }
  /// Product stored into `out`.
  std::int64_t apply(std::int64_t x, int xFrac, const Format& out, bool& ovf) const {
    return quantize(raw * x, xFrac + w, out, ovf);
  }
};

}  // namespace rheo::fixed
