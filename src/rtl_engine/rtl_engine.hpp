#pragma once
// The engine "rtl": the circuit's RTL (rtl/rheo_top.v) run by its Verilated
// model through the host port (docs/rtl.md). Internal to src/ and the RTL benches.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rheo/engine.hpp"
#include "rheo/fixed/datapath.hpp"
#include "rheo/model.hpp"
#include "rheo/partition.hpp"
#include "rheo/result.hpp"
#include "rtl_engine/schedule.hpp"

namespace rheo::rtl {

/// One Verilated build of rheo_top: its parameters, read back from the
/// circuit's host port (register bank 8), not restated here.
struct RtlBuild {
  std::string name;                   ///< "q7_8" (the paper's), "q7_10" (18-bit words)
  int width = 0, frac = 0;            ///< W, F: every register but lensq
  int lensqWidth = 0, lensqFrac = 0;  ///< LW, LF
  fixed::Rounding rounding = fixed::Rounding::HalfUp;
  fixed::Overflow overflow = fixed::Overflow::Wrap;
  int massAddressBits = 0, edgeAddressBits = 0;
  std::int64_t dTe = 0, dMm = 0;  ///< clocks of TEM / MPM mode beyond n_e / n_m
  int modules = 1;                ///< P_M: 1 for rheo_top, rheo_multi_top's P_M otherwise
  /// The datapath configuration this build computes (DatapathConfig defaults
  /// for everything the circuit does not fix).
  fixed::DatapathConfig datapath() const;
};

/// The builds linked into rheo, the paper's first.
const std::vector<RtlBuild>& rtlBuilds();

class RtlEngine : public Engine {
 public:
  virtual const RtlBuild& build() const = 0;
  /// Words read back from the circuit's RAMs (raw two's complement values).
  virtual std::int64_t positionWord(std::size_t vertex, int component) const = 0;
  virtual std::int64_t velocityWord(std::size_t vertex, int component) const = 0;
  virtual std::int64_t voigtWord(std::size_t edge) const = 0;
  /// Clocks of the last step as counted by the controller.
  virtual std::int64_t cyclesLastStep() const = 0;
  /// P_M > 1 only: the slot programs and the partition they came from.
  virtual const Schedule* schedule() const { return nullptr; }
  virtual const Partition* partition() const { return nullptr; }
};

/// Picks the build whose words, roundings and overflows are `config`'s (an
/// error lists the builds otherwise) and checks the model fits its RAMs.
Result<std::unique_ptr<RtlEngine>> makeRtlEngine(const Model& model, const fixed::DatapathConfig& config);

/// The rheo_multi_top builds linked into rheo (P_M = 1, 2, 4; Q7.8, wrap).
const std::vector<RtlBuild>& rtlMultiBuilds();

/// rheo_multi_top with P_M = partition.parts Main modules, each loaded with
/// its group; the build with that P_M must compute `config`. (The engine
/// "rtl" with modules = 1 is rheo_top, makeRtlEngine.)
Result<std::unique_ptr<RtlEngine>> makeRtlMultiEngine(const Model& model, const fixed::DatapathConfig& config,
                                                      const Partition& partition);

/// Why `config` is not what `build` computes ("" when it is).
std::string buildMismatch(const RtlBuild& build, const fixed::DatapathConfig& config);

}  // namespace rheo::rtl
