// The fixed-point engines "fixed" and "hybrid": the circuit of Figs. 4-7 word
// for word (docs/fixed-point.md section 3).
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
#include <cmath>
#include <cstring>
#include <type_traits>

#include <fmt/format.h>

#include "engines/builtin.hpp"
#include "fixed/kernel.hpp"
#include "engines/thread_pool.hpp"
#include "fixed/trace.hpp"
#include "rheo/fixed/engine.hpp"
#include "rheo/load_schedule.hpp"
#include "rheo/reference_engine.hpp"

namespace rheo::fixed {

std::uint64_t RegisterStats::totalOverflows() const {
  std::uint64_t n = 0;
  for (std::uint64_t c : overflows) n += c;
  return n;
}

namespace {

using detail::Align;
using detail::Counters;
using detail::kRuntime;
using detail::MpmRecord;
using detail::Store;
using detail::TemRecord;

/// Every store of the datapath with its alignment, built once.
struct Plan {
  Store xrel, vrel, lensq, e, dl, au, bdl, dlv, slip, f, fe, du, u;
  Store faccR, faccS, fsum, acc, dv, dx, v, x, uq, vq;
  SqrtOperator sqrt;
  ReciprocalOperator recip;
  Align dlvSum, slipSum, uSum, faccFe, fsumRS, fsumExt, vSum, xSum;
  std::int64_t cA = 0, cB = 0, cC2 = 0, cHt = 0, cMinv = 0, cH = 0;

  Plan(const DatapathConfig& c, const Constants& k) {
    const auto fmt = [&c](Reg r) { return c.format(r); };
    const auto st = [&](Reg r, int fin) { return Store::make(fmt(r), fin, r); };
    xrel = st(Reg::Xrel, fmt(Reg::X).frac);
    vrel = st(Reg::Vrel, fmt(Reg::V).frac);
    lensq = st(Reg::Lensq, 2 * fmt(Reg::Xrel).frac);
    sqrt = SqrtOperator::make(fmt(Reg::Lensq), fmt(Reg::Len));
    recip = ReciprocalOperator::make(fmt(Reg::Len), fmt(Reg::Linv));
    e = st(Reg::E, fmt(Reg::Linv).frac + fmt(Reg::Xrel).frac);
    dl = st(Reg::Dl, fmt(Reg::E).frac + fmt(Reg::Vrel).frac);
    uq = st(Reg::Uq, fmt(Reg::U).frac);
    au = st(Reg::Au, fmt(Reg::Uq).frac + k[Const::A].w);
    bdl = st(Reg::Bdl, fmt(Reg::Dl).frac + k[Const::B].w);
    dlvSum = Align::of(fmt(Reg::Au), fmt(Reg::Bdl));
    dlv = st(Reg::Dlv, dlvSum.frac);
    slipSum = Align::of(fmt(Reg::Dl), fmt(Reg::Dlv));
    slip = st(Reg::Slip, slipSum.frac);
    f = st(Reg::F, fmt(Reg::Slip).frac + k[Const::C2].w);
    fe = st(Reg::Fe, fmt(Reg::F).frac + fmt(Reg::E).frac);
    du = st(Reg::Du, fmt(Reg::Dlv).frac + k[Const::HTem].w);
    uSum = Align::of(fmt(Reg::U), fmt(Reg::Du));
    u = st(Reg::U, uSum.frac);
    faccFe = Align::of(fmt(Reg::Facc), fmt(Reg::Fe));
    faccR = st(Reg::Facc, faccFe.frac);
    faccS = faccR;
    fsumRS = Align::of(fmt(Reg::Facc), fmt(Reg::Facc));
    fsumExt = Align::of(Format{fmt(Reg::Facc).width + 1, fmt(Reg::Facc).frac}, fmt(Reg::Fext));
    fsum = st(Reg::Fsum, fsumExt.frac);
    acc = st(Reg::Acc, fmt(Reg::Fsum).frac + k[Const::Minv].w);
    dv = st(Reg::Dv, fmt(Reg::Acc).frac + k[Const::H].w);
    vq = st(Reg::Vq, fmt(Reg::V).frac);
    dx = st(Reg::Dx, fmt(Reg::Vq).frac + k[Const::H].w);
    vSum = Align::of(fmt(Reg::V), fmt(Reg::Dv));
    v = st(Reg::V, vSum.frac);
    xSum = Align::of(fmt(Reg::X), fmt(Reg::Dx));
    x = st(Reg::X, xSum.frac);
    cA = k[Const::A].raw;
    cB = k[Const::B].raw;
    cC2 = k[Const::C2].raw;
    cHt = k[Const::HTem].raw;
    cMinv = k[Const::Minv].raw;
    cH = k[Const::H].raw;
  }
};

// The divider ROM's entries: the quotient word (at most 32 bits) in the low
// 32 bits, 1 in bit 32 when the division overflowed.
inline std::int64_t recipLookup(const std::int64_t* lut, std::int64_t len, bool& overflowed) {
  const std::int64_t entry = lut[len];
  overflowed = (entry >> 32) != 0;
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(entry & 0xFFFFFFFF));
}

/// A store whose shift and width are compile-time constants (the default
/// Q7.8 formats): the same words as Store with the given values.
template <int Shift, int Width>
struct StaticStore {
  Reg reg = Reg::X;
  Format f;
  static bool matches(const Store& s) { return s.shift == Shift && s.up == 0 && s.unused == 64 - Width; }
  template <int RM, int OM, bool Profile>
  [[gnu::always_inline]] std::int64_t put(std::int64_t raw, Counters& c) const {
    static_assert(RM >= 0 && OM >= 0 && !Profile, "static stores serve the fast path only");
    std::int64_t q = raw;
    if constexpr (Shift > 0) {
      if constexpr (RM == static_cast<int>(Rounding::HalfUp)) q = (raw + (std::int64_t{1} << (Shift - 1))) >> Shift;
      else q = roundShift(raw, Shift, static_cast<Rounding>(RM));
    }
    constexpr int kUnused = 64 - Width;
    const std::int64_t wrapped = static_cast<std::int64_t>(static_cast<std::uint64_t>(q) << kUnused) >> kUnused;
    if (wrapped != q) [[unlikely]] {
      ++c.overflows[static_cast<int>(reg)];
      if constexpr (OM == static_cast<int>(Overflow::Saturate)) return q < 0 ? f.minRaw() : f.maxRaw();
      return wrapped;
    }
    return q;
  }
};

/// The plan of the paper's default formats (Q7.8 words, 32-bit lensq): every
/// store whose shift does not depend on the model's constants is static.
struct PaperPlan : Plan {
  StaticStore<0, 16> xrel, vrel, uq, dlv, slip, u, faccR, faccS, fsum, vq, v, x;
  StaticStore<0, 32> lensq;
  StaticStore<8, 16> e, dl, fe, au, bdl, f, du;  // au..du: TEM constants plain (w = 8)

