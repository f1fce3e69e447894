// Google Benchmark cases of the fixed-point engine on the paper's 9x9x9 cube
// (the built-in Fig. 9 scenario) beside the reference engine, in one run.
// The paper's FPGA steps this object in 0.138 ms (Table 3); the counter
// "x_fpga" is 0.138 ms divided by our time per step (> 1: faster).
//   build/<dir>/bench/bench_fixed --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <algorithm>
#include <vector>

#include <benchmark/benchmark.h>

#include "rheo/fixed/engine.hpp"
#include "rheo/paper/experiments.hpp"
#include "rheo/reference_engine.hpp"
#include "rheo/scenario.hpp"

namespace rheo {
namespace {

constexpr double kFpgaStep = 0.138e-3;  // s, Table 3

const Scenario& cube() {
  static const Scenario s = defaultScenario();
  return s;
}

void counters(benchmark::State& st) {
  st.counters["steps/s"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
  st.counters["x_fpga"] = benchmark::Counter(kFpgaStep, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Reference_Cube9(benchmark::State& st) {
  auto e = makeReferenceEngine(cube().model);
  for (auto _ : st) e->advance(1);
  counters(st);
}

// The fixed engine; before timing, 300 steps with this thread count must give
// the same state hash as with one thread (results are bit-exact).
void runFixed(benchmark::State& st, const fixed::DatapathConfig& c) {
  const int threads = static_cast<int>(st.range(0));
  auto e = fixed::makeFixedEngine(cube().model, c, {threads, false});
  auto one = fixed::makeFixedEngine(cube().model, c, {1, false});
  if (!e || !one) {
    st.SkipWithError("cannot create the fixed engine");
    return;
  }
  (*e)->advance(300);
  (*one)->advance(300);
  if ((*e)->stateHash() != (*one)->stateHash()) {
    st.SkipWithError("state differs from the one-thread run");
    return;
  }
  for (auto _ : st) (*e)->advance(1);
  counters(st);
}

void BM_Fixed_Cube9_Paper(benchmark::State& st) { runFixed(st, fixed::DatapathConfig{}); }
void BM_Fixed_Cube9_Best18(benchmark::State& st) { runFixed(st, fixed::explorerBestConfig()); }
void BM_Hybrid_Cube9(benchmark::State& st) {
  fixed::DatapathConfig c;
  c.tem = fixed::TemMode::Float;
  runFixed(st, c);
}

// With --benchmark_repetitions=N, "min" is the least disturbed repetition
// (other processes share the two cores of the machine this runs on).
double minimum(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

BENCHMARK(BM_Reference_Cube9)->Unit(benchmark::kMicrosecond)->UseRealTime()->ComputeStatistics("min", minimum);
BENCHMARK(BM_Fixed_Cube9_Paper)
    ->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime()->ComputeStatistics("min", minimum);
BENCHMARK(BM_Fixed_Cube9_Best18)
    ->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime()->ComputeStatistics("min", minimum);
BENCHMARK(BM_Hybrid_Cube9)
    ->ArgName("threads")->Arg(1)->Unit(benchmark::kMicrosecond)->UseRealTime()->ComputeStatistics("min", minimum);

}  // namespace
}  // namespace rheo

BENCHMARK_MAIN();
