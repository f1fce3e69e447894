// Host-side conversions and names of fixed-point formats.
#include "rheo/fixed/format.hpp"

#include <cmath>

#include <fmt/format.h>

namespace rheo::fixed {

double Format::lsb() const { return std::ldexp(1.0, -frac); }

std::int64_t fromDouble(double value, const Format& f, Rounding mode, bool& overflowed) {
  if (std::isnan(value)) {
    overflowed = true;
    return 0;
  }
  const double scaled = std::ldexp(value, f.frac);  // exact: a power of two
  double r = 0.0;
  switch (mode) {
    case Rounding::Truncate: r = std::floor(scaled); break;
    case Rounding::HalfUp: r = std::floor(scaled + 0.5); break;
    case Rounding::HalfEven: {
      r = std::floor(scaled);
      const double rem = scaled - r;  // exact for |scaled| < 2^52
      if (rem > 0.5 || (rem == 0.5 && std::fmod(r, 2.0) != 0.0)) r += 1.0;
      break;
    }
  }
  // Beyond int64 even wrapping has no defined word: such values saturate.
  constexpr double kLimit = 4.0e18;
  if (r > kLimit || r < -kLimit) {
    overflowed = true;
    return r < 0 ? f.minRaw() : f.maxRaw();
  }
  return fitWord(static_cast<std::int64_t>(r), f, overflowed);
}

std::int64_t fromDouble(double value, const Format& f, Rounding mode) {
  bool overflowed = false;
  return fromDouble(value, f, mode, overflowed);
}

double toDouble(std::int64_t raw, int frac) { return std::ldexp(static_cast<double>(raw), -frac); }
double toDouble(std::int64_t raw, const Format& f) { return toDouble(raw, f.frac); }

std::string_view roundingName(Rounding mode) {
  switch (mode) {
    case Rounding::Truncate: return "truncate";
    case Rounding::HalfUp: return "half-up";
    case Rounding::HalfEven: return "half-even";
  }
  return "?";
}

std::optional<Rounding> parseRounding(std::string_view name) {
  if (name == "truncate") return Rounding::Truncate;
  if (name == "half-up") return Rounding::HalfUp;
  if (name == "half-even") return Rounding::HalfEven;
  return std::nullopt;
}

std::string_view overflowName(Overflow mode) { return mode == Overflow::Wrap ? "wrap" : "saturate"; }

std::optional<Overflow> parseOverflow(std::string_view name) {
  if (name == "wrap") return Overflow::Wrap;
  if (name == "saturate") return Overflow::Saturate;
  return std::nullopt;
}

std::string formatName(const Format& f) {
  if (f.frac >= 0 && f.frac <= f.width - 1) return fmt::format("Q{}.{}", f.width - 1 - f.frac, f.frac);
  return fmt::format("s{}.{}", f.width, f.frac);
}

}  // namespace rheo::fixed
