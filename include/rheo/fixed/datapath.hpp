#pragma once
/// \file
/// The circuit's datapath as data: every register of Figs. 5 and 6 with its
/// format, the constants with their decimal points, unit scaling, and the
/// `[fixed]` scenario table that sets them. docs/fixed-point.md section 3
/// defines each stage; section 5 lists the keys.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rheo/config.hpp"
#include "rheo/fixed/format.hpp"
#include "rheo/fixed/operators.hpp"
#include "rheo/model.hpp"
#include "rheo/result.hpp"

namespace rheo::fixed {

/// Every register of the datapath (RAM words first, then TEM, then MPM).
enum class Reg : std::uint8_t {
  X, V, U, Fext, Facc,                                         // RAM: state and accumulators
  Xrel, Vrel, Lensq, Len, Linv, E, Dl, Au, Bdl, Dlv, Slip, F, Fe, Du,  // TEM stages (1)-(9)
  Fsum, Acc, Dv, Dx,                                           // MPM
  Uq, Vq,  // multiplier-input copies of the state accumulators u and v
  Count
};
inline constexpr int kRegCount = static_cast<int>(Reg::Count);

/// "x", "v", "u", ... (the keys of `formats.<name>` and the trace's names).
std::string_view regName(Reg r);
std::optional<Reg> parseReg(std::string_view name);
/// Number of words of a register per edge or vertex (3 for vectors).
int regComponents(Reg r);

/// Signal classes the explorer sweeps together (docs/fixed-point.md 5).
enum class SignalClass : std::uint8_t { Position, Velocity, Force, Length, Voigt, Product, Count };
inline constexpr int kClassCount = static_cast<int>(SignalClass::Count);
std::string_view className(SignalClass c);
std::optional<SignalClass> parseClass(std::string_view name);
SignalClass regClass(Reg r);

/// The multiplier-carrying constants (scaled units).
enum class Const : std::uint8_t { H, Minv, A, B, C2, HTem, Count };
inline constexpr int kConstCount = static_cast<int>(Const::Count);
std::string_view constName(Const c);  ///< "h", "minv", "a", "b", "c2", "h_tem"

/// Where the TEM is computed: in fixed point (the circuit) or in double on
/// the host (the paper's Fig. 8 experiment: "hybrid").
enum class TemMode : std::uint8_t { Fixed, Float };

/// What the trace writer records (docs/trace-format.md).
enum class TraceLevel : std::uint8_t { State, Ram, All };

/// A full configuration of the datapath. Defaults are the paper's circuit:
/// Q7.8 everywhere (lensq: the 32-bit product sum), round-half-up, wrap,
/// r = 0.1, optimized decimal point in the MPM only, eq. (13).
struct DatapathConfig {
  std::array<Format, kRegCount> formats{};
  double r = 0.1;                               ///< unit scaling, Table 1
  int constantWidth = 16;                       ///< bits of each constant word
  Rounding constantRounding = Rounding::Truncate;  ///< host conversion of constants
  Rounding inputRounding = Rounding::HalfUp;    ///< host conversion of state and loads
  bool optimizeMpm = true;                      ///< eq. (13) for h, minv
  bool optimizeTem = false;                     ///< eq. (13) for a, b, c2, h_tem
  std::array<int, kConstCount> handW{};         ///< w set by hand; kAuto = not set
  TemMode tem = TemMode::Fixed;
  bool fatalOverflow = false;                   ///< an overflow ends advance() as a blow-up
  /// More overflow events than this (all registers, the whole run) end
  /// advance() as a blow-up; < 0: no bound. A wrapped position word, or
  /// every free vertex pinned at the position word's limit, always does.
  std::int64_t maxOverflows = -1;
  std::string tracePath;                        ///< empty = no trace
  TraceLevel traceLevel = TraceLevel::All;
  std::int64_t traceSteps = -1;                 ///< steps to trace; -1 = all

  static constexpr int kAuto = -1000;

  DatapathConfig();
  Format& format(Reg reg) { return formats[static_cast<int>(reg)]; }
  const Format& format(Reg reg) const { return formats[static_cast<int>(reg)]; }

  /// Reads a `[fixed]` table (nullptr = defaults); rejects unknown keys and
  /// bad values with "file:line: key 'fixed.k': ...".
  static Result<DatapathConfig> fromSection(const ConfigSection* section);
  /// Checks formats against the operators' preconditions and the 62-bit rule.
  Status validate() const;
  /// The `[fixed]` table text that reproduces this configuration.
  std::string toToml() const;
  /// Sets rounding and overflow of every register.
  void setModes(Rounding rounding, Overflow overflow);
};

/// Constants of a model in scaled units with their stored words.
struct Constants {
  std::array<ConstantMultiplier, kConstCount> c;
  const ConstantMultiplier& operator[](Const k) const { return c[static_cast<int>(k)]; }
};

/// Builds the constants for a model: h/r, 1/m, A r, B, -c2 r; needs one
/// material for all edges and one mass for all vertices (the circuit's).
Result<Constants> makeConstants(const Model& model, const DatapathConfig& config);

/// Cost figures of a configuration.
struct DatapathCost {
  int registerBits = 0;       ///< sum of all register widths (vectors x3)
  int ramBitsPerVertex = 0;   ///< x, v, fext, 2 facc (x3 each)
  int ramBitsPerEdge = 0;     ///< u
  int multipliers = 0;        ///< 25 (TEM 16, MPM 9, Table 2)
  int widestMultiplierInput = 0;  ///< bits of the widest operand of any multiplier
  bool fits18x18 = false;     ///< every multiplier fits a Virtex-II MULT18X18
};
DatapathCost datapathCost(const DatapathConfig& config);

}  // namespace rheo::fixed
