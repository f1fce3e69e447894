#pragma once
// The engine "rtl": the circuit's RTL (rtl/rheo_top.v) run by its Verilated
// model through the host port (docs/rtl.md). Internal to src/ and the RTL benches.
#include <cstdint>
#include <memory>

#include "rheo/engine.hpp"
#include "rheo/fixed/datapath.hpp"
#include "rheo/model.hpp"
#include "rheo/result.hpp"

namespace rheo::rtl {

/// Parameters the Verilated rheo_top was built with (rtl/rheo_top.v defaults).
inline constexpr int kMassAddressBits = 10;
inline constexpr int kEdgeAddressBits = 12;

class RtlEngine : public Engine {
 public:
  /// Words read back from the circuit's RAMs (raw two's complement values).
  virtual std::int64_t positionWord(std::size_t vertex, int component) const = 0;
  virtual std::int64_t velocityWord(std::size_t vertex, int component) const = 0;
  virtual std::int64_t voigtWord(std::size_t edge) const = 0;
  /// Clocks of the last step as counted by the controller.
  virtual std::int64_t cyclesLastStep() const = 0;
};

/// Checks that `config` is what the RTL computes (Q7.8 words, 32/16 lensq,
/// one rounding and overflow mode: the build's) and the model fits the RAMs.
Result<std::unique_ptr<RtlEngine>> makeRtlEngine(const Model& model, const fixed::DatapathConfig& config);

}  // namespace rheo::rtl
