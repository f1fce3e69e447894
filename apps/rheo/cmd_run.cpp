// rheo run [SCENARIO]: step a scenario with an engine and write its outputs.
#include <cstdio>
#include <optional>
#include <tuple>

#include "cli_common.hpp"
#include "commands.hpp"
#include "run_checkpoint.hpp"
#ifdef RHEO_HAVE_RTL
#include "rtl_compare.hpp"
#endif

namespace rheo::cli {
namespace {

int runCommand(RunArgs args, CheckpointArgs ck, const CLI::App& cmd) {
  if (auto s = checkCheckpointOptions(cmd, ck); !s) return fail(s.error().message, kExitBadInput);
  std::optional<Checkpoint> resume;
  const std::string resumePath = ck.resume;
  if (!resumePath.empty()) {
    auto c = readCheckpoint(resumePath);
    if (!c) return fail(c.error().message, kExitBadInput);
    auto stored = argumentsOf(*c, resumePath);
    if (!stored) return fail(stored.error().message, kExitBadInput);
    std::tie(args, ck) = std::move(*stored);
    resume = std::move(*c);
  }
  auto scenario = prepareScenario(args);
  if (!scenario) return fail(scenario.error().message, kExitBadInput);
  RunOptions options = runOptions(args);
  options.checkpoint = ck.path;
  options.checkpointEvery = ck.every;
  options.checkpointRun = storedArguments(args, ck);
  if (resume) {
    options.resume = &*resume;
    std::printf("resuming %s at step %lld of %lld from %s\n", scenario->name.c_str(),
                static_cast<long long>(resume->step), static_cast<long long>(resume->stepsRequested),
                resumePath.c_str());
  }
  ProgressBar bar("run " + scenario->name);
  options.progress = [&bar](std::int64_t done, std::int64_t total) { bar.update(done, total); };
  installInterruptHandler();
  auto summary = runScenario(*scenario, options);
  bar.finish();
  if (!summary) return fail(summary.error().message, kExitBadInput);
  const Model& model = scenario->model;
  if (summary->blowUp) return fail("run blew up at " + describe(*summary->blowUp, model), kExitBlowUp);
  const double rate = summary->seconds > 0 ? static_cast<double>(summary->stepsDone) / summary->seconds : 0;
  std::printf("%s: %lld steps of %s (%zu masses, %zu edges) with engine %s in %.3f s (%.0f steps/s, %.3g us/step)\n",
              scenario->name.c_str(), static_cast<long long>(summary->stepsDone), scenario->origin.c_str(),
              model.vertexCount(), model.edgeCount(), args.engine.c_str(), summary->seconds, rate,
              summary->stepsDone ? 1e6 * summary->seconds / static_cast<double>(summary->stepsDone) : 0.0);
  const FrameMetrics& m = summary->final;
  std::printf("t = %.6g s: mean displacement %.6g m, max %.6g m, kinetic energy %.6g J, max edge strain %.6g\n", m.time,
              m.meanDisplacement, m.maxDisplacement, m.kineticEnergy, m.maxEdgeStrain);
  std::printf("state hash %016llx\n", static_cast<unsigned long long>(summary->stateHash));
  for (const std::string& line : summary->engineReport) std::printf("%s\n", line.c_str());
#ifdef RHEO_HAVE_RTL
  for (const std::string& line : rtlPlannerLines(*summary->engine, model)) std::printf("%s\n", line.c_str());
#endif
  if (!args.noOutput)
    std::printf("wrote %zu frames to %s/%s.pvd and %s/metrics.csv\n", summary->frames, args.outDir.c_str(),
                scenario->name.c_str(), args.outDir.c_str());
  if (!args.dumpFinal.empty()) std::printf("wrote final state to %s\n", args.dumpFinal.c_str());
  if (summary->interrupted) {
    std::printf("interrupted after %lld of %lld steps; the series is complete up to the last frame\n",
                static_cast<long long>(summary->stepsDone), static_cast<long long>(summary->stepsRequested));
    if (!ck.path.empty()) std::printf("checkpoint at step %lld: continue with rheo run --resume %s\n",
                                      static_cast<long long>(summary->stepsDone), ck.path.c_str());
    return 130;
  }
  return kExitOk;
}

}  // namespace

void addRunCommand(Context& ctx) {
  auto* cmd = ctx.app.add_subcommand("run", "run a scenario and write a ParaView series and metrics");
  auto args = std::make_shared<RunArgs>();
  auto ck = std::make_shared<CheckpointArgs>();
  addRunOptions(cmd, *args);
  addCheckpointOptions(cmd, *ck);
  cmd->callback([&ctx, args, ck, cmd] { ctx.exitCode = runCommand(*args, *ck, *cmd); });
}

}  // namespace rheo::cli
