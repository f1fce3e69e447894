// Bit-level operators of the circuit: square root, divider, constant
// multiplier. The iterative forms are the specification (docs/fixed-point.md);
// the fast forms compute the same words and are what the engine calls.
#include "rheo/fixed/operators.hpp"

#include <cmath>

namespace rheo::fixed {

SqrtResult sqrtIterative(std::uint64_t radicand, int radicandBits) {
  std::uint64_t root = 0;
  std::uint64_t rem = 0;
  for (int i = radicandBits / 2 - 1; i >= 0; --i) {
    rem = (rem << 2) | ((radicand >> (2 * i)) & 3u);  // bring down two bits
    const std::uint64_t trial = (root << 2) | 1u;      // 4 root + 1
    if (rem >= trial) {
      rem -= trial;
      root = (root << 1) | 1u;
    } else {
      root <<= 1;
    }
  }
  return {root, rem};
}

DivResult divideIterative(std::uint64_t dividend, std::uint64_t divisor, int quotientBits) {
  std::uint64_t quotient = 0;
  std::uint64_t rem = 0;
  for (int i = quotientBits - 1; i >= 0; --i) {
    rem = (rem << 1) | ((dividend >> i) & 1u);  // bring down one bit
    if (rem >= divisor) {
      rem -= divisor;
      quotient |= std::uint64_t{1} << i;
    }
  }
  return {quotient, rem};
}

namespace {

int bitsFor(std::uint64_t maxValue) {
  int bits = 0;
  while (bits < 64 && (maxValue >> bits) != 0) ++bits;
  return bits;
}

std::int64_t roundRoot(const SqrtResult& r, Rounding mode) {
  // sqrt(R) >= root + 1/2  <=>  R - root^2 > root (R integer: never a tie).
  if (mode == Rounding::Truncate) return static_cast<std::int64_t>(r.root);
  return static_cast<std::int64_t>(r.root + (r.remainder > r.root ? 1u : 0u));
}

}  // namespace

SqrtOperator SqrtOperator::make(const Format& in, const Format& out) {
  SqrtOperator op{in, out, 2 * out.frac - in.frac, 0};
  int bits = bitsFor(static_cast<std::uint64_t>(in.maxRaw())) + op.alignShift;
  op.radicandBits = bits + (bits & 1);
  return op;
}

std::int64_t SqrtOperator::applyIterative(std::int64_t raw, bool& overflowed) const {
  if (raw < 0) {
    overflowed = true;
    return 0;
  }
  const auto radicand = static_cast<std::uint64_t>(raw) << alignShift;
  const std::int64_t root = roundRoot(sqrtIterative(radicand, radicandBits), out.rounding);
  return fitWord(root, out, overflowed);
}

ReciprocalOperator ReciprocalOperator::make(const Format& in, const Format& out) {
  return {in, out, in.frac + out.frac + 1};
}

std::int64_t ReciprocalOperator::applyIterative(std::int64_t raw, bool& overflowed) const {
  if (raw <= 0) {
    overflowed = true;
    return out.maxRaw();
  }
  const std::uint64_t dividend = std::uint64_t{1} << (in.frac + out.frac);
  const auto divisor = static_cast<std::uint64_t>(raw);
  const DivResult r = divideIterative(dividend, divisor, quotientBits);
  return fitWord(roundQuotient(r, divisor, out.rounding), out, overflowed);
}

int ConstantMultiplier::optimalPoint(double value, int width, Rounding conversion) {
  if (value == 0.0) return width;
  int w = (width - 2) - static_cast<int>(std::floor(std::log2(std::fabs(value))));
  if (w > width) w = width;  // eq. (11)
  // Eq. (12): the converted word must fit; rounding up can push it over.
  for (; w > -width; --w) {
    bool ovf = false;
    fromDouble(value, Format{width, w, conversion, Overflow::Saturate}, conversion, ovf);
    if (!ovf) break;
  }
  return w;
}

ConstantMultiplier ConstantMultiplier::make(std::string name, double value, int width, int w,
                                            Rounding conversion) {
  ConstantMultiplier c;
  c.name = std::move(name);
  c.value = value;
  c.width = width;
  c.w = w;
  c.raw = fromDouble(value, Format{width, w, conversion, Overflow::Saturate}, conversion, c.overflowed);
  return c;
}

double ConstantMultiplier::quantized() const { return toDouble(raw, w); }

double ConstantMultiplier::relativeError() const {
  return value == 0.0 ? 0.0 : (quantized() - value) / value;
}

}  // namespace rheo::fixed
