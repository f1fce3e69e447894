#pragma once
/// \file
/// The paper's accuracy experiments (Figs. 8, 9, 10) and the format
/// explorer. Each writes CSV and PNG files into a directory and returns the
/// figures the `--json` summaries print. Error metrics and time windows are
/// defined in docs/fixed-point.md section 7.

#include <cstdint>
#include <string>
#include <vector>

#include "rheo/fixed/datapath.hpp"
#include "rheo/result.hpp"
#include "rheo/scenario.hpp"

namespace rheo::fixed {

/// The TOML text of the Fig. 8 scenario built into the program:
/// scenarios/fig8_single.toml, built in (builtinScenarioText("fig8_single")).
const char* fig8ScenarioText();

/// One variant of the Fig. 8 experiment.
struct Fig8Variant {
  std::string name;      ///< "plain", "optimized", "optimized_w15"
  double h = 0.0;        ///< the step constant the MPM multiplies by (rs)
  int w = 0;             ///< its fraction bits
  double errorPct = 0;   ///< primary metric, see docs
  double finalErrorPct = 0;  ///< |d - d_float| at the end / peak float displacement
  std::uint64_t overflows = 0;
};

struct Fig8Report {
  std::int64_t steps = 0;
  double windowEnd = 0;          ///< s; the window is [0, windowEnd]
  double peakDisplacement = 0;   ///< m, of the float run
  std::uint32_t vertex = 0;      ///< the loaded vertex
  std::vector<Fig8Variant> variants;
  std::string csvPath, pngPath;
};

/// Fig. 8: the hybrid engine (TEM float, MPM fixed) with plain Q7.8, with
/// the decimal point of eq. (13) and with the paper's w = 15, each against
/// the all-float reference. `base` is the scenario's [fixed] configuration.
Result<Fig8Report> runFig8(const Scenario& scenario, const DatapathConfig& base, const std::string& outDir);

/// One configuration's run against float on a 3D scenario.
struct Fig9Run {
  std::string name;
  DatapathConfig config;
  std::vector<double> errorPct;  ///< mean position error / initial width, per sample
  double errorPctAtEnd = 0;
  std::uint64_t overflows = 0;
  std::string overflowSummary;
};

struct Fig9Report {
  std::int64_t steps = 0;
  double width = 0;              ///< m, initial extent along x
  std::vector<double> times;     ///< s, sample times
  std::vector<Fig9Run> runs;     ///< [0] paper configuration, [1] best configuration
  std::string csvPath, pngPath, shapePngPath;
};

/// How plots and tables name a Fig. 9 run: "paper" is rheo's run of the
/// paper's circuit read literally, not the paper's published curve.
std::string fig9RunLabel(const std::string& name);

/// Fig. 9 and Fig. 10: all-fixed against all-float on a 3D scenario, for
/// each configuration in `configs` (name, config); writes the error over time
/// and the deformed shapes side by side.
Result<Fig9Report> runFig9(const Scenario& scenario, const std::vector<std::pair<std::string, DatapathConfig>>& configs,
                           std::int64_t steps, int threads, const std::string& outDir);

/// The best configuration the explorer found whose multipliers fit 18x18
/// (docs/fixed-point.md section 7.3 has the command that finds it).
DatapathConfig explorerBestConfig();

/// One explored configuration.
struct Candidate {
  std::string label;
  std::string group;      ///< "paper", "uniform", "state", "class", "rounding", ...
  DatapathConfig config;
  double errorPct = 0;    ///< mean position error at the end / initial width
  DatapathCost cost;
  std::uint64_t overflows = 0;
  bool pareto = false;    ///< on the (error, register bits) Pareto front
};

struct ExploreReport {
  std::int64_t steps = 0;
  std::vector<Candidate> candidates;
  int best18 = -1;        ///< index of the lowest-error candidate that fits 18x18
  std::string csvPath, pngPath;
};

struct ExploreOptions {
  std::int64_t steps = -1;  ///< -1: the scenario's
  int threads = 1;
  bool quick = false;       ///< a smaller sweep
  /// Progress lines ("12/40 uniform-18: 0.83 %") go here when set.
  void (*progress)(const std::string&) = nullptr;
};

/// Sweeps formats per signal class, state accumulator widths, constant
/// widths and rounding modes on a scenario; each against float at the end.
Result<ExploreReport> explore(const Scenario& scenario, const DatapathConfig& base, const ExploreOptions& options,
                              const std::string& outDir);

/// The --json summaries (one JSON object each, ending in a newline) of
/// `rheo paper fig8`, `rheo paper fig9` and `rheo fixed explore`; `origin` is
/// the scenario's. The experiments are described in docs/fixed-point.md section 7.
std::string fig8Json(const Fig8Report& report, const std::string& origin);
std::string fig9Json(const Fig9Report& report, const std::string& origin);
std::string exploreJson(const ExploreReport& report, const std::string& origin);

/// Fraction bits for a register of `width` bits whose values reach `peak`
/// (a raw word magnitude at `peakFrac` fraction bits), keeping `margin` bits
/// of headroom.
int fracForPeak(int width, std::int64_t peak, int peakFrac, int margin);

}  // namespace rheo::fixed
