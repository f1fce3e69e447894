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
/// The SI state of a circuit's state words, shared by every engine that holds
/// them (the fixed engine, the Verilated circuits): x words are m, v words
/// m/rs (divided by the unit scaling r), u words l_v - L in m. The callables
/// give the words: x(vertex, component), v(vertex, component), u(edge).
template <class XWord, class VWord, class UWord>
void stateFromWords(const Model& model, const DatapathConfig& config, XWord&& x, VWord&& v, UWord&& u, State& s) {
  const std::size_t nm = model.vertexCount(), ne = model.edgeCount();
  s.x.resize(nm);
  s.v.resize(nm);
  s.lv.resize(ne);
  for (std::size_t i = 0; i < nm; ++i) {
    for (int c = 0; c < 3; ++c) {
      s.x[i][c] = toDouble(x(i, c), config.format(Reg::X));
      s.v[i][c] = toDouble(v(i, c), config.format(Reg::V)) / config.r;
    }
  }
  for (std::size_t k = 0; k < ne; ++k) s.lv[k] = model.restLength[k] + toDouble(u(k), config.format(Reg::U));
}

/// Words of the external forces active at time t, per vertex and component,
/// as the host loads them into the circuit's F_ext RAM: N r^2 in the F_ext
/// format, rounded by the configuration's input rounding.
inline std::vector<std::array<std::int64_t, 3>> externalForceWords(const Model& model, const DatapathConfig& config,
                                                                   double t) {
  std::vector<Vec3> sum(model.vertexCount(), Vec3{});
  accumulateLoads(model, t, sum);
  const double r2 = config.r * config.r;
  std::vector<std::array<std::int64_t, 3>> words(model.vertexCount());
  for (std::size_t i = 0; i < words.size(); ++i)
    for (int c = 0; c < 3; ++c) words[i][c] = fromDouble(sum[i][c] * r2, config.format(Reg::Fext), config.inputRounding);
  return words;
}

Result<std::unique_ptr<FixedEngine>> makeFixedEngine(const Model& model, const DatapathConfig& config,
                                                     const FixedEngineOptions& options = {});

}  // namespace rheo::fixed
