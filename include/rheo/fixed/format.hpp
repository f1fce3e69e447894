#pragma once
/// \file
/// Bit-accurate fixed-point words: a runtime Format (width, fraction bits,
/// rounding, overflow) and the one quantizer every register of the circuit
/// model uses. Arithmetic on raw words widens (a product has the sum of the
/// widths, a sum one more bit); rounding and overflow happen only in
/// quantize(), i.e. where a value is stored into a register. Bit-level
/// definitions: docs/fixed-point.md, section "Quantizer".

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace rheo::fixed {

/// How the bits below the new least significant bit are dropped.
enum class Rounding : std::uint8_t {
  Truncate,  ///< floor (two's complement truncation: toward -infinity)
  HalfUp,    ///< add half an LSB, then truncate: nearest, ties toward +infinity (paper)
  HalfEven,  ///< nearest, ties to the even word ("JIS" rounding)
};

/// What happens when a rounded value does not fit the word.
enum class Overflow : std::uint8_t {
  Wrap,      ///< keep the low `width` bits, sign-extended (plain adder)
  Saturate,  ///< clamp to the largest or smallest word
};

/// Widest word a register may have (the datapath check limits products to 62 bits).
inline constexpr int kMaxWidth = 32;
/// Widest intermediate (product, sum) the datapath may form, bits incl. sign.
inline constexpr int kMaxWideBits = 62;

/// A two's complement word of `width` bits with `frac` fraction bits
/// (value = raw * 2^-frac), and how values are stored into it.
struct Format {
  int width = 16;  ///< bits including sign, 2..kMaxWidth (32)
  int frac = 8;    ///< fraction bits, 0..width+16 (more than width: a tiny range)
  Rounding rounding = Rounding::HalfUp;
  Overflow overflow = Overflow::Wrap;

  constexpr std::int64_t maxRaw() const { return (std::int64_t{1} << (width - 1)) - 1; }
  constexpr std::int64_t minRaw() const { return -(std::int64_t{1} << (width - 1)); }
  /// Value of one LSB, 2^-frac.
  double lsb() const;
  double maxValue() const { return static_cast<double>(maxRaw()) * lsb(); }
  friend constexpr bool operator==(const Format&, const Format&) = default;
};

/// The paper's word: 16 bits, 1 sign, 7 integer and 8 fraction bits, round-half-up.
inline constexpr Format kQ7_8{16, 8, Rounding::HalfUp, Overflow::Wrap};

/// Shifts `raw` right by `shift` > 0 bits with rounding (no overflow check):
/// the rounded value of raw * 2^-shift as an integer.
constexpr std::int64_t roundShift(std::int64_t raw, int shift, Rounding mode) {
  switch (mode) {
    case Rounding::Truncate:
      return raw >> shift;
    case Rounding::HalfUp:
      return (raw + (std::int64_t{1} << (shift - 1))) >> shift;
    case Rounding::HalfEven: {
      const std::int64_t q = raw >> shift;
      const std::int64_t rem = raw & ((std::int64_t{1} << shift) - 1);
      const std::int64_t half = std::int64_t{1} << (shift - 1);
      return q + ((rem > half || (rem == half && (q & 1) != 0)) ? 1 : 0);
    }
  }
  return raw >> shift;
}

/// Brings an already rounded integer into `f`'s range: wraps to the low
/// width bits (sign-extended) or saturates. `overflowed` is set when it did not fit.
constexpr std::int64_t fitWord(std::int64_t q, const Format& f, bool& overflowed) {
  if (q >= f.minRaw() && q <= f.maxRaw()) {
    overflowed = false;
    return q;
  }
  overflowed = true;
  if (f.overflow == Overflow::Saturate) return q < 0 ? f.minRaw() : f.maxRaw();
  const int unused = 64 - f.width;
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(q) << unused) >> unused;
}

/// Stores `raw` (a wide word with `fracIn` fraction bits) into format `f`:
/// aligns to f.frac (rounding by f.rounding when bits are dropped, exact when
/// bits are appended), then fits the width by f.overflow. This is the only
/// place where precision or range is lost. Precondition: the aligned value
/// fits 63 bits (guaranteed by DatapathConfig::validate for the datapath).
constexpr std::int64_t quantize(std::int64_t raw, int fracIn, const Format& f, bool& overflowed) {
  const int shift = fracIn - f.frac;
  std::int64_t q = raw;
  if (shift > 0) {
    q = roundShift(raw, shift, f.rounding);
  } else if (shift < 0) {
    q = static_cast<std::int64_t>(static_cast<std::uint64_t>(raw) << -shift);
  }
  return fitWord(q, f, overflowed);
}

/// Same, ignoring whether it overflowed.
constexpr std::int64_t quantize(std::int64_t raw, int fracIn, const Format& f) {
  bool overflowed = false;
  return quantize(raw, fracIn, f, overflowed);
}

/// Converts a real number (host side: scenario input, constants) into a word
/// of `f`: value * 2^frac rounded by `mode` (not f.rounding: the host's
/// conversion is a separate choice), then fitted by f.overflow.
/// NaN converts to 0 and counts as overflow.
std::int64_t fromDouble(double value, const Format& f, Rounding mode, bool& overflowed);
std::int64_t fromDouble(double value, const Format& f, Rounding mode);

/// Value of a word of `f`.
double toDouble(std::int64_t raw, const Format& f);
/// Value of a wide word with `frac` fraction bits.
double toDouble(std::int64_t raw, int frac);

/// "truncate", "half-up", "half-even" and back.
std::string_view roundingName(Rounding mode);
std::optional<Rounding> parseRounding(std::string_view name);
/// "wrap", "saturate" and back.
std::string_view overflowName(Overflow mode);
std::optional<Overflow> parseOverflow(std::string_view name);

/// "Q7.8" for (16, 8): Q<integer bits>.<fraction bits>, sign not counted;
/// "s16.8" style when frac > width - 1.
std::string formatName(const Format& f);

}  // namespace rheo::fixed
