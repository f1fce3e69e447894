// The fixed-point engines "fixed" and "hybrid": the circuit of Figs. 4-7 word
// for word (docs/fixed-point.md section 3). This file: storage, state words,
// loads, statistics and the registry; the step is in engine_step.cpp.
//
// One step, as the circuit runs its modes in turn:
//   TEM mode  (parallel over edge blocks): stages (1)-(9) per edge, writing
//             F_k = f e (3 words) and the next Voigt extension u_k.
//   MPM mode  (parallel over vertex blocks): the start-node accumulator f_R
//             and the end-node accumulator f_S of each vertex are summed in
//             edge order, exactly the order in which the circuit's RAMs
//             receive them, then f_sum, dv/dt and the two Euler modules.
// Blocks never share a word that one of them writes, and every sum runs in a
// fixed order, so the words do not depend on the thread count.
#include <fmt/format.h>

#include <cstring>

#include "fixed/engine_impl.hpp"

namespace rheo::fixed {

std::uint64_t RegisterStats::totalOverflows() const {
  std::uint64_t n = 0;
  for (std::uint64_t c : overflows) n += c;
  return n;
}

namespace detail {

FixedEngineImpl::FixedEngineImpl(const Model& model, const DatapathConfig& config, const Constants& constants,
                                 const FixedEngineOptions& options, std::string name)
    : model_(model), config_(config), constants_(constants), plan_(config, constants), paperPlan_(plan_),
      options_(options), name_(std::move(name)), pool_(options.threads) {
  const std::size_t nm = model.vertexCount(), ne = model.edgeCount();
  for (int c = 0; c < 3; ++c) {
    x_[c].assign(nm, 0);
    v_[c].assign(nm, 0);
    fext_[c].assign(nm, 0);
    fsumHost_[c].assign(nm, 0);
    accRw_[c].assign(nm, 0);
    accSw_[c].assign(nm, 0);
  }
  fe_.assign(3 * ne, 0);
  u_.assign(ne, 0);
  uNext_.assign(ne, 0);
  lv_.assign(ne, 0.0);
  // Edge lists per vertex in edge order: the order the RAMs accumulate in.
  startOffset_.assign(nm + 1, 0);
  endOffset_.assign(nm + 1, 0);
  for (const Edge& e : model.mesh.edges) {
    ++startOffset_[e.a + 1];
    ++endOffset_[e.b + 1];
  }
  for (std::size_t i = 0; i < nm; ++i) {
    startOffset_[i + 1] += startOffset_[i];
    endOffset_[i + 1] += endOffset_[i];
  }
  startEdges_.resize(ne);
  endEdges_.resize(ne);
  std::vector<std::uint32_t> sFill(startOffset_.begin(), startOffset_.end() - 1);
  std::vector<std::uint32_t> eFill(endOffset_.begin(), endOffset_.end() - 1);
  for (std::uint32_t k = 0; k < ne; ++k) {
    startEdges_[sFill[model.mesh.edges[k].a]++] = k;
    endEdges_[eFill[model.mesh.edges[k].b]++] = k;
  }
  // The divider as a ROM when len is at most 16 bits: every word's quotient
  // precomputed by the operator itself.
  if (config.format(Reg::Len).width <= 16) {
    recipLut_.resize(static_cast<std::size_t>(config.format(Reg::Len).maxRaw()) + 1);
    for (std::size_t d = 0; d < recipLut_.size(); ++d) {
      bool ovf = false;
      const std::int64_t q = plan_.recip.apply(static_cast<std::int64_t>(d), ovf);
      recipLut_[d] = static_cast<std::int64_t>(static_cast<std::uint32_t>(q)) | (ovf ? std::int64_t{1} << 32 : 0);
    }
  }
  workers_.resize(static_cast<std::size_t>(pool_.size()));
  uniformModes_ = true;
  for (const Format& f : config.formats) {
    uniformModes_ = uniformModes_ && f.rounding == config.formats[0].rounding &&
                    f.overflow == config.formats[0].overflow;
  }
  siState_ = restState(model);
  hostForce_.assign(nm, Vec3{});
  hostDlv_.assign(ne, 0.0);
  setState(restState(model));
}

void FixedEngineImpl::setState(const State& s) {
  wordsFromState(
      model_, config_, s, [this](std::size_t i, const Words3& w) { putVertex(x_, i, w); },
      [this](std::size_t i, const Words3& w) { putVertex(v_, i, w); },
      [this](std::size_t k, std::int64_t w) { u_[k] = static_cast<std::int32_t>(w); });
  lv_ = s.lv;
  n_ = s.stepIndex;
  stats_ = RegisterStats{};
  stats_.firstOverflowStep.fill(-1);
  loads_.forget();
}

void FixedEngineImpl::getState(State& s) const {
  stateFromWords(
      model_, config_, [this](std::size_t i, int c) { return x_[c][i]; }, [this](std::size_t i, int c) { return v_[c][i]; },
      [this](std::size_t k) { return u_[k]; }, s);
  if (config_.tem == TemMode::Float) s.lv = lv_;  // hybrid: l_v in double on the host
  s.stepIndex = n_;
}

void FixedEngineImpl::packVertices(std::span<const std::uint32_t> ids, std::span<std::byte> out) const {
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const std::int32_t w[6] = {x_[0][ids[i]], x_[1][ids[i]], x_[2][ids[i]], v_[0][ids[i]], v_[1][ids[i]], v_[2][ids[i]]};
    std::memcpy(out.data() + i * sizeof w, w, sizeof w);
  }
}

void FixedEngineImpl::unpackVertices(std::span<const std::uint32_t> ids, std::span<const std::byte> in) {
  for (std::size_t i = 0; i < ids.size(); ++i) {
    std::int32_t w[6];
    std::memcpy(w, in.data() + i * sizeof w, sizeof w);
    for (int c = 0; c < 3; ++c) {
      x_[c][ids[i]] = w[c];
      v_[c][ids[i]] = w[3 + c];
    }
  }
}

std::uint64_t FixedEngineImpl::stateHash() const {
  StateHasher h;
  h.add(static_cast<std::uint64_t>(n_));
  for (int c = 0; c < 3; ++c) {
    for (std::int32_t w : x_[c]) h.add(static_cast<std::uint64_t>(static_cast<std::int64_t>(w)));
  }
  for (int c = 0; c < 3; ++c) {
    for (std::int32_t w : v_[c]) h.add(static_cast<std::uint64_t>(static_cast<std::int64_t>(w)));
  }
  if (config_.tem == TemMode::Float) {
    for (double l : lv_) h.add(l);
  } else {
    for (std::int32_t w : u_) h.add(static_cast<std::uint64_t>(static_cast<std::int64_t>(w)));
  }
  return h.value();
}

std::optional<BlowUp> FixedEngineImpl::advance(std::int64_t steps) {
  for (std::int64_t s = 0; s < steps; ++s) {
    const std::uint64_t before = stats_.totalOverflows(), xBefore = stats_.overflows[static_cast<int>(Reg::X)];
    step();
    if (stats_.totalOverflows() == before) continue;
    if (auto b = overflowVerdict(xBefore)) return b;
  }
  return std::nullopt;
}

std::vector<std::string> FixedEngineImpl::report() const {
  std::vector<std::string> out;
  const auto& k = constants_;
  std::string consts = "fixed: constants";
  for (const ConstantMultiplier& c : k.c) {
    if (config_.tem == TemMode::Float && c.name != "h" && c.name != "minv") continue;
    consts += fmt::format(" {}={:.7g} (w={}, {:+.3f}%)", c.name, c.quantized(), c.w, 100 * c.relativeError());
  }
  out.push_back(consts);
  std::string ovf;
  for (int r = 0; r < kRegCount; ++r) {
    if (stats_.overflows[r] == 0) continue;
    ovf += fmt::format(" {}={} (first at step {})", regName(static_cast<Reg>(r)), stats_.overflows[r],
                       stats_.firstOverflowStep[r]);
  }
  out.push_back(ovf.empty() ? "fixed: no overflow in any register" : "fixed: overflows" + ovf);
  out.push_back(overflowVerdictLine());
  return out;
}

// External forces of step n into the fext RAM (host side, Table 1 scaling);
// rewritten only when the set of active loads changes, as the PC would.
void FixedEngineImpl::updateLoads() {
  if (!loads_.changedAt(model_, n_)) return;
  std::uint64_t ovfs = 0;
  const auto words = externalForceWords(model_, config_, model_.timeAt(n_), &ovfs);
  noteOverflow(Reg::Fext, ovfs);
  auto& peak = stats_.peak[static_cast<int>(Reg::Fext)];
  for (std::size_t i = 0; i < words.size(); ++i) {
    putVertex(fext_, i, words[i]);
    if (options_.profile)
      for (std::int64_t w : words[i]) peak = std::max(peak, w < 0 ? -w : w);
  }
}

void FixedEngineImpl::noteOverflow(Reg r, std::uint64_t count) {
  const int i = static_cast<int>(r);
  if (count == 0) return;
  if (stats_.overflows[i] == 0) stats_.firstOverflowStep[i] = n_;
  stats_.overflows[i] += count;
}

}  // namespace detail

