#pragma once
// Pieces shared by the rheo subcommands: scenario loading with --set
// overrides and the stability check, one-line errors, the progress bar.

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "rheo/runner.hpp"
#include "rheo/scenario.hpp"

namespace rheo::cli {

/// Options shared by `run`, `live` and similar commands.
struct RunArgs {
  std::string scenario;            ///< path; empty = built-in default
  std::string engine = "reference";
  std::int64_t steps = -1;         ///< -1 = from the scenario
  std::string outDir = "out";
  bool noOutput = false;
  int threads = 1;
  std::string dumpFinal;
  std::vector<std::string> sets;   ///< --set section.key=value
  bool force = false;              ///< run even above the stability estimate
};

/// Adds the scenario options to a subcommand: the scenario, --engine,
/// --threads, --set, --force.
void addScenarioOptions(CLI::App* cmd, RunArgs& args);

/// Adds the scenario options and the run options (--steps, --out,
/// --no-output, --dump-final) to a subcommand.
void addRunOptions(CLI::App* cmd, RunArgs& args);

/// Loads the scenario (or the default), applies --set overrides and checks the
/// step against the stability estimate (an error unless --force, then a warning
/// on standard error). Errors are bad input.
Result<Scenario> prepareScenario(const RunArgs& args);

/// RunOptions from the shared arguments.
RunOptions runOptions(const RunArgs& args);

/// Vertex counts from "9x9x9" or "16x16"; the error names the option `what`.
Result<std::vector<int>> parseCounts(const std::string& text, const std::string& what);

/// Prints "rheo: <message>" on standard error and returns `code`.
int fail(const std::string& message, int code);

/// Set by SIGINT (Ctrl-C); installed by installInterruptHandler().
extern std::atomic<bool> gInterrupted;
void installInterruptHandler();

/// A progress bar with rate and ETA on standard error, only when it is a terminal.
class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  void update(std::int64_t done, std::int64_t total);
  void finish();

 private:
  std::string label_;
  bool enabled_;
  double start_;
  double lastDraw_ = -1;
};

}  // namespace rheo::cli
