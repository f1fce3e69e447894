// Exhaustive tests of the bit-level operators over all 16-bit inputs, with
// the error bound against double each one guarantees (docs/fixed-point.md).
#include <cmath>
#include <cstdint>
#include <random>

#include <gtest/gtest.h>

#include "rheo/fixed/fixed.hpp"
#include "rheo/fixed/format.hpp"
#include "rheo/fixed/operators.hpp"

namespace rheo::fixed {
namespace {

constexpr std::int64_t kMin16 = -32768;
constexpr std::int64_t kMax16 = 32767;

// ---------------------------------------------------------------- quantizer

// Reference rounding in double of x (exactly representable) to `frac` bits.
double roundRef(double x, int frac, Rounding mode) {
  const double s = std::ldexp(x, frac);
  switch (mode) {
    case Rounding::Truncate: return std::floor(s);
    case Rounding::HalfUp: return std::floor(s + 0.5);
    case Rounding::HalfEven: return std::nearbyint(s);  // default mode: ties to even
  }
  return s;
}

TEST(Quantizer, AllQ7_8WordsToFourFractionBitsMatchDoubleRounding) {
  for (Rounding mode : {Rounding::Truncate, Rounding::HalfUp, Rounding::HalfEven}) {
    const Format out{16, 4, mode, Overflow::Wrap};
    for (std::int64_t raw = kMin16; raw <= kMax16; ++raw) {
      const double x = toDouble(raw, 8);
      bool ovf = true;
      const std::int64_t q = quantize(raw, 8, out, ovf);
      ASSERT_FALSE(ovf) << raw;
      ASSERT_EQ(static_cast<double>(q), roundRef(x, 4, mode)) << raw << " " << roundingName(mode);
      const double err = toDouble(q, 4) - x;
      if (mode == Rounding::Truncate) {
        ASSERT_LE(err, 0.0);
        ASSERT_GT(err, -std::ldexp(1.0, -4));
      } else {
        ASSERT_LE(std::fabs(err), std::ldexp(1.0, -5));
      }
    }
  }
}

TEST(Quantizer, TiesFollowTheMode) {
  // 0x0018 = 1.5 LSB of Q.4 in Q.8 terms: 24/16 = 1.5 -> half-up 2, half-even 2;
  // 0x0008 = 0.5 -> half-up 1, half-even 0; -0.5 -> half-up 0, half-even 0, truncate -1.
  const Format up{16, 4, Rounding::HalfUp, Overflow::Wrap};
  const Format even{16, 4, Rounding::HalfEven, Overflow::Wrap};
  const Format trunc{16, 4, Rounding::Truncate, Overflow::Wrap};
  EXPECT_EQ(quantize(24, 8, up), 2);
  EXPECT_EQ(quantize(24, 8, even), 2);
  EXPECT_EQ(quantize(8, 8, up), 1);
  EXPECT_EQ(quantize(8, 8, even), 0);
  EXPECT_EQ(quantize(-8, 8, up), 0);
  EXPECT_EQ(quantize(-8, 8, even), 0);
  EXPECT_EQ(quantize(-8, 8, trunc), -1);
  EXPECT_EQ(quantize(-24, 8, even), -2);
}

TEST(Quantizer, AllQ7_8WordsIntoEightBitsWrapOrSaturateAndCountOverflows) {
  // Q7.8 -> Q3.4 (8 bits): rounding drops 4 bits, range drops 4 integer bits.
  for (Overflow mode : {Overflow::Wrap, Overflow::Saturate}) {
    const Format out{8, 4, Rounding::HalfUp, mode};
    int overflows = 0;
    int expectedOverflows = 0;
    for (std::int64_t raw = kMin16; raw <= kMax16; ++raw) {
      const auto rounded = static_cast<std::int64_t>(roundRef(toDouble(raw, 8), 4, Rounding::HalfUp));
      const bool outOfRange = rounded < -128 || rounded > 127;
      expectedOverflows += outOfRange ? 1 : 0;
      bool ovf = false;
      const std::int64_t q = quantize(raw, 8, out, ovf);
      overflows += ovf ? 1 : 0;
      ASSERT_EQ(ovf, outOfRange) << raw;
      if (mode == Overflow::Wrap) {
        ASSERT_EQ(q, static_cast<std::int8_t>(static_cast<std::uint8_t>(rounded & 0xFF))) << raw;
      } else {
        ASSERT_EQ(q, rounded < -128 ? -128 : (rounded > 127 ? 127 : rounded)) << raw;
      }
    }
    EXPECT_EQ(overflows, expectedOverflows);
    EXPECT_GT(overflows, 60000);  // the range really was exceeded
  }
}

TEST(Quantizer, AppendingFractionBitsIsExact) {
  const Format out{24, 16, Rounding::Truncate, Overflow::Wrap};
  for (std::int64_t raw = kMin16; raw <= kMax16; ++raw) {
    bool ovf = true;
    ASSERT_EQ(quantize(raw, 8, out, ovf), raw * 256);
    ASSERT_FALSE(ovf);
  }
}

TEST(Quantizer, HostConversionRoundsByItsOwnMode) {
  // The paper's step 0.01 rs in plain Q7.8: truncation gives 2/256 = 0.0078125.
  EXPECT_EQ(fromDouble(0.01, kQ7_8, Rounding::Truncate), 2);
  EXPECT_EQ(fromDouble(0.01, kQ7_8, Rounding::HalfUp), 3);
  EXPECT_EQ(fromDouble(-0.01, kQ7_8, Rounding::Truncate), -3);
  EXPECT_EQ(fromDouble(1.5 / 256, kQ7_8, Rounding::HalfEven), 2);
  EXPECT_EQ(fromDouble(2.5 / 256, kQ7_8, Rounding::HalfEven), 2);
  bool ovf = false;
  EXPECT_EQ(fromDouble(200.0, kQ7_8, Rounding::HalfUp, ovf), 200 * 256 - 65536);  // wraps
  EXPECT_TRUE(ovf);
  EXPECT_EQ(fromDouble(200.0, Format{16, 8, Rounding::HalfUp, Overflow::Saturate}, Rounding::HalfUp), kMax16);
  EXPECT_EQ(formatName(kQ7_8), "Q7.8");
  EXPECT_EQ(formatName(Format{18, 16}), "Q1.16");
}

// ------------------------------------------------------ compile-time Fixed

TEST(FixedType, ProductsAndSumsWidenAndOnlyStoreLoses) {
  const Q7_8 a = Q7_8::fromRaw(kMax16);
  const Q7_8 b = Q7_8::fromRaw(kMin16);
  const auto p = a * b;
  static_assert(decltype(p)::kWidth == 32 && decltype(p)::kFrac == 16);
  EXPECT_EQ(p.raw, kMax16 * kMin16);
  const auto s = a + Fixed<18, 16>::fromRaw(1);
  static_assert(decltype(s)::kFrac == 16 && decltype(s)::kWidth == 25);
  EXPECT_EQ(s.raw, kMax16 * 256 + 1);
  bool ovf = false;
  const auto back = store<16, 8, Rounding::HalfUp, Overflow::Saturate>(p, &ovf);
  EXPECT_TRUE(ovf);
  EXPECT_EQ(back.raw, kMin16);
  // Exhaustive: a Q7.8 times 0.5 stored back is a correctly rounded halving.
  const auto half = Fixed<16, 14>::fromRaw(1 << 13);
  for (std::int64_t raw = kMin16; raw <= kMax16; ++raw) {
    const auto q = store<16, 8, Rounding::HalfEven>(Q7_8::fromRaw(raw) * half);
    ASSERT_EQ(static_cast<double>(q.raw), std::nearbyint(static_cast<double>(raw) / 2.0)) << raw;
  }
}

// -------------------------------------------------------------- square root

TEST(SquareRoot, RecurrenceEqualsExactIntegerRootAtEveryTransition) {
  // floor(sqrt) is monotonic; checking both sides of every step q^2 and every
  // rounding point q^2 + q (sqrt = q + 1/2 - ...) for all 16-bit roots proves
  // the 32-bit radicand range.
  for (std::uint64_t q = 0; q < 65536; ++q) {
    for (std::uint64_t r : {q * q, q * q + q, q * q + q + 1, q * q + 2 * q}) {
      if (r >= (std::uint64_t{1} << 32) || r >= (q + 1) * (q + 1)) continue;
      const SqrtResult it = sqrtIterative(r, 32);
      const SqrtResult fast = sqrtFast(r);
      ASSERT_EQ(it.root, q) << r;
      ASSERT_EQ(it.remainder, r - q * q) << r;
      ASSERT_EQ(fast.root, it.root) << r;
      ASSERT_EQ(fast.remainder, it.remainder) << r;
    }
    if (q > 0) {
      ASSERT_EQ(sqrtIterative(q * q - 1, 32).root, q - 1);
      ASSERT_EQ(sqrtFast(q * q - 1).root, q - 1);
    }
  }
}

TEST(SquareRoot, FastEqualsRecurrenceOnRandomWideRadicands) {
  std::mt19937_64 rng(12345);
  for (int i = 0; i < 200000; ++i) {
    const std::uint64_t r = rng() >> 2;  // < 2^62
    const SqrtResult it = sqrtIterative(r, 62);
    const SqrtResult fast = sqrtFast(r);
    ASSERT_EQ(fast.root, it.root) << r;
    ASSERT_EQ(fast.remainder, it.remainder) << r;
  }
}

// Every 16-bit input word of a square-root operator: both forms agree and the
// result is sqrt rounded to nearest (half-up, half-even) or down (truncate).
void checkSqrtOperatorExhaustive(const Format& in, Format out) {
  for (Rounding mode : {Rounding::Truncate, Rounding::HalfUp, Rounding::HalfEven}) {
    out.rounding = mode;
    const SqrtOperator op = SqrtOperator::make(in, out);
    for (std::int64_t raw = in.minRaw(); raw <= in.maxRaw(); ++raw) {
      bool ovf1 = false;
      bool ovf2 = false;
      const std::int64_t a = op.apply(raw, ovf1);
      const std::int64_t b = op.applyIterative(raw, ovf2);
      ASSERT_EQ(a, b) << raw;
      ASSERT_EQ(ovf1, ovf2);
      if (raw < 0) {
        ASSERT_TRUE(ovf1);
        ASSERT_EQ(a, 0);
        continue;
      }
      const double exact = std::sqrt(toDouble(raw, in));
      const double scaled = std::ldexp(exact, out.frac);
      const double expected = mode == Rounding::Truncate ? std::floor(scaled) : std::floor(scaled + 0.5);
      if (expected > static_cast<double>(out.maxRaw())) {
        ASSERT_TRUE(ovf1) << raw;
        continue;
      }
      ASSERT_FALSE(ovf1) << raw;
      ASSERT_EQ(static_cast<double>(a), expected) << raw;
      const double err = toDouble(a, out) - exact;
      ASSERT_LE(std::fabs(err), mode == Rounding::Truncate ? out.lsb() : out.lsb() / 2) << raw;
    }
  }
}

TEST(SquareRoot, AllQ7_8InputsToQ7_8) { checkSqrtOperatorExhaustive(kQ7_8, kQ7_8); }
TEST(SquareRoot, AllSixteenBitInputsWithSixteenFractionBitsToQ7_8) {
  checkSqrtOperatorExhaustive(Format{16, 16}, kQ7_8);
}
TEST(SquareRoot, AllSixteenBitInputsToEighteenBitRoot) {
  checkSqrtOperatorExhaustive(Format{16, 12}, Format{18, 14});
}

TEST(SquareRoot, DefaultOperatorHasSixteenIterations) {
  const SqrtOperator op = SqrtOperator::make(Format{32, 16}, kQ7_8);
  EXPECT_EQ(op.alignShift, 0);
  EXPECT_EQ(op.radicandBits, 32);
  EXPECT_EQ(op.iterations(), 16);
}

// ------------------------------------------------------------------ divider

TEST(Divider, RecurrenceEqualsIntegerDivision) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 200000; ++i) {
    const std::uint64_t n = rng() >> 3;
    const std::uint64_t d = (rng() >> (3 + rng() % 58)) + 1;
    const DivResult r = divideIterative(n, d, 61);
    ASSERT_EQ(r.quotient, n / d);
    ASSERT_EQ(r.remainder, n % d);
  }
}

