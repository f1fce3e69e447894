// rheo.Simulation's engine handling (simulation.hpp).
#include "simulation.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include <pybind11/pybind11.h>

#include "errors.hpp"
#include "rheo/runner.hpp"
#include "rheo/stability.hpp"

namespace rheo::python {
namespace {

constexpr double kChunkMin = 0.05;  // s: grow a chunk faster than this
constexpr double kChunkMax = 0.25;  // s: shrink one slower than this

void warn(const std::string& message) {
  if (PyErr_WarnEx(PyExc_RuntimeWarning, message.c_str(), 1) != 0) throw py::error_already_set();
}

}  // namespace

Simulation::Simulation(const Scenario& scenario, const std::string& engine, int threads, bool force)
    : scenario_(std::make_unique<const Scenario>(scenario)), engineName_(engine) {
  const Scenario& s = *scenario_;
  check(validateModel(s.model, s.origin));
  if (const auto above = stepAboveEstimate(s.model, s.origin)) {
    if (!force) throw BadInput(*above + "; reduce the scenario's time_step or pass force=True");
    warn(*above);
  }
  engine_ = take(createEngine(engine, s.model, engineConfig(engine, s.sections, threads)));
  check(applyScenarioTools(s, *engine_));
  engine_->setState(restState(s.model));
  // About a million edge and vertex updates per first chunk; advance() adapts it.
  chunk_ =
      std::max<std::int64_t>(1, 1000000 / static_cast<std::int64_t>(s.model.edgeCount() + s.model.vertexCount() + 1));
}

Engine& Simulation::engine() {
  if (busy_) throw std::runtime_error("the simulation is advancing in another thread");
  return *engine_;
}

const Engine& Simulation::engine() const {
  if (busy_) throw std::runtime_error("the simulation is advancing in another thread");
  return *engine_;
}

ToolSet& Simulation::tools() {
  ToolSet* t = engine().tools();
  if (t == nullptr) throw BadInput(toolsRefused(engine_->name()).message);
  return *t;
}

void Simulation::setExternalForces(std::vector<Vec3> forces) {
  Tool tool;
  tool.kind = ToolKind::Force;
  for (std::size_t i = 0; i < forces.size(); ++i)
    if (!(forces[i] == Vec3{})) tool.forces.push_back(VertexForce{static_cast<std::uint32_t>(i), forces[i]});
  ToolSet& set = tools();
  if (tool.forces.empty()) {
    set.remove(kExternalForcesTool);
    externalForces_.clear();
    return;
  }
  if (auto s = set.set(kExternalForcesTool, tool); !s) throw BadInput("external_forces: " + s.error().message);
  externalForces_ = std::move(forces);
}

void Simulation::advance(std::int64_t steps) {
  if (steps < 0) throw BadInput("advance: steps must be >= 0, got " + std::to_string(steps));
  Engine& e = engine();
  busy_ = true;
  struct Idle {
    bool& busy;
    ~Idle() { busy = false; }
  } idle{busy_};
  std::int64_t done = 0;
  while (done < steps) {
    const std::int64_t n = std::min(chunk_, steps - done);
    std::optional<BlowUp> bad;
    double seconds = 0;
    {
      py::gil_scoped_release release;
      const auto t0 = std::chrono::steady_clock::now();
      bad = e.advance(n);
      seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    if (bad) throw BlewUp(*bad, model());
    done += n;
    if (n == chunk_ && seconds < kChunkMin) chunk_ = std::min<std::int64_t>(2 * chunk_, std::int64_t{1} << 40);
    if (seconds > kChunkMax) chunk_ = std::max<std::int64_t>(1, chunk_ / 2);
    if (done < steps && PyErr_CheckSignals() != 0) throw py::error_already_set();
  }
}

}  // namespace rheo::python
