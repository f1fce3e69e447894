// The fixed engine's overflow verdict: when the register overflows have left
// the state words meaningless, advance() ends as a blow-up (exit 3), and the
// report says what the run's overflows came to (docs/fixed-point.md section 5).
//   - a position word wrapped (register x overflowed in wrap mode): the vertex
//     jumped across the word's whole range;
//   - every free vertex pinned at the limit of its position word (register x
//     saturated everywhere): the object left the range the words can hold;
//   - more overflow events in all than `[fixed] max_overflows` (when >= 0);
//   - any overflow with `fatal_overflow = true`.
#include <fmt/format.h>

#include <cstdlib>

#include "fixed/engine_impl.hpp"

namespace rheo::fixed::detail {

namespace {

/// The register whose first overflow came last at or before step n (the one
/// that made the count cross a bound), else Reg::X.
Reg lastFirstOverflow(const RegisterStats& stats) {
  int best = static_cast<int>(Reg::X);
  for (int r = 0; r < kRegCount; ++r)
    if (stats.overflows[r] > 0 && stats.firstOverflowStep[r] >= stats.firstOverflowStep[best]) best = r;
  return static_cast<Reg>(best);
}

}  // namespace

std::optional<BlowUp> FixedEngineImpl::overflowVerdict(std::uint64_t xOverflowsBefore) const {
  const std::int64_t step = n_ - 1;
  const std::uint64_t total = stats_.totalOverflows();
  if (config_.fatalOverflow) {
    for (int r = 0; r < kRegCount; ++r)
      if (stats_.firstOverflowStep[r] == step)
        return BlowUp{step, 0, false, fmt::format("overflow in register '{}'", regName(static_cast<Reg>(r)))};
  }
  if (stats_.overflows[static_cast<int>(Reg::X)] != xOverflowsBefore) {
    const Format& fx = config_.format(Reg::X);
    if (fx.overflow == Overflow::Wrap) {
      // The wrapped vertex is the one farthest (in words) from its rest position.
      std::size_t worst = 0;
      std::int64_t far = -1;
      for (std::size_t i = 0; i < model_.vertexCount(); ++i)
        for (int c = 0; c < 3; ++c) {
          const std::int64_t rest = fromDouble(model_.mesh.positions[i][c], fx, config_.inputRounding);
          const std::int64_t d = std::llabs(x_[c][i] - rest);
          if (d > far) far = d, worst = i;
        }
      return BlowUp{step, static_cast<std::uint32_t>(worst), false,
                    fmt::format("a position word wrapped (register 'x' overflowed in wrap mode; its words reach "
                                "+-{} m): the vertex jumped across the word's range",
                                fx.maxValue())};
    }
    std::optional<std::uint32_t> free;
    bool pinned = true;
    for (std::size_t i = 0; i < model_.vertexCount() && pinned; ++i) {
      if (model_.fixed[i] != 0) continue;
      bool any = false;
      for (int c = 0; c < 3; ++c) any = any || x_[c][i] == fx.minRaw() || x_[c][i] == fx.maxRaw();
      pinned = any;
      if (!free) free = static_cast<std::uint32_t>(i);
    }
    if (pinned && free)
      return BlowUp{step, *free, false,
                    fmt::format("every free vertex is pinned at the limit of its position word (register 'x' "
                                "saturated at +-{} m)",
                                fx.maxValue())};
  }
  if (config_.maxOverflows >= 0 && total > static_cast<std::uint64_t>(config_.maxOverflows))
    return BlowUp{step, 0, false,
                  fmt::format("{} register overflows, beyond the bound {} ([fixed] max_overflows; the last register "
                              "to start overflowing: '{}')",
                              total, config_.maxOverflows, regName(lastFirstOverflow(stats_)))};
  return std::nullopt;
}

std::string FixedEngineImpl::overflowVerdictLine() const {
  int registers = 0;
  for (std::uint64_t n : stats_.overflows) registers += n > 0 ? 1 : 0;
  const std::string bound =
      config_.maxOverflows >= 0 ? fmt::format("within the bound {} ([fixed] max_overflows)", config_.maxOverflows)
                                : "no bound set ([fixed] max_overflows)";
  return fmt::format(
      "fixed: overflow verdict: {} overflow(s) in {} of {} registers, {}; no position word wrapped, not every vertex "
      "pinned",
      stats_.totalOverflows(), registers, kRegCount, bound);
}

}  // namespace rheo::fixed::detail