void checkReciprocalExhaustive(const Format& in, Format out) {
  for (Rounding mode : {Rounding::Truncate, Rounding::HalfUp, Rounding::HalfEven}) {
    out.rounding = mode;
    const ReciprocalOperator op = ReciprocalOperator::make(in, out);
    int overflows = 0;
    for (std::int64_t raw = in.minRaw(); raw <= in.maxRaw(); ++raw) {
      bool ovf1 = false;
      bool ovf2 = false;
      const std::int64_t a = op.apply(raw, ovf1);
      const std::int64_t b = op.applyIterative(raw, ovf2);
      ASSERT_EQ(a, b) << raw;
      ASSERT_EQ(ovf1, ovf2);
      if (raw <= 0) {
        ASSERT_TRUE(ovf1);
        ASSERT_EQ(a, out.maxRaw());
        continue;
      }
      // 2^(fi+fo) / raw is exact enough in double to round: ties are exact.
      const double scaled = std::ldexp(1.0, in.frac + out.frac) / static_cast<double>(raw);
      double expected = std::floor(scaled);
      if (mode == Rounding::HalfUp) expected = std::floor(scaled + 0.5);
      if (mode == Rounding::HalfEven) expected = std::nearbyint(scaled);
      if (expected > static_cast<double>(out.maxRaw())) {
        ASSERT_TRUE(ovf1) << raw;
        ++overflows;
        continue;
      }
      ASSERT_FALSE(ovf1) << raw;
      ASSERT_EQ(static_cast<double>(a), expected) << raw << " " << roundingName(mode);
      const double exact = 1.0 / toDouble(raw, in);
      const double err = toDouble(a, out) - exact;
      ASSERT_LE(std::fabs(err), mode == Rounding::Truncate ? out.lsb() : out.lsb() / 2) << raw;
    }
    EXPECT_GT(overflows, 0);  // tiny lengths really overflow
  }
}

