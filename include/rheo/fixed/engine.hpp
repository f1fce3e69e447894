#pragma once
/// \file
/// The bit-accurate engines: `fixed` (the whole circuit of Figs. 4-7 in fixed
/// point) and `hybrid` (Fig. 8: TEM in double on the host, MPM in fixed
/// point). Both advance words exactly as docs/fixed-point.md section 3
/// defines; results are identical for any thread count and build type.

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "rheo/engine.hpp"
#include "rheo/fixed/datapath.hpp"
#include "rheo/fixed/state_words.hpp"

namespace rheo::fixed {

/// Overflow events and value ranges per register since the last setState().
struct RegisterStats {
  std::array<std::uint64_t, kRegCount> overflows{};  ///< events per register
  std::array<std::int64_t, kRegCount> firstOverflowStep{};  ///< -1 = none
  std::array<std::int64_t, kRegCount> peak{};  ///< largest |word| seen (profiling only)
  std::uint64_t totalOverflows() const;
};

/// The fixed-point engine with its configuration and statistics exposed for
/// tests and the explorer.
class FixedEngine : public Engine {
 public:
  ~FixedEngine() override = default;
  virtual const DatapathConfig& config() const = 0;
  virtual const Constants& constants() const = 0;
  virtual const RegisterStats& stats() const = 0;
  /// Native words of the state (x, v per vertex and component; u per edge).
  virtual std::int64_t positionWord(std::size_t vertex, int component) const = 0;
  virtual std::int64_t velocityWord(std::size_t vertex, int component) const = 0;
  virtual std::int64_t voigtWord(std::size_t edge) const = 0;
};

/// Options beyond the datapath configuration.
struct FixedEngineOptions {
  int threads = 1;
  bool profile = false;  ///< track each register's peak |word| (slower)
  /// Always use the kernels that read every format at run time (tests check
  /// that the specialised kernels give the same words).
  bool generic = false;
};

/// Creates the engine; an Error for bad configurations or models the circuit
/// cannot hold (several materials or masses), or an unwritable trace path.
Result<std::unique_ptr<FixedEngine>> makeFixedEngine(const Model& model, const DatapathConfig& config,
                                                     const FixedEngineOptions& options = {});

}  // namespace rheo::fixed

namespace rheo {

/// Registers "fixed" and "hybrid" (both read the [fixed] table) in the engine
/// registry (rheo::rheo does it before main; a program that links rheo::core
/// and rheo::fixed alone calls it once).
void registerFixedEngines();

}  // namespace rheo
