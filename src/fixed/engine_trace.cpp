// The fixed engine's trace files (docs/trace-format.md): header, the state
// words of each traced step, the RAM words or every register.
#include <cstring>

#include <fmt/format.h>

#include "fixed/engine_impl.hpp"

namespace rheo::fixed::detail {
namespace {

constexpr Reg kTemRegs[23] = {Reg::Xrel, Reg::Xrel, Reg::Xrel, Reg::Vrel, Reg::Vrel, Reg::Vrel, Reg::Lensq, Reg::Len,
                              Reg::Linv, Reg::E,    Reg::E,    Reg::E,    Reg::Dl,   Reg::Uq,   Reg::Au,   Reg::Bdl,
                              Reg::Dlv,  Reg::Slip, Reg::F,    Reg::Fe,   Reg::Fe,   Reg::Fe,   Reg::Du};
constexpr Reg kMpmRegs[15] = {Reg::Fsum, Reg::Fsum, Reg::Fsum, Reg::Acc, Reg::Acc, Reg::Acc, Reg::Dv, Reg::Dv,
                              Reg::Dv,   Reg::Vq,   Reg::Vq,   Reg::Vq,  Reg::Dx,  Reg::Dx,  Reg::Dx};

}  // namespace

Status FixedEngineImpl::openTrace() {
  if (config_.tracePath.empty()) return okStatus();
  auto t = detail::TraceWriter::open(config_.tracePath, config_, traceHeader());
  if (!t) return t.error();
  trace_ = std::move(*t);
  temRec_.resize(model_.edgeCount());
  mpmRec_.resize(model_.vertexCount());
  return okStatus();
}

FixedEngineImpl::~FixedEngineImpl() {
  if (trace_) {
    trace_->line(fmt::format("end {}", n_));
    traceState();
  }
}

std::vector<std::string> FixedEngineImpl::traceHeader() const {
  std::vector<std::string> h;
  h.push_back("rheo-fixed-trace 1");
  h.push_back(fmt::format("engine {}", name_));
  h.push_back(fmt::format("level {}", config_.traceLevel == TraceLevel::State ? "state"
                                      : config_.traceLevel == TraceLevel::Ram ? "ram" : "all"));
  h.push_back(fmt::format("model vertices {} edges {} r {} step {}", model_.vertexCount(), model_.edgeCount(),
                          config_.r, model_.step));
  for (int i = 0; i < kRegCount; ++i) {
    const Format& f = config_.formats[i];
    h.push_back(fmt::format("format {} {} {} {} {}", regName(static_cast<Reg>(i)), f.width, f.frac,
                            roundingName(f.rounding), overflowName(f.overflow)));
  }
  for (const ConstantMultiplier& c : constants_.c)
    h.push_back(fmt::format("constant {} {} {} {}", c.name, c.width, c.w, detail::hexWord(c.raw, {c.width, 0})));
  for (std::size_t k = 0; k < model_.edgeCount(); ++k)
    h.push_back(fmt::format("edge {} {} {}", k, model_.mesh.edges[k].a, model_.mesh.edges[k].b));
  for (std::size_t i = 0; i < model_.vertexCount(); ++i) {
    if (model_.fixed[i]) h.push_back(fmt::format("fixed {}", i));
  }
  return h;
}

void FixedEngineImpl::traceState() {
  std::int64_t w[3];
  for (std::size_t i = 0; i < model_.vertexCount(); ++i) {
    for (int c = 0; c < 3; ++c) w[c] = x_[c][i];
    trace_->words("x", i, w, 3, config_.format(Reg::X));
  }
  for (std::size_t i = 0; i < model_.vertexCount(); ++i) {
    for (int c = 0; c < 3; ++c) w[c] = v_[c][i];
    trace_->words("v", i, w, 3, config_.format(Reg::V));
  }
  if (config_.tem == TemMode::Fixed) {
    for (std::size_t k = 0; k < model_.edgeCount(); ++k) {
      w[0] = u_[k];
      trace_->words("u", k, w, 1, config_.format(Reg::U));
    }
  }
  trace_->line(fmt::format("hash {:016x}", stateHash()));
}

void FixedEngineImpl::traceStep() {
  const TraceLevel level = config_.traceLevel;
  if (level == TraceLevel::State) return;
  std::int64_t w[23];
  if (config_.tem == TemMode::Fixed) {
    for (std::size_t k = 0; k < model_.edgeCount(); ++k) {
      if (level == TraceLevel::All) {
        std::memcpy(w, &temRec_[k], sizeof w);
        trace_->words("tem", k, w, kTemRegs, 23);
      } else {
        for (int c = 0; c < 3; ++c) w[c] = fe_[3 * k + c];
        trace_->words("fe", k, w, 3, config_.format(Reg::Fe));
      }
    }
    for (std::size_t i = 0; i < model_.vertexCount(); ++i) {
      for (int c = 0; c < 3; ++c) w[c] = accR_[c][i];
      trace_->words("fr", i, w, 3, config_.format(Reg::Facc));
      for (int c = 0; c < 3; ++c) w[c] = accS_[c][i];
      trace_->words("fs", i, w, 3, config_.format(Reg::Facc));
    }
  }
  if (level == TraceLevel::All) {
    for (std::size_t i = 0; i < model_.vertexCount(); ++i) {
      std::memcpy(w, &mpmRec_[i], 15 * sizeof(std::int64_t));
      trace_->words("mpm", i, w, kMpmRegs, 15);
    }
  }
}

}  // namespace rheo::fixed::detail