namespace {

Result<std::unique_ptr<Engine>> createFromSection(const Model& model, const EngineConfig& ec, bool hybrid) {
  auto config = DatapathConfig::fromSection(ec.section);
  if (!config) return config.error();
  if (hybrid) config->tem = TemMode::Float;
  auto engine = makeFixedEngine(model, *config, FixedEngineOptions{ec.threads, false});
  if (!engine) return engine.error();
  return std::unique_ptr<Engine>(std::move(*engine));
}

}  // namespace

Result<std::unique_ptr<FixedEngine>> makeFixedEngine(const Model& model, const DatapathConfig& config,
                                                     const FixedEngineOptions& options) {
  if (auto ok = config.validate(); !ok) return Error{"fixed engine: " + ok.error().message};
  if (auto ok = requireThreeElement(model, config.tem == TemMode::Float ? "hybrid" : "fixed"); !ok) return ok.error();
  auto constants = makeConstants(model, config);
  if (!constants) return constants.error();
  if (model.vertexCount() > 0x7FFFFFFFu || model.edgeCount() > 0x7FFFFFFFu)
    return Error{"fixed engine: too many vertices or edges"};
  auto engine = std::make_unique<detail::FixedEngineImpl>(model, config, *constants, options,
                                                          config.tem == TemMode::Float ? "hybrid" : "fixed");
  if (auto t = engine->openTrace(); !t) return t.error();
  return std::unique_ptr<FixedEngine>(std::move(engine));
}

}  // namespace rheo::fixed

namespace rheo {

void registerFixedEngines() {
  registerEngine("fixed", "bit-accurate model of the paper's circuit, Q7.8 by default ([fixed] table)",
                 [](const Model& m, const EngineConfig& c) { return fixed::createFromSection(m, c, false); });
  registerEngine("hybrid", "Fig. 8: TEM in double on the host, MPM in fixed point ([fixed] table)",
                 [](const Model& m, const EngineConfig& c) { return fixed::createFromSection(m, c, true); }, "fixed");
  registerSectionCheck("fixed", [](const ConfigSection& s) -> Status {
    if (auto c = fixed::DatapathConfig::fromSection(&s); !c) return c.error();
    return okStatus();
  });
}

}  // namespace rheo

