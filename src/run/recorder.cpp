// The outputs of a run (RunRecorder): frames queued by the stepping thread,
// encoded and written by the recorder's own thread in order, so a frame's
// .vtu is renamed into place before the .pvd lists it and before its
// metrics row is appended.
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <thread>

#include "rheo/runner.hpp"
#include "run/guards.hpp"

namespace rheo {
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

/// The writer thread and the files it owns.
struct RunRecorder::Writer {
  struct Job {
    State state;
    std::string toolRows;  // empty: no tool acts
    bool framed = false;   // the frame writer hook wrote and listed the ParaView frame
  };

  explicit Writer(const Model& m) : model(m) {}
  ~Writer() {
    {
      std::lock_guard lock(mutex);
      stop = true;
    }
    wake.notify_all();
    if (thread.joinable()) thread.join();
  }

  void start() {
    thread = std::thread([this] { loop(); });
  }

  void loop() {
    std::unique_lock lock(mutex);
    for (;;) {
      wake.wait(lock, [this] { return stop || !queue.empty(); });
      if (queue.empty()) return;
      Job job = std::move(queue.front());
      queue.pop_front();
      busy = true;
      lock.unlock();
      Status s = write(job);
      lock.lock();
      spare.push_back(std::move(job.state));
      busy = false;
      if (!s && error.ok()) error = s;
      done.notify_all();
    }
  }

  Status write(const Job& job) {
    const double t = model.timeAt(job.state.stepIndex);
    if (!job.toolRows.empty()) {
      if (!tools.isOpen()) {
        auto f = AppendFile::start(toolsPath, std::string(kToolsHeader) + "\n", toolsKeep);
        if (!f) return f.error();
        tools = std::move(*f);
      }
      if (auto s = tools.append(job.toolRows); !s) return s;
    }
    if (series && !job.framed) {
      encoder->encode(job.state, vtu);
      if (auto s = series->writeFrame(vtu); !s) return s;
      if (auto s = series->indexFrame(t); !s) return s;
    }
    if (metrics.isOpen()) return metrics.append(metricsRow(computeMetrics(model, job.state)) + "\n");
    return okStatus();
  }

  const Model& model;
  std::optional<PvdSeries> series;
  std::optional<VtuEncoder> encoder;  // with the series
  std::string vtu;                     // the frame's bytes, a buffer kept between frames
  AppendFile metrics;
  AppendFile tools;  // opened at the first frame with tools
  std::string toolsPath;
  std::optional<std::uint64_t> toolsKeep;
  std::mutex mutex;
  std::condition_variable wake, done;
  std::deque<Job> queue;
  /// States of written jobs, reused by frame(): copying into a vector's
  /// existing capacity costs no allocation and no page faults.
  std::vector<State> spare;
  bool busy = false;
  bool stop = false;
  Status error = okStatus();
  std::thread thread;
};

RunRecorder::RunRecorder(const Scenario& scenario, std::string directory)
    : scenario_(scenario), directory_(std::move(directory)), writer_(std::make_unique<Writer>(scenario.model)) {}

RunRecorder::~RunRecorder() = default;

Result<std::unique_ptr<RunRecorder>> RunRecorder::open(const Scenario& scenario, const std::string& directory,
                                                       const OutputMark* resume) {
  if (auto s = detail::prepareOutputDirectory(directory, scenario); !s) return s.error();
  std::unique_ptr<RunRecorder> r(new RunRecorder(scenario, directory));
  Writer& w = *r->writer_;
  // The index and metrics.csv are cut back together (to nothing for a fresh
  // run, to the checkpoint's frames for a resumed one). They cannot change in
  // one step, so the index is set aside first and rewritten after the cut:
  // a kill at any point leaves a valid series or none, in a folder that is
  // still this scenario's.
  if (scenario.output.vtu) {
    std::optional<PvdSeries::Mark> mark;
    if (resume) mark = PvdSeries::Mark{static_cast<std::size_t>(resume->frames), resume->pvdBytes};
    w.series.emplace(directory, scenario.name, mark);
    w.encoder.emplace(scenario.model, scenario.output.frames);
    if (auto s = w.series->setAside(); !s) return s.error();
  }
  if (scenario.output.metrics) {
    auto f = AppendFile::start(directory + "/metrics.csv", std::string(kMetricsHeader) + "\n",
                               resume ? std::optional(resume->metricsBytes) : std::nullopt);
    if (!f) return f.error();
    w.metrics = std::move(*f);
  }
  if (w.series) {
    if (auto s = w.series->open(); !s) return s.error();
  }
  w.toolsPath = directory + "/tools.csv";
  if (resume && resume->toolsBytes > 0) w.toolsKeep = resume->toolsBytes;
  if (resume) r->frames_ = static_cast<std::size_t>(resume->frames);
  w.start();
  return r;
}

Status RunRecorder::frame(const State& state, const ToolSet* tools) {
  Writer::Job job;
  {
    std::lock_guard lock(writer_->mutex);
    if (!writer_->spare.empty()) {
      job.state = std::move(writer_->spare.back());
      writer_->spare.pop_back();
    }
  }
  job.state = state;
  if (tools != nullptr && !tools->empty()) job.toolRows = toolRows(scenario_.model.timeAt(state.stepIndex), *tools);
  if (frameWriter_ && writer_->series) {  // on this thread, after the frames before it are written
    if (auto s = flush(); !s) return s;
    if (auto s = frameWriter_(*writer_->series, scenario_.model.timeAt(state.stepIndex), state); !s) return s;
    job.framed = true;
  }
  std::unique_lock lock(writer_->mutex);
  writer_->done.wait(lock, [this] { return writer_->queue.size() < kQueued || !writer_->error.ok(); });
  if (!writer_->error.ok()) return writer_->error;
  writer_->queue.push_back(std::move(job));
  ++frames_;
  lock.unlock();
  writer_->wake.notify_one();
  return okStatus();
}

Status RunRecorder::flush() {
  std::unique_lock lock(writer_->mutex);
  writer_->done.wait(lock, [this] { return (writer_->queue.empty() && !writer_->busy) || !writer_->error.ok(); });
  return writer_->error;
}

Status RunRecorder::finish() {
  if (auto s = flush(); !s) return s;
  return writer_->series ? writer_->series->finish() : okStatus();
}

OutputMark RunRecorder::mark() const {
  const Writer& w = *writer_;
  return OutputMark{frames_, w.series ? w.series->mark().indexBytes : 0, w.metrics.size(), w.tools.size()};
}

}  // namespace rheo
