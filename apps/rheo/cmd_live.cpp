// rheo live SCENARIO --rate HZ --duration S: steps a scenario paced to the
// wall clock, one step per tick, and reports how well it kept the pace.
//
// Tick k is released at r_k = t0 + k / rate and due at d_k = r_k + 1 / rate.
// Its step starts at s_k >= r_k (the loop waits: sleeps while more than
// --spin-us remain, then spins; sleeping also keeps a SCHED_FIFO loop under
// the kernel's real-time throttling budget) and finishes at f_k. Compute time is
// f_k - s_k, lateness f_k - d_k (negative: finished early); a missed deadline
// is f_k > d_k. A late step does not move the schedule: the next one starts
// at once, so lateness shows how far the loop fell behind. The scenario's
// load schedule runs as in `rheo run` (the engine applies it by step), and
// the same outputs are written, by a writer thread so disk I/O stays off the
// step loop; a frame tick only copies the state.
#include <sys/mman.h>
#include <sys/prctl.h>

#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <mutex>
#include <thread>

#include "cli_common.hpp"
#include "commands.hpp"

namespace rheo::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct LiveArgs {
  RunArgs run;
  double rate = 1000.0;      ///< ticks per second
  double duration = -1.0;    ///< s of wall time; < 0: the scenario's duration
  bool requireNoMiss = false;
  bool fifo = false;         ///< try SCHED_FIFO and mlockall
  double spinUs = 30.0;      ///< spin (do not sleep) this close to a release, us
};

/// Writes frames on its own thread, in order.
class FrameWriter {
 public:
  explicit FrameWriter(RunRecorder* recorder) : recorder_(recorder) {
    if (recorder_) thread_ = std::thread([this] { loop(); });
  }
  ~FrameWriter() { finish(); }
  void push(State state) {
    if (!recorder_) return;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      queue_.push_back(std::move(state));
    }
    wake_.notify_one();
  }
  /// Waits for every frame; the first error, if any.
  Status finish() {
    if (thread_.joinable()) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        done_ = true;
      }
      wake_.notify_one();
      thread_.join();
    }
    return status_;
  }

 private:
  void loop() {
    for (;;) {
      State s;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [&] { return done_ || !queue_.empty(); });
        if (queue_.empty()) return;
        s = std::move(queue_.front());
        queue_.pop_front();
      }
      if (status_.ok()) status_ = recorder_->frame(s);
    }
  }
  RunRecorder* recorder_;
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<State> queue_;
  bool done_ = false;
  Status status_ = okStatus();
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size()))) - 1;
  return v[std::min(i, v.size() - 1)];
}

std::string tryRealtime() {
  sched_param param{};
  param.sched_priority = sched_get_priority_min(SCHED_FIFO) + 1;
  const bool fifo = sched_setscheduler(0, SCHED_FIFO, &param) == 0;
  const bool locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
  return std::string("SCHED_FIFO ") + (fifo ? "on" : "refused") + ", mlockall " + (locked ? "on" : "refused");
}

