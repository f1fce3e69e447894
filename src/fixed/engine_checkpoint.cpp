// The fixed and hybrid engines' native state for checkpoints: the RAM words,
// the host's l_v (hybrid), the step index and the register statistics, in
// the one order of visitNative (docs/reliability.md).
#include <bit>
#include <type_traits>

#include "fixed/engine_impl.hpp"

namespace rheo::fixed::detail {
namespace {

/// Appends every visited value's 64-bit pattern.
struct WordWriter {
  std::vector<std::uint64_t> out;
  template <class T>
  void word(const T& v) {
    if constexpr (std::is_same_v<T, double>) out.push_back(std::bit_cast<std::uint64_t>(v));
    else out.push_back(static_cast<std::uint64_t>(static_cast<std::int64_t>(v)));
  }
};

/// Reads the visited values back in the same order (the count is checked first).
struct WordReader {
  std::span<const std::uint64_t> in;
  std::size_t at = 0;
  template <class T>
  void word(T& v) {
    const std::uint64_t w = in[at++];
    if constexpr (std::is_same_v<T, double>) v = std::bit_cast<double>(w);
    else v = static_cast<T>(static_cast<std::int64_t>(w));
  }
};

}  // namespace

template <class Self, class Cursor>
void FixedEngineImpl::visitNative(Self& e, Cursor& c) {
  const auto all = [&c](auto& range) {
    for (auto& v : range) c.word(v);
  };
  c.word(e.n_);
  for (auto& ram : e.x_) all(ram);
  for (auto& ram : e.v_) all(ram);
  all(e.u_);
  if (e.config_.tem == TemMode::Float) all(e.lv_);
  all(e.stats_.overflows);
  all(e.stats_.firstOverflowStep);
  all(e.stats_.peak);
}

Result<std::vector<std::uint64_t>> FixedEngineImpl::nativeState() const {
  WordWriter w;
  visitNative(*this, w);
  return std::move(w.out);
}

Status FixedEngineImpl::setNativeState(std::span<const std::uint64_t> words) {
  WordWriter count;  // the count first, so a refused checkpoint changes nothing
  visitNative(*this, count);
  if (words.size() != count.out.size())
    return Error{"state has " + std::to_string(words.size()) + " words, engine '" + name_ + "' on this model needs " +
                 std::to_string(count.out.size())};
  WordReader r{words};
  visitNative(*this, r);
  loads_.forget();
  return okStatus();
}

}  // namespace rheo::fixed::detail