  explicit PaperPlan(const Plan& p) : Plan(p) {
    const auto copy = [](auto& dst, const Store& src) {
      dst.reg = src.reg;
      dst.f = src.f;
      return std::remove_reference_t<decltype(dst)>::matches(src);
    };
    ok = copy(xrel, p.xrel) && copy(vrel, p.vrel) && copy(uq, p.uq) && copy(dlv, p.dlv) && copy(slip, p.slip) &&
         copy(u, p.u) && copy(faccR, p.faccR) && copy(faccS, p.faccS) && copy(fsum, p.fsum) && copy(vq, p.vq) &&
         copy(v, p.v) && copy(x, p.x) && copy(lensq, p.lensq) && copy(e, p.e) && copy(dl, p.dl) && copy(fe, p.fe) &&
         copy(au, p.au) && copy(bdl, p.bdl) && copy(f, p.f) && copy(du, p.du);
  }
  bool ok = false;  ///< every static store matches the runtime plan
};

constexpr Reg kTemRegs[23] = {Reg::Xrel, Reg::Xrel, Reg::Xrel, Reg::Vrel, Reg::Vrel, Reg::Vrel, Reg::Lensq, Reg::Len,
                              Reg::Linv, Reg::E,    Reg::E,    Reg::E,    Reg::Dl,   Reg::Uq,   Reg::Au,   Reg::Bdl,
                              Reg::Dlv,  Reg::Slip, Reg::F,    Reg::Fe,   Reg::Fe,   Reg::Fe,   Reg::Du};
constexpr Reg kMpmRegs[15] = {Reg::Fsum, Reg::Fsum, Reg::Fsum, Reg::Acc, Reg::Acc, Reg::Acc, Reg::Dv, Reg::Dv,
                              Reg::Dv,   Reg::Vq,   Reg::Vq,   Reg::Vq,  Reg::Dx,  Reg::Dx,  Reg::Dx};

class FixedEngineImpl final : public FixedEngine {
 public:
  FixedEngineImpl(const Model& model, const DatapathConfig& config, const Constants& constants,
                  const FixedEngineOptions& options, std::string name)
      : model_(model), config_(config), constants_(constants), plan_(config, constants), paperPlan_(plan_),
        options_(options),
        name_(std::move(name)), pool_(options.threads) {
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

  Status openTrace() {
    if (config_.tracePath.empty()) return okStatus();
    auto t = detail::TraceWriter::open(config_.tracePath, config_, traceHeader());
    if (!t) return t.error();
    trace_ = std::move(*t);
    temRec_.resize(model_.edgeCount());
    mpmRec_.resize(model_.vertexCount());
    return okStatus();
  }

  ~FixedEngineImpl() override {
    if (trace_) {
      trace_->line(fmt::format("end {}", n_));
      traceState();
    }
  }

  std::string_view name() const override { return name_; }
  const DatapathConfig& config() const override { return config_; }
  const Constants& constants() const override { return constants_; }
  const RegisterStats& stats() const override { return stats_; }
  std::int64_t positionWord(std::size_t i, int c) const override { return x_[c][i]; }
  std::int64_t velocityWord(std::size_t i, int c) const override { return v_[c][i]; }
  std::int64_t voigtWord(std::size_t k) const override { return u_[k]; }
  std::int64_t stepIndex() const override { return n_; }

  void setState(const State& s) override {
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

  void getState(State& s) const override {
    stateFromWords(
        model_, config_, [this](std::size_t i, int c) { return x_[c][i]; }, [this](std::size_t i, int c) { return v_[c][i]; },
        [this](std::size_t k) { return u_[k]; }, s);
    if (config_.tem == TemMode::Float) s.lv = lv_;  // hybrid: l_v in double on the host
    s.stepIndex = n_;
  }

  std::uint64_t stateHash() const override {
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

  std::optional<BlowUp> advance(std::int64_t steps) override {
    for (std::int64_t s = 0; s < steps; ++s) {
      const std::uint64_t before = stats_.totalOverflows();
      step();
      if (config_.fatalOverflow && stats_.totalOverflows() != before) {
        for (int r = 0; r < kRegCount; ++r) {
          if (stats_.firstOverflowStep[r] == n_ - 1)
            return BlowUp{n_ - 1, 0, false, fmt::format("overflow in register '{}'", regName(static_cast<Reg>(r)))};
        }
      }
    }
    return std::nullopt;
  }

  std::vector<std::string> report() const override {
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
    return out;
  }

 private:
  std::vector<std::string> traceHeader() const {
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

  void traceState() {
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

  bool tracing() const { return trace_ && (config_.traceSteps < 0 || n_ < config_.traceSteps); }

  // External forces of step n into the fext RAM (host side, Table 1 scaling);
  // rewritten only when the set of active loads changes, as the PC would.
  void updateLoads() {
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

  static void putVertex(std::array<std::vector<std::int32_t>, 3>& ram, std::size_t i, const Words3& w) {
    for (int c = 0; c < 3; ++c) ram[c][i] = static_cast<std::int32_t>(w[c]);
  }

  void noteOverflow(Reg r, std::uint64_t count) {
    const int i = static_cast<int>(r);
    if (count == 0) return;
    if (stats_.overflows[i] == 0) stats_.firstOverflowStep[i] = n_;
    stats_.overflows[i] += count;
  }

  template <class PlanT, int RM, int OM, bool Profile, bool Trace>
  void temBlock(const PlanT p, std::size_t begin, std::size_t end, Counters& cnt, bool scatter) {
    // p is a local copy: the stores below cannot alias it.
    const Edge* __restrict edges = model_.mesh.edges.data();
    const std::int32_t* __restrict x[3] = {x_[0].data(), x_[1].data(), x_[2].data()};
    const std::int32_t* __restrict v[3] = {v_[0].data(), v_[1].data(), v_[2].data()};
    const std::int32_t* __restrict uIn = u_.data();
    std::int32_t* __restrict uOut = uNext_.data();
    std::int32_t* __restrict feOut = fe_.data();
    const std::int64_t* __restrict recipLut = recipLut_.empty() ? nullptr : recipLut_.data();
    const auto recipLutSize = static_cast<std::int64_t>(recipLut_.size());
    // Edges go in chunks through one loop per stage. Iterations of a stage
    // loop are independent and its register formats are loop constants, so
    // the processor overlaps edges (the square root and the division are
    // long latency chains) and keeps the shifts in registers. Every word fits
    // 32 bits; products are formed in 64 bits.
    constexpr std::size_t kChunk = 128;
    using W = std::int32_t;
    alignas(64) W xr[3][kChunk], vr[3][kChunk], ls[kChunk], len[kChunk], linv[kChunk], e[3][kChunk], dl[kChunk];
    alignas(64) W uq[kChunk], au[kChunk], bdl[kChunk], dlv[kChunk], slip[kChunk], f[kChunk], fe[3][kChunk], du[kChunk];
    const auto put = [&cnt](const auto& st, std::int64_t raw) {
      return static_cast<W>(st.template put<RM, OM, Profile>(raw, cnt));
    };
    using I = std::int64_t;
    for (std::size_t k0 = begin; k0 < end; k0 += kChunk) {
      const std::size_t n = std::min(kChunk, end - k0);
      const Edge* ek = edges + k0;
      for (int c = 0; c < 3; ++c) {
        const std::int32_t* xc = x[c];
        const std::int32_t* vc = v[c];
        for (std::size_t j = 0; j < n; ++j) {
          xr[c][j] = put(p.xrel, I{xc[ek[j].b]} - xc[ek[j].a]);  // (1) x_rel
          vr[c][j] = put(p.vrel, I{vc[ek[j].b]} - vc[ek[j].a]);  // (2) v_rel
        }
      }
      for (std::size_t j = 0; j < n; ++j)  // (3) squared length
        ls[j] = put(p.lensq, I{xr[0][j]} * xr[0][j] + I{xr[1][j]} * xr[1][j] + I{xr[2][j]} * xr[2][j]);
      for (std::size_t j = 0; j < n; ++j) {  // (3) square root and divider
        bool ovfLen = false, ovfInv = false;
        const std::int64_t l = p.sqrt.apply(ls[j], ovfLen);
        const std::int64_t li = recipLut != nullptr && l >= 0 && l < recipLutSize ? recipLookup(recipLut, l, ovfInv)
                                                                                  : p.recip.apply(l, ovfInv);
        len[j] = static_cast<W>(l);
        linv[j] = static_cast<W>(li);
        cnt.overflows[static_cast<int>(Reg::Len)] += ovfLen ? 1u : 0u;
        cnt.overflows[static_cast<int>(Reg::Linv)] += ovfInv ? 1u : 0u;
        if constexpr (Profile) {
          cnt.peak[static_cast<int>(Reg::Len)] = std::max(cnt.peak[static_cast<int>(Reg::Len)], l);
          cnt.peak[static_cast<int>(Reg::Linv)] = std::max(cnt.peak[static_cast<int>(Reg::Linv)], li);
        }
      }
      for (int c = 0; c < 3; ++c) {  // (4) unit vector
        for (std::size_t j = 0; j < n; ++j) e[c][j] = put(p.e, I{linv[j]} * xr[c][j]);
      }
      for (std::size_t j = 0; j < n; ++j)  // (5) dl/dt
        dl[j] = put(p.dl, I{e[0][j]} * vr[0][j] + I{e[1][j]} * vr[1][j] + I{e[2][j]} * vr[2][j]);
      for (std::size_t j = 0; j < n; ++j) {  // (6) dl_v/dt = A (l_v - L) + B dl/dt
        uq[j] = put(p.uq, uIn[k0 + j]);
        au[j] = put(p.au, p.cA * uq[j]);
        bdl[j] = put(p.bdl, p.cB * dl[j]);
        dlv[j] = put(p.dlv, p.dlvSum.add(au[j], bdl[j]));
      }
      for (std::size_t j = 0; j < n; ++j) {  // (7) f = -c2 (dl/dt - dl_v/dt)
        slip[j] = put(p.slip, p.slipSum.sub(dl[j], dlv[j]));
        f[j] = put(p.f, p.cC2 * slip[j]);
      }
      for (int c = 0; c < 3; ++c) {  // (8) F_k = f e
        for (std::size_t j = 0; j < n; ++j) {
          fe[c][j] = put(p.fe, I{f[j]} * e[c][j]);
          feOut[3 * (k0 + j) + static_cast<std::size_t>(c)] = fe[c][j];
        }
        if (scatter) {  // one block: accumulate right here, in edge order, as the RAMs do
          std::int32_t* __restrict accR = accRw_[c].data();
          std::int32_t* __restrict accS = accSw_[c].data();
          // Edges are sorted by start vertex: keep the running f_R of the
          // current start vertex in a register (same sums, same order).
          std::uint32_t cur = ek[0].a;
          std::int64_t run = accR[cur];
          for (std::size_t j = 0; j < n; ++j) {
            if (ek[j].a != cur) {
              accR[cur] = static_cast<std::int32_t>(run);
              cur = ek[j].a;
              run = accR[cur];
            }
            run = put(p.faccR, p.faccFe.sub(run, fe[c][j]));
            accS[ek[j].b] = put(p.faccS, p.faccFe.add(accS[ek[j].b], fe[c][j]));
          }
          accR[cur] = static_cast<std::int32_t>(run);
        }
      }
      for (std::size_t j = 0; j < n; ++j) {  // (9) l_v(t+h) = l_v + h dl_v/dt
        du[j] = put(p.du, p.cHt * dlv[j]);
        uOut[k0 + j] = put(p.u, p.uSum.add(uIn[k0 + j], du[j]));
      }
      if constexpr (Trace) {
        for (std::size_t j = 0; j < n; ++j) {
          temRec_[k0 + j] = TemRecord{{xr[0][j], xr[1][j], xr[2][j]}, {vr[0][j], vr[1][j], vr[2][j]}, ls[j], len[j],
                                      linv[j], {e[0][j], e[1][j], e[2][j]}, dl[j], uq[j], au[j], bdl[j], dlv[j],
                                      slip[j], f[j], {fe[0][j], fe[1][j], fe[2][j]}, du[j]};
        }
      }
    }
  }

  template <class PlanT, int RM, int OM, bool Profile>
  void gather(const PlanT& p, std::size_t i, std::int64_t* fr, std::int64_t* fs, Counters& cnt) const {
    for (std::uint32_t j = startOffset_[i]; j < startOffset_[i + 1]; ++j) {
      const std::int32_t* f = &fe_[3 * std::size_t{startEdges_[j]}];
      for (int c = 0; c < 3; ++c) fr[c] = p.faccR.template put<RM, OM, Profile>(p.faccFe.sub(fr[c], f[c]), cnt);
    }
    for (std::uint32_t j = endOffset_[i]; j < endOffset_[i + 1]; ++j) {
      const std::int32_t* f = &fe_[3 * std::size_t{endEdges_[j]}];
      for (int c = 0; c < 3; ++c) fs[c] = p.faccS.template put<RM, OM, Profile>(p.faccFe.add(fs[c], f[c]), cnt);
    }
  }

  template <class PlanT, int RM, int OM, bool Profile, bool Trace>
  void mpmBlock(const PlanT p, std::size_t begin, std::size_t end, Counters& cnt, bool scattered) {
    const bool floatTem = config_.tem == TemMode::Float;
    const bool symplectic = model_.integrator == Integrator::Symplectic;
    for (std::size_t i = begin; i < end; ++i) {
      std::int64_t fsum[3], acc[3], dv[3], dx[3], vq[3];
      if (floatTem) {
        for (int c = 0; c < 3; ++c) fsum[c] = fsumHost_[c][i];
      } else {
        std::int64_t fr[3] = {0, 0, 0}, fs[3] = {0, 0, 0};  // start-node and end-node accumulators
        if (scattered) {
          for (int c = 0; c < 3; ++c) {
            fr[c] = accRw_[c][i];
            fs[c] = accSw_[c][i];
          }
        } else {
          // Several blocks: each vertex gathers its start and end edges in
          // edge order, the same sums in the same order as the scatter.
          gather<PlanT, RM, OM, Profile>(p, i, fr, fs, cnt);
        }
        for (int c = 0; c < 3; ++c) {
          if constexpr (Trace) {
            accR_[c][i] = fr[c];
            accS_[c][i] = fs[c];
          }
          fsum[c] = p.fsum.template put<RM, OM, Profile>(p.fsumExt.add(p.fsumRS.add(fr[c], fs[c]), fext_[c][i]), cnt);
        }
      }
      for (int c = 0; c < 3; ++c) {
        acc[c] = p.acc.template put<RM, OM, Profile>(p.cMinv * fsum[c], cnt);  // dv/dt = m_inv f_sum
        dv[c] = p.dv.template put<RM, OM, Profile>(p.cH * acc[c], cnt);        // Euler module: h dv/dt
        const std::int64_t vOld = v_[c][i];
        std::int64_t vNew = p.v.template put<RM, OM, Profile>(p.vSum.add(vOld, dv[c]), cnt);
        vq[c] = p.vq.template put<RM, OM, Profile>(symplectic ? vNew : vOld, cnt);  // v to multiplier width
        dx[c] = p.dx.template put<RM, OM, Profile>(p.cH * vq[c], cnt);                 // Euler module: h v
        std::int64_t xNew = p.x.template put<RM, OM, Profile>(p.xSum.add(x_[c][i], dx[c]), cnt);
        if (model_.fixed[i]) {
          xNew = x_[c][i];
          vNew = 0;
        }
        x_[c][i] = static_cast<std::int32_t>(xNew);
        v_[c][i] = static_cast<std::int32_t>(vNew);
      }
      if constexpr (Trace) {
        mpmRec_[i] = MpmRecord{{fsum[0], fsum[1], fsum[2]}, {acc[0], acc[1], acc[2]}, {dv[0], dv[1], dv[2]},
                               {vq[0], vq[1], vq[2]}, {dx[0], dx[1], dx[2]}};
      }
    }
  }

  // TEM in double on the host (Fig. 8): SI state from the words, the
  // reference edge pass, loads, then f_sum words for the MPM.
  void hostTem() {
    const std::size_t nm = model_.vertexCount();
    getState(siState_);
    std::fill(hostForce_.begin(), hostForce_.end(), Vec3{});
    referenceEdgePass(model_, siState_, hostForce_, hostDlv_);
    accumulateLoads(model_, model_.timeAt(n_), hostForce_);
    const double r2 = config_.r * config_.r;
    std::uint64_t ovfs = 0;
    for (std::size_t i = 0; i < nm; ++i) {
      for (int c = 0; c < 3; ++c) {
        bool ovf = false;
        fsumHost_[c][i] = fromDouble(hostForce_[i][c] * r2, config_.format(Reg::Fsum), config_.inputRounding, ovf);
        ovfs += ovf ? 1 : 0;
      }
    }
    noteOverflow(Reg::Fsum, ovfs);
    for (std::size_t k = 0; k < model_.edgeCount(); ++k) lv_[k] += model_.step * hostDlv_[k];
  }

  template <int RM, int OM, bool Profile, bool Trace, class PlanT = Plan>
  void stepWith(const PlanT& plan) {
    const int workers = pool_.size();
    for (Counters& c : workers_) c = Counters{};
    const bool scatter = workers == 1 && config_.tem == TemMode::Fixed;
    if (scatter) {
      for (int c = 0; c < 3; ++c) std::fill(accRw_[c].begin(), accRw_[c].end(), 0);
      for (int c = 0; c < 3; ++c) std::fill(accSw_[c].begin(), accSw_[c].end(), 0);
    }
    if (config_.tem == TemMode::Fixed) {
      pool_.run([&](int w) {
        auto [b, e] = blockRange(model_.edgeCount(), w, workers);
        temBlock<PlanT, RM, OM, Profile, Trace>(plan, b, e, workers_[w], workers == 1);
      });
    } else {
      hostTem();
    }
    pool_.run([&](int w) {
      auto [b, e] = blockRange(model_.vertexCount(), w, workers);
      mpmBlock<PlanT, RM, OM, Profile, Trace>(plan, b, e, workers_[w], scatter);
    });
    if (config_.tem == TemMode::Fixed) u_.swap(uNext_);
    for (int r = 0; r < kRegCount; ++r) {
      std::uint64_t n = 0;
      for (const Counters& c : workers_) {
        n += c.overflows[r];
        if constexpr (Profile) stats_.peak[r] = std::max(stats_.peak[r], c.peak[r]);
      }
      noteOverflow(static_cast<Reg>(r), n);
    }
  }

  void step() {
    updateLoads();
    const bool trace = tracing();
    if (trace) {
      trace_->line(fmt::format("step {}", n_));
      traceState();
      if (config_.traceLevel != TraceLevel::State) {
        std::int64_t w[3];
        for (std::size_t i = 0; i < model_.vertexCount(); ++i) {
          for (int c = 0; c < 3; ++c) w[c] = fext_[c][i];
          trace_->words("fext", i, w, 3, config_.format(Reg::Fext));
        }
      }
      for (int c = 0; c < 3; ++c) {
        accR_[c].assign(model_.vertexCount(), 0);
        accS_[c].assign(model_.vertexCount(), 0);
      }
      if (options_.profile) stepWith<kRuntime, kRuntime, true, true>(plan_);
      else stepWith<kRuntime, kRuntime, false, true>(plan_);
      traceStep();
    } else if (options_.profile) {
      stepWith<kRuntime, kRuntime, true, false>(plan_);
    } else {
      stepFast();
    }
    ++n_;
  }

  // The usual case, one rounding and one overflow mode in every register:
  // kernels with the modes as constants.
  void stepFast() {
    if (!uniformModes_ || options_.generic) return stepWith<kRuntime, kRuntime, false, false>(plan_);
    const auto r = static_cast<int>(config_.formats[0].rounding);
    const bool sat = config_.formats[0].overflow == Overflow::Saturate;
    constexpr int kT = 0, kU = 1, kE = 2, kW = 0, kS = 1;
    if (paperPlan_.ok && r == kU && !sat && !options_.generic) return stepWith<kU, kW, false, false>(paperPlan_);
    if (r == kT) sat ? stepWith<kT, kS, false, false>(plan_) : stepWith<kT, kW, false, false>(plan_);
    else if (r == kU) sat ? stepWith<kU, kS, false, false>(plan_) : stepWith<kU, kW, false, false>(plan_);
    else sat ? stepWith<kE, kS, false, false>(plan_) : stepWith<kE, kW, false, false>(plan_);
  }

  void traceStep() {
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

  const Model& model_;
  DatapathConfig config_;
  Constants constants_;
  Plan plan_;
  PaperPlan paperPlan_;  ///< used when the formats are the paper's (paperPlan_.ok)
  FixedEngineOptions options_;
  std::string name_;
  ThreadPool pool_;
  std::int64_t n_ = 0;
  // RAM words (SoA, one vector per component). Sizes: [n_m] or [n_e].
  std::array<std::vector<std::int32_t>, 3> x_, v_, fext_;  ///< [n_m] x (X fmt), v (V fmt, m/rs), F_ext
  std::vector<std::int32_t> fe_;                           ///< [3 n_e] F_k of the step, (x,y,z) per edge (Fe fmt)
  std::array<std::vector<std::int64_t>, 3> fsumHost_;      ///< [n_m] hybrid: f_sum from the host
  std::array<std::vector<std::int64_t>, 3> accR_, accS_;   ///< [n_m] traced accumulators
  std::array<std::vector<std::int32_t>, 3> accRw_, accSw_; ///< [n_m] f_R, f_S RAMs when one block scatters
  std::vector<std::int32_t> u_, uNext_;                    ///< [n_e] Voigt extension l_v - L (U fmt)
  std::vector<double> lv_;                                 ///< [n_e] hybrid: l_v in double, m
  std::vector<std::uint32_t> startOffset_, endOffset_, startEdges_, endEdges_;
  std::vector<Counters> workers_;
  bool uniformModes_ = true;
  std::vector<std::int64_t> recipLut_;  ///< [2^(len width - 1)] divider results (see recipLookup)
  ActiveLoads loads_;
  RegisterStats stats_;
  State siState_;
  std::vector<Vec3> hostForce_;
  std::vector<double> hostDlv_;
  std::unique_ptr<detail::TraceWriter> trace_;
  std::vector<TemRecord> temRec_;
  std::vector<MpmRecord> mpmRec_;
};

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
  auto constants = makeConstants(model, config);
  if (!constants) return constants.error();
  if (model.vertexCount() > 0x7FFFFFFFu || model.edgeCount() > 0x7FFFFFFFu)
    return Error{"fixed engine: too many vertices or edges"};
  auto engine = std::make_unique<FixedEngineImpl>(model, config, *constants, options,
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
}

}  // namespace rheo
