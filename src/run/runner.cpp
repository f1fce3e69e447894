// The step loop shared by `rheo run`, `rheo live` and the experiments.
#include <sstream>

#include "rheo/input_file.hpp"
#include "rheo/runner.hpp"
#include "run/guards.hpp"

namespace rheo {

RunRecorder::RunRecorder(const Scenario& scenario, std::string directory)
    : scenario_(scenario), directory_(std::move(directory)) {}

Result<std::unique_ptr<RunRecorder>> RunRecorder::open(const Scenario& scenario, const std::string& directory) {
  if (auto s = detail::prepareOutputDirectory(directory, scenario); !s) return s.error();
  std::unique_ptr<RunRecorder> r(new RunRecorder(scenario, directory));
  if (scenario.output.vtu) r->series_.emplace(directory, scenario.name);
  r->metrics_ = std::string(kMetricsHeader) + "\n";
  return r;
}

namespace {

/// tools.csv rows of one frame: where each tool is and the force it put on
/// the object at the last step.
std::string toolRows(double t, const ToolSet& tools) {
  std::ostringstream s;
  s.precision(9);
  for (const auto& [id, tool] : tools.tools()) {
    const Vec3 p = tool.path.empty() ? tool.position : tool.path.at(t);
    const Vec3 f = tools.lastForce(id);
    s << t << ',' << id << ',' << toolKindName(tool.kind) << ',' << p.x << ',' << p.y << ','
      << p.z << ',' << f.x << ',' << f.y << ',' << f.z << '\n';
  }
  return s.str();
}

}  // namespace

Status RunRecorder::frame(const State& state, const ToolSet* tools) {
  const Model& model = scenario_.model;
  if (tools != nullptr && !tools->empty()) {
    if (tools_.empty()) tools_ = std::string(kToolsHeader) + "\n";
    tools_ += toolRows(model.timeAt(state.stepIndex), *tools);
    if (auto s = writeFileAtomic(directory_ + "/tools.csv", tools_); !s) return s;
  }
  if (series_) {
    const double t = model.timeAt(state.stepIndex);
    if (auto s = writer_ ? writer_(*series_, t, state) : series_->addFrame(t, model, state); !s) return s;
  }
  if (scenario_.output.metrics) {
    metrics_ += metricsRow(computeMetrics(model, state)) + "\n";
    if (auto s = writeFileAtomic(directory_ + "/metrics.csv", metrics_); !s) return s;
  }
  ++frames_;
  return okStatus();
}

std::int64_t frameInterval(const Scenario& scenario, std::int64_t steps) {
  if (scenario.output.every > 0) return scenario.output.every;
  return std::max<std::int64_t>(1, steps / 100);
}

std::string describe(const BlowUp& b, const Model& model) {
  std::ostringstream s;
  s << "step " << b.step << " (t = " << model.timeAt(b.step) << " s), " << (b.onEdge ? "edge " : "vertex ") << b.vertex
    << ": " << b.what;
  return s.str();
}

Status applyScenarioTools(const Scenario& scenario, Engine& engine) {
  if (scenario.tools.empty()) return okStatus();
  ToolSet* tools = engine.tools();
  if (tools == nullptr) return Error{scenario.origin + ": [[tool]]: " + toolsRefused(engine.name()).message};
  for (std::size_t i = 0; i < scenario.tools.size(); ++i) {
    if (auto s = tools->set(static_cast<int>(i), scenario.tools[i]); !s)
      return Error{scenario.origin + ": tool[" + std::to_string(i) + "]: " + s.error().message};
  }
  return okStatus();
}

Result<RunSummary> runScenario(const Scenario& scenario, const RunOptions& options) {
  auto engine =
      createEngine(options.engine, scenario.model, engineConfig(options.engine, scenario.sections, options.threads));
  if (!engine) return engine.error();
  return runScenario(scenario, options, std::move(*engine));
}

Result<RunSummary> runScenario(const Scenario& scenario, const RunOptions& options, std::unique_ptr<Engine> engine) {
  const Model& model = scenario.model;
  if (auto t = applyScenarioTools(scenario, *engine); !t) return t.error();

  RunSummary summary;
  summary.stepsRequested = options.steps.value_or(scenario.steps);
  if (summary.stepsRequested < 0) return Error{"--steps must be >= 0"};
  if (!options.dumpFinal.empty())
    if (auto s = checkOutputFile(options.dumpFinal, "--dump-final"); !s) return s.error();
  summary.divergenceBound = detail::divergenceBound(model, options.maxDisplacement);
  std::unique_ptr<RunRecorder> recorder;
  if (options.writeOutput) {
    auto r = RunRecorder::open(scenario, options.outDir);
    if (!r) return r.error();
    recorder = std::move(*r);
    if (options.writeFrame) recorder->setFrameWriter(options.writeFrame);
  }

  State state = restState(model);
  engine->setState(state);
  const ToolSet* tools = engine->tools();
  if (recorder) {
    if (auto s = recorder->frame(state, tools); !s) return s.error();
  }
  const std::int64_t every = frameInterval(scenario, summary.stepsRequested);
  // Without output, advance in chunks only for progress and the divergence
  // test; the slices inside a chunk poll Ctrl-C.
  const std::int64_t chunk = recorder ? every : std::max<std::int64_t>(every, 1000);
  detail::SlicedAdvance advance;
  double seconds = 0;
  std::int64_t done = 0;
  while (done < summary.stepsRequested) {
    const std::int64_t n = std::min(chunk, summary.stepsRequested - done);
    summary.blowUp = advance(*engine, n, options.stop, seconds);
    done = engine->stepIndex();
    if (summary.blowUp) break;
    engine->getState(state);
    if ((summary.blowUp = detail::checkDivergence(model, state, summary.divergenceBound))) break;
    if (recorder) {  // also at an interrupt: the series ends where the run stopped
      if (auto s = recorder->frame(state, tools); !s) return s.error();
    }
    if (options.progress) options.progress(done, summary.stepsRequested);
    if (options.stop && options.stop->load()) break;
  }
  summary.interrupted = options.stop && options.stop->load();
  engine->getState(state);
  summary.stepsDone = done;
  summary.seconds = seconds;
  summary.stateHash = engine->stateHash();
  summary.frames = recorder ? recorder->frameCount() : 0;
  summary.engineReport = engine->report();
  if (!summary.blowUp) {
    summary.final = computeMetrics(model, state);
    if (!options.dumpFinal.empty()) {
      if (auto s = writeFileAtomic(options.dumpFinal, finalStateCsv(state)); !s) return s.error();
    }
  }
  summary.finalState = std::move(state);
  summary.engine = std::move(engine);
  return summary;
}

}  // namespace rheo
