// A forward run of a scenario fit (scenario_run.hpp).
#include "fit/scenario_run.hpp"

#include <algorithm>
#include <cmath>

#include "rheo/runner.hpp"

namespace rheo::fit {

Result<Sampled> sampleRun(const Scenario& s, const Observable& o, const std::vector<double>& t, const std::string& engine,
                          int threads) {
  auto made = createEngine(engine, s.model, engineConfig(engine, s.sections, threads));
  if (!made) return made.error();
  Engine& e = **made;
  if (auto st = applyScenarioTools(s, e); !st) return st.error();
  e.setState(restState(s.model));
  Sampled out;
  State state;
  std::int64_t cachedStep[2] = {-1, -1};  // the last two steps observed and their values
  double cached[2] = {0, 0};
  auto valueAt = [&](std::int64_t n) -> std::optional<double> {
    for (int c = 0; c < 2; ++c)
      if (cachedStep[c] == n) return cached[c];
    if (auto bad = e.advance(n - e.stepIndex())) {
      out.blowUp = bad;
      return std::nullopt;
    }
    e.getState(state);
    cachedStep[0] = cachedStep[1];
    cached[0] = cached[1];
    cachedStep[1] = n;
    cached[1] = observe(o, s.model, state);
    return cached[1];
  };
  const double h = s.model.step;
  for (double ti : t) {
    const auto n = std::min(static_cast<std::int64_t>(std::floor(ti / h)), s.steps);
    const double frac = std::clamp(ti / h - static_cast<double>(n), 0.0, 1.0);
    const auto y0 = valueAt(n);
    const auto y1 = frac > 0 ? valueAt(n + 1) : y0;
    if (!y0 || !y1) return out;
    out.y.push_back(*y0 + frac * (*y1 - *y0));
  }
  return out;
}

}  // namespace rheo::fit