TEST(Divider, AllQ7_8LengthsToQ7_8) { checkReciprocalExhaustive(kQ7_8, kQ7_8); }
TEST(Divider, AllQ7_8LengthsToQ3_12) { checkReciprocalExhaustive(kQ7_8, Format{16, 12}); }
TEST(Divider, AllQ4_13LengthsToQ4_13) { checkReciprocalExhaustive(Format{18, 13}, Format{18, 13}); }

TEST(Divider, DefaultOperatorHasSeventeenIterations) {
  EXPECT_EQ(ReciprocalOperator::make(kQ7_8, kQ7_8).quotientBits, 17);
}

// ---------------------------------------------------- constant multiplier

TEST(ConstantMultiplier, EquationThirteenAndThePapersFigures) {
  // h = 0.01 rs: eq. (13) gives w = 14 - floor(log2 0.01) = 21, capped at 16.
  EXPECT_EQ(ConstantMultiplier::optimalPoint(0.01, 16, Rounding::Truncate), 16);
  const auto h16 = ConstantMultiplier::make("h", 0.01, 16, 16, Rounding::Truncate);
  EXPECT_EQ(h16.raw, 655);
  EXPECT_NEAR(h16.quantized(), 0.0099945, 1e-7);
  const auto h15 = ConstantMultiplier::make("h", 0.01, 16, 15, Rounding::Truncate);
  EXPECT_EQ(h15.raw, 327);  // the paper's 0.0099793
  EXPECT_NEAR(h15.quantized(), 0.0099793, 1e-7);
  EXPECT_NEAR(h15.relativeError(), -0.0021, 1e-4);  // "0.2 %"
  const auto h8 = ConstantMultiplier::make("h", 0.01, 16, 8, Rounding::Truncate);
  EXPECT_EQ(h8.quantized(), 0.0078125);
  EXPECT_NEAR(h8.relativeError(), -0.21875, 1e-12);  // "21.9 %"
  // Other constants of the paper's parameters (scaled by r = 0.1).
  EXPECT_EQ(ConstantMultiplier::optimalPoint(1.0, 16, Rounding::Truncate), 14);
  EXPECT_EQ(ConstantMultiplier::optimalPoint(-10.0, 16, Rounding::Truncate), 11);
  EXPECT_EQ(ConstantMultiplier::optimalPoint(-250.0 * 0.1 / 120.0, 16, Rounding::Truncate), 16);
  // Eq. (12): 1.99999 rounds to 2^15 at w = 14, so w must drop to 13.
  EXPECT_EQ(ConstantMultiplier::optimalPoint(1.99999, 16, Rounding::HalfUp), 13);
  EXPECT_EQ(ConstantMultiplier::optimalPoint(1.99999, 16, Rounding::Truncate), 14);
}

