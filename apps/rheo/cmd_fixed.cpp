// rheo fixed explore, rheo paper fig8, rheo paper fig9: the fixed-point
// experiments (docs/fixed-point.md section 7). Each writes CSV and PNG files
// under --out and, with --json, one JSON object on standard output.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "rheo/paper/experiments.hpp"
#include "rheo/scenario.hpp"

namespace rheo::cli {
namespace {

using fixed::DatapathConfig;

struct FixedArgs {
  std::string scenario;
  std::string outDir;
  std::int64_t steps = -1;
  int threads = 1;
  bool json = false;
  bool quick = false;
  std::string best;  // fig9: a [fixed] table file for the best configuration
  std::vector<std::string> sets;
};

void addCommon(CLI::App* cmd, FixedArgs& a, const std::string& defaultOut, const char* scenarioHelp) {
  a.outDir = defaultOut;
  cmd->add_option("scenario", a.scenario, scenarioHelp);
  cmd->add_option("--out", a.outDir, "output directory for CSV and PNG files")->capture_default_str();
  cmd->add_option("--set", a.sets, "override a key of the scenario's [fixed] table: fixed.key=value (TOML value)");
  cmd->add_flag("--json", a.json, "print a JSON summary on standard output");
}

// The scenario (a file, or the built-in text), with --set applied to [fixed].
Result<Scenario> loadWithSets(const FixedArgs& a, const char* builtinText, const char* builtinName) {
  Result<Scenario> s = a.scenario.empty()
                           ? (builtinText ? parseScenario(builtinText, builtinName) : Result<Scenario>(defaultScenario()))
                           : loadScenario(a.scenario);
  if (!s) return s;
  static constexpr const char* kFixedOnly[] = {"fixed"};
  for (const std::string& set : a.sets)
    if (auto st = applySet(s->sections, set, kFixedOnly, s->origin); !st) return st.error();
  return s;
}

Result<DatapathConfig> baseConfig(Scenario& s) { return DatapathConfig::fromSection(&s.section("fixed")); }

// A file with only a [fixed] table (the explorer's best_fixed.toml).
Result<DatapathConfig> configFromFile(const std::string& path) {
  auto section = loadConfigFile(path, "fixed", "fixed");
  if (!section) return section.error();
  return DatapathConfig::fromSection(&*section);
}

int fig8(const FixedArgs& a) {
  auto s = loadWithSets(a, fixed::fig8ScenarioText(), "<built-in fig8_single>");
  if (!s) return fail(s.error().message, kExitBadInput);
  auto base = baseConfig(*s);
  if (!base) return fail(base.error().message, kExitBadInput);
  auto rep = fixed::runFig8(*s, *base, a.outDir);
  if (!rep) return fail(rep.error().message, kExitBadInput);
  if (a.json) {
    std::cout << fixed::fig8Json(*rep, s->origin);
  } else {
    const auto& v = rep->variants;
    std::printf("Fig. 8 (%lld steps, t in [0, %g] s, peak float displacement %.4g m)\n",
                static_cast<long long>(rep->steps), rep->windowEnd, rep->peakDisplacement);
    for (const auto& x : v)
      std::printf("  %-14s h = %.7g (w = %2d): mean error %.4f %%, at the end %.4f %%\n", x.name.c_str(), x.h, x.w,
                  x.errorPct, x.finalErrorPct);
    std::printf("  paper: plain 12.6 %%, optimized 0.407 %%\nwrote %s and %s\n", rep->csvPath.c_str(),
                rep->pngPath.c_str());
  }
  return kExitOk;
}

int fig9(const FixedArgs& a) {
  auto s = loadWithSets(a, nullptr, nullptr);
  if (!s) return fail(s.error().message, kExitBadInput);
  auto base = baseConfig(*s);
  if (!base) return fail(base.error().message, kExitBadInput);
  DatapathConfig best = fixed::explorerBestConfig();
  if (!a.best.empty()) {
    auto b = configFromFile(a.best);
    if (!b) return fail(b.error().message, kExitBadInput);
    best = *b;
  }
  const std::int64_t steps = a.steps >= 0 ? a.steps : s->steps;
  auto rep = fixed::runFig9(*s, {{"paper", *base}, {"best", best}}, steps, a.threads, a.outDir);
  if (!rep) return fail(rep.error().message, kExitBadInput);
  if (a.json) {
    std::cout << fixed::fig9Json(*rep, s->origin);
  } else {
    std::printf("Fig. 9 (%lld steps, t = %g s, width %g m): mean position error at the end\n",
                static_cast<long long>(rep->steps), rep->times.back(), rep->width);
    for (const auto& r : rep->runs)
      std::printf("  %-32s %.4f %%  (%s)\n", fixed::fig9RunLabel(r.name).c_str(), r.errorPctAtEnd,
                  r.overflowSummary.c_str());
    std::printf("  the paper reports 4.22 %%\nwrote %s, %s and %s\n", rep->csvPath.c_str(), rep->pngPath.c_str(),
                rep->shapePngPath.c_str());
  }
  return kExitOk;
}

void printProgress(const std::string& line) { std::fprintf(stderr, "explore: %s\n", line.c_str()); }

int exploreCmd(const FixedArgs& a) {
  auto s = loadWithSets(a, nullptr, nullptr);
  if (!s) return fail(s.error().message, kExitBadInput);
  auto base = baseConfig(*s);
  if (!base) return fail(base.error().message, kExitBadInput);
  fixed::ExploreOptions o;
  o.steps = a.steps;
  o.threads = a.threads;
  o.quick = a.quick;
  o.progress = printProgress;
  auto rep = fixed::explore(*s, *base, o, a.outDir);
  if (!rep) return fail(rep.error().message, kExitBadInput);
  if (a.json) {
    std::cout << fixed::exploreJson(*rep, s->origin);
  } else {
    std::printf("%-28s %10s %6s %5s %5s %s\n", "configuration", "error %", "bits", "mult", "18x18", "pareto");
    for (const auto& c : rep->candidates)
      std::printf("%-28s %10.4f %6d %5d %5s %s\n", c.label.c_str(), c.errorPct, c.cost.registerBits,
                  c.cost.widestMultiplierInput, c.cost.fits18x18 ? "yes" : "no", c.pareto ? "*" : "");
    if (rep->best18 >= 0) {
      const auto& b = rep->candidates[static_cast<std::size_t>(rep->best18)];
      std::printf("best with 18x18 multipliers: %s, %.4f %% (%s 1 %%); written to %s/best_fixed.toml\n",
                  b.label.c_str(), b.errorPct, b.errorPct <= 1.0 ? "meets" : "misses", a.outDir.c_str());
    }
    std::printf("wrote %s and %s\n", rep->csvPath.c_str(), rep->pngPath.c_str());
  }
  return kExitOk;
}

}  // namespace

void addFixedCommands(Context& ctx) {
  CLI::App& fixedCmd = addGroup(ctx.app, "fixed", "the fixed-point circuit model: format explorer");
  {
    auto [cmd, a] = addCommand(ctx, fixedCmd, "explore", "sweep fixed-point formats against float; Pareto front", exploreCmd);
    addCommon(cmd, *a, "out/explore", "scenario file; none = built-in 9x9x9 cube of Fig. 9");
    cmd->add_option("--steps", a->steps, "steps per run (default: the scenario's)");
    cmd->add_option("--threads", a->threads, "threads per fixed-point run");
    cmd->add_flag("--quick", a->quick, "a smaller sweep");
  }
  {
    auto [cmd, a] = addCommand(ctx, ctx.paper, "fig8", "Fig. 8: single element, hybrid engine, plain vs optimized point", fig8);
    addCommon(cmd, *a, "out/fig8", "scenario file; none = built-in copy of scenarios/fig8_single.toml");
  }
  auto [cmd, a] = addCommand(ctx, ctx.paper, "fig9", "Figs. 9 and 10: cube, all-fixed against all-float", fig9);
  addCommon(cmd, *a, "out/fig9", "scenario file; none = built-in 9x9x9 cube");
  cmd->add_option("--steps", a->steps, "steps (default: the scenario's, t = 0..30 s)");
  cmd->add_option("--threads", a->threads, "threads per fixed-point run");
  cmd->add_option("--best", a->best, "a [fixed] table file for the 'best' run (default: the explorer's result)");
}

}  // namespace rheo::cli