int liveCommand(const LiveArgs& args) {
  if (!(args.rate > 0) || !std::isfinite(args.rate)) return fail("--rate must be > 0", kExitBadInput);
  if (!(args.spinUs >= 0)) return fail("--spin-us must be >= 0", kExitBadInput);
  auto scenario = prepareScenario(args.run);
  if (!scenario) return fail(scenario.error().message, kExitBadInput);
  const Model& model = scenario->model;
  const double duration = args.duration >= 0 ? args.duration : model.timeAt(scenario->steps);
  const std::int64_t steps =
      args.run.steps >= 0 ? args.run.steps : static_cast<std::int64_t>(std::llround(duration * args.rate));
  if (steps < 1) return fail("--duration and --rate give no step", kExitBadInput);

  auto engine = createEngine(args.run.engine, model, engineConfig(args.run.engine, scenario->sections, args.run.threads));
  if (!engine) return fail(engine.error().message, kExitBadInput);
  if (auto t = applyScenarioTools(*scenario, **engine); !t) return fail(t.error().message, kExitBadInput);
  std::unique_ptr<RunRecorder> recorder;
  if (!args.run.noOutput) {
    auto r = RunRecorder::open(*scenario, args.run.outDir);
    if (!r) return fail(r.error().message, kExitBadInput);
    recorder = std::move(*r);
  }
  prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);  // wake-ups to the microsecond
  const std::string realtime = args.fifo ? tryRealtime() : "normal scheduling";

  State state = restState(model);
  (*engine)->setState(state);
  FrameWriter writer(recorder.get());
  writer.push(state);
  const std::int64_t every = frameInterval(*scenario, steps);
  std::vector<double> compute(static_cast<std::size_t>(steps)), lateness(static_cast<std::size_t>(steps));
  std::int64_t missed = 0, done = 0;
  std::optional<BlowUp> blowUp;
  installInterruptHandler();
  const auto period = std::chrono::duration<double>(1.0 / args.rate);
  const auto spinWindow = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(args.spinUs * 1e-6));
  const Clock::time_point t0 = Clock::now() + std::chrono::milliseconds(2);
  for (std::int64_t k = 0; k < steps && !gInterrupted.load(std::memory_order_relaxed); ++k) {
    const auto release = t0 + std::chrono::duration_cast<Clock::duration>(period * static_cast<double>(k));
    const auto due = t0 + std::chrono::duration_cast<Clock::duration>(period * static_cast<double>(k + 1));
    if (release - Clock::now() > spinWindow) std::this_thread::sleep_until(release - spinWindow);
    while (Clock::now() < release) {
    }
    const auto start = Clock::now();
    blowUp = (*engine)->advance(1);
    const auto finish = Clock::now();
    compute[static_cast<std::size_t>(k)] = std::chrono::duration<double>(finish - start).count();
    lateness[static_cast<std::size_t>(k)] = std::chrono::duration<double>(finish - due).count();
    if (finish > due) ++missed;
    done = k + 1;
    if (blowUp) break;
    if (recorder && (done % every == 0 || done == steps)) {
      (*engine)->getState(state);
      writer.push(state);
    }
  }
  const auto wall = std::chrono::duration<double>(Clock::now() - t0).count();
  if (auto st = writer.finish(); !st) return fail(st.error().message, kExitBadInput);
  compute.resize(static_cast<std::size_t>(done));
  lateness.resize(static_cast<std::size_t>(done));

  const double maxCompute = *std::max_element(compute.begin(), compute.end());
  std::printf("%s: live at %.6g Hz for %lld steps (%.6g s simulated, %.6g s wall) with engine %s, %d thread(s); %s\n",
              scenario->name.c_str(), args.rate, static_cast<long long>(done), model.timeAt(done), wall,
              args.run.engine.c_str(), args.run.threads, realtime.c_str());
  for (const std::string& line : (*engine)->report()) std::printf("%s\n", line.c_str());
  auto row = [](const char* what, const std::vector<double>& v) {
    std::printf("%-14s p50 %9.2f  p99 %9.2f  p99.9 %9.2f  max %9.2f  us\n", what, 1e6 * percentile(v, 0.5),
                1e6 * percentile(v, 0.99), 1e6 * percentile(v, 0.999), 1e6 * *std::max_element(v.begin(), v.end()));
  };
  row("compute", compute);
  row("lateness", lateness);
  std::printf("missed deadlines: %lld of %lld (period %.2f us)\n", static_cast<long long>(missed),
              static_cast<long long>(done), 1e6 / args.rate);
  std::printf("largest rate sustained: %.0f Hz (1 / longest step); %.0f Hz at p99.9 compute; free-running mean %.0f Hz\n",
              1.0 / maxCompute, 1.0 / percentile(compute, 0.999),
              static_cast<double>(done) / std::max(1e-12, [&] {
                double s = 0;
                for (double c : compute) s += c;
                return s;
              }()));
  if (blowUp) return fail("run blew up at " + describe(*blowUp, model), kExitBlowUp);
  (*engine)->getState(state);
  if (!args.run.dumpFinal.empty()) {
    if (auto st = writeFileAtomic(args.run.dumpFinal, finalStateCsv(state)); !st)
      return fail(st.error().message, kExitBadInput);
    std::printf("wrote final state to %s\n", args.run.dumpFinal.c_str());
  }
  std::printf("state hash %016llx\n", static_cast<unsigned long long>((*engine)->stateHash()));
  if (recorder)
    std::printf("wrote %zu frames to %s/%s.pvd and %s/metrics.csv\n", recorder->frameCount(), args.run.outDir.c_str(),
                scenario->name.c_str(), args.run.outDir.c_str());
  if (gInterrupted.load()) return 130;
  if (args.requireNoMiss && missed > 0)
    return fail(std::to_string(missed) + " missed deadline(s) with --require-no-miss", kExitFailure);
  return kExitOk;
}

}  // namespace

void addLiveCommands(Context& ctx) {
  auto* cmd = ctx.app.add_subcommand("live", "step a scenario in real time at a fixed rate and report deadline misses");
  auto args = std::make_shared<LiveArgs>();
  addRunOptions(cmd, args->run);
  cmd->add_option("--rate", args->rate, "steps per second of wall time")->capture_default_str();
  cmd->add_option("--duration", args->duration, "seconds of wall time (default: the scenario's duration)");
  cmd->add_flag("--require-no-miss", args->requireNoMiss, "exit 1 when any deadline was missed");
  cmd->add_flag("--fifo", args->fifo, "try SCHED_FIFO priority and mlockall (needs the right to)");
  cmd->add_option("--spin-us", args->spinUs, "spin instead of sleeping this close to a tick, us")->capture_default_str();
  cmd->callback([&ctx, args] { ctx.exitCode = liveCommand(*args); });
}

}  // namespace rheo::cli
