// The C++ side of python/bench/overhead.py: the engine driven directly, as
// the Python module drives it. Loads a scenario, creates the engine, sets the
// rest state and the scenario's tools, advances `warm` steps, then prints the
// wall time of each of `reps` advance(n) calls (one per line, seconds).
// Usage: rheo_bench_advance SCENARIO ENGINE THREADS N REPS WARM
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "rheo/engine.hpp"
#include "rheo/runner.hpp"
#include "rheo/scenario.hpp"

int main(int argc, char** argv) {
  if (argc != 7) {
    std::fprintf(stderr, "usage: %s SCENARIO ENGINE THREADS N REPS WARM\n", argv[0]);
    return 2;
  }
  auto scenario = rheo::loadScenario(argv[1]);
  if (!scenario) {
    std::fprintf(stderr, "rheo: %s\n", scenario.error().message.c_str());
    return 2;
  }
  const std::string engineName = argv[2];
  const int threads = std::atoi(argv[3]);
  const long long n = std::atoll(argv[4]), reps = std::atoll(argv[5]), warm = std::atoll(argv[6]);
  auto engine =
      rheo::createEngine(engineName, scenario->model, rheo::engineConfig(engineName, scenario->sections, threads));
  if (!engine) {
    std::fprintf(stderr, "rheo: %s\n", engine.error().message.c_str());
    return 2;
  }
  if (auto s = rheo::applyScenarioTools(*scenario, **engine); !s) return 2;
  (*engine)->setState(rheo::restState(scenario->model));
  if ((*engine)->advance(warm)) return 3;
  for (long long r = 0; r < reps; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    if ((*engine)->advance(n)) return 3;
    std::printf("%.9f\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return 0;
}
