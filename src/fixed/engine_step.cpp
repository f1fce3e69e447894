// One step of the fixed engine (see fixed_engine.cpp): the TEM kernel over
// edge blocks, the MPM kernel over vertex blocks, and the choice of kernels
// (modes as compile-time constants in the usual case of one mode everywhere).
// The kernels are inline, as they were when defined in the class: GCC then
// inlines them into the pool's tasks and specialises them for one block.
#include <algorithm>

#include <fmt/format.h>

#include "fixed/engine_impl.hpp"

namespace rheo::fixed::detail {

template <class PlanT, int RM, int OM, bool Profile, bool Trace>
inline void FixedEngineImpl::temBlock(const PlanT p, std::size_t begin, std::size_t end, Counters& cnt, bool scatter) {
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
inline void FixedEngineImpl::gather(const PlanT& p, std::size_t i, std::int64_t* fr, std::int64_t* fs, Counters& cnt) const {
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
inline void FixedEngineImpl::mpmBlock(const PlanT p, std::size_t begin, std::size_t end, Counters& cnt, bool scattered) {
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

template <int RM, int OM, bool Profile, bool Trace, class PlanT>
inline void FixedEngineImpl::stepWith(const PlanT& plan) {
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

void FixedEngineImpl::step() {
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
void FixedEngineImpl::stepFast() {
  if (!uniformModes_ || options_.generic) return stepWith<kRuntime, kRuntime, false, false>(plan_);
  const auto r = static_cast<int>(config_.formats[0].rounding);
  const bool sat = config_.formats[0].overflow == Overflow::Saturate;
  constexpr int kT = 0, kU = 1, kE = 2, kW = 0, kS = 1;
  if (paperPlan_.ok && r == kU && !sat && !options_.generic) return stepWith<kU, kW, false, false>(paperPlan_);
  if (r == kT) sat ? stepWith<kT, kS, false, false>(plan_) : stepWith<kT, kW, false, false>(plan_);
  else if (r == kU) sat ? stepWith<kU, kS, false, false>(plan_) : stepWith<kU, kW, false, false>(plan_);
  else sat ? stepWith<kE, kS, false, false>(plan_) : stepWith<kE, kW, false, false>(plan_);
}

}  // namespace rheo::fixed::detail