TEST(ConstantMultiplier, AllQ7_8InputsAreRoundedProductsOfTheStoredConstant) {
  for (double c : {0.01, -0.2083333333, 0.8333333333, -10.0, 1.0}) {
    for (bool optimized : {false, true}) {
      const int w = optimized ? ConstantMultiplier::optimalPoint(c, 16, Rounding::Truncate) : 8;
      const auto m = ConstantMultiplier::make("c", c, 16, w, Rounding::Truncate);
      for (std::int64_t raw = kMin16; raw <= kMax16; ++raw) {
        bool ovf = false;
        const std::int64_t q = m.apply(raw, 8, kQ7_8, ovf);
        const double exactProduct = m.quantized() * toDouble(raw, 8);  // exact in double
        const double expected = std::floor(std::ldexp(exactProduct, 8) + 0.5);
        if (expected > kMax16 || expected < kMin16) {
          ASSERT_TRUE(ovf) << c << " " << raw;
          continue;
        }
        ASSERT_FALSE(ovf);
        ASSERT_EQ(static_cast<double>(q), expected) << c << " " << raw;
        // Bound against the real constant: half an LSB plus the constant's error.
        const double err = std::fabs(toDouble(q, 8) - c * toDouble(raw, 8));
        ASSERT_LE(err, 1.0 / 512 + std::fabs(m.quantized() - c) * std::fabs(toDouble(raw, 8)) + 1e-12);
      }
    }
  }
}

}  // namespace
}  // namespace rheo::fixed
