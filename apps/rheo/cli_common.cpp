#include "cli_common.hpp"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <sstream>

#include "rheo/stability.hpp"

namespace rheo::cli {

std::atomic<bool> gInterrupted{false};

namespace {
double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
extern "C" void onInterrupt(int) { gInterrupted.store(true); }
}  // namespace

void installInterruptHandler() { std::signal(SIGINT, onInterrupt); }

Result<std::vector<int>> parseCounts(const std::string& text, const std::string& what) {
  std::vector<int> counts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, 'x')) {
    try {
      std::size_t used = 0;
      counts.push_back(std::stoi(part, &used));
      if (used != part.size()) throw std::invalid_argument(part);
    } catch (const std::exception&) {
      return Error{what + " " + text + ": expected counts like 9x9x9 or 16x16"};
    }
  }
  if (counts.empty()) return Error{what + ": expected counts like 9x9x9 or 16x16"};
  return counts;
}

int fail(const std::string& message, int code) {
  std::fprintf(stderr, "rheo: %s\n", message.c_str());
  return code;
}

void addScenarioOptions(CLI::App* cmd, RunArgs& a) {
  cmd->add_option("scenario", a.scenario, "scenario file (TOML); none = built-in 9x9x9 cube of the paper's Fig. 9");
  cmd->add_option("--engine", a.engine, "engine name (see `rheo engines`)")->capture_default_str();
  cmd->add_option("--threads", a.threads, "threads, for engines that use them");
  cmd->add_option("--set", a.sets, "override a tool-section key: section.key=value (TOML value)");
  cmd->add_flag("--force", a.force, "run even when the step exceeds the stability estimate");
}

void addRunOptions(CLI::App* cmd, RunArgs& a) {
  addScenarioOptions(cmd, a);
  cmd->add_option("--steps", a.steps, "number of steps (overrides the scenario)");
  cmd->add_option("--out", a.outDir, "output directory");
  cmd->add_flag("--no-output", a.noOutput, "write nothing (for timing)");
  cmd->add_option("--dump-final", a.dumpFinal, "write the final state as CSV (id,x,y,z,vx,vy,vz)");
}

Result<Scenario> prepareScenario(const RunArgs& args) {
  Result<Scenario> loaded = args.scenario.empty() ? Result<Scenario>(defaultScenario()) : loadScenario(args.scenario);
  if (!loaded) return loaded.error();
  Scenario& s = *loaded;
  for (const std::string& set : args.sets)
    if (auto st = applySet(s.sections, set, kToolSections, s.origin); !st) return st.error();
  if (args.steps < -1) return Error{"--steps must be >= 0"};
  if (const auto above = stepAboveEstimate(s.model, s.origin)) {
    if (!args.force) return Error{*above + "; reduce [time].step or pass --force"};
    std::fprintf(stderr, "rheo: warning: %s\n", above->c_str());
  }
  return loaded;
}

RunOptions runOptions(const RunArgs& a) {
  RunOptions o;
  o.engine = a.engine;
  if (a.steps >= 0) o.steps = a.steps;
  o.outDir = a.outDir;
  o.writeOutput = !a.noOutput;
  o.threads = a.threads;
  o.dumpFinal = a.dumpFinal;
  o.stop = &gInterrupted;
  return o;
}

ProgressBar::ProgressBar(std::string label) : label_(std::move(label)), enabled_(isatty(2) != 0), start_(now()) {}

void ProgressBar::update(std::int64_t done, std::int64_t total) {
  if (!enabled_ || total <= 0) return;
  const double t = now();
  if (done < total && t - lastDraw_ < 0.1) return;
  lastDraw_ = t;
  const double frac = static_cast<double>(done) / static_cast<double>(total);
  const double rate = static_cast<double>(done) / std::max(t - start_, 1e-9);
  const double eta = rate > 0 ? static_cast<double>(total - done) / rate : 0;
  constexpr int kWidth = 30;
  const int fill = static_cast<int>(frac * kWidth);
  std::fprintf(stderr, "\r%s [%.*s%*s] %5.1f%%  %.0f steps/s  ETA %.1f s ", label_.c_str(), fill,
               "##############################", kWidth - fill, "", 100 * frac, rate, eta);
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (enabled_) std::fprintf(stderr, "\n");
}

}  // namespace rheo::cli
