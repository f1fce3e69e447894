// The C++ side of python/bench/overhead.py: an engine driven directly by the
// library calls the Python module makes, loaded with ctypes into the same
// interpreter so that both sides run side by side, call for call.
#include <memory>

#include "rheo/engine.hpp"
#include "rheo/runner.hpp"
#include "rheo/scenario.hpp"

namespace {

struct Direct {
  rheo::Scenario scenario;
  std::unique_ptr<rheo::Engine> engine;
};

}  // namespace

extern "C" {

/// A rest-state engine on a scenario file, or nullptr when refused.
__attribute__((visibility("default"))) void* rheo_direct_open(const char* path, const char* engine, int threads) {
  auto s = rheo::loadScenario(path);
  if (!s) return nullptr;
  auto d = std::make_unique<Direct>(Direct{std::move(*s), nullptr});
  auto e = rheo::createEngine(engine, d->scenario.model, rheo::engineConfig(engine, d->scenario.sections, threads));
  if (!e || !rheo::applyScenarioTools(d->scenario, **e)) return nullptr;
  d->engine = std::move(*e);
  d->engine->setState(rheo::restState(d->scenario.model));
  return d.release();
}

/// engine->advance(steps): 0, or 1 when it blew up.
__attribute__((visibility("default"))) int rheo_direct_advance(void* direct, long long steps) {
  return static_cast<Direct*>(direct)->engine->advance(steps) ? 1 : 0;
}

__attribute__((visibility("default"))) void rheo_direct_close(void* direct) { delete static_cast<Direct*>(direct); }
}
