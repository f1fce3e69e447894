// The fast engine's general path (docs/fast-engine.md), for every mesh:
// vertices in a banded order (RCM or slabs) as 32-byte records, edges sorted by start vertex.
// Per step and thread (a range of vertices), one sweep computes the edges
// starting at each vertex, adds their end shares into a small ring of force
// sums (or keeps the forces for the end vertices to pull) and, after each
// chunk of 256 edges, integrates every vertex whose sum is complete; the edges
// of the halo below the range are recomputed by the thread, so threads meet
// once per step (one barrier); state is double-buffered (n -> n+1).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numeric>
#include <optional>
#include <utility>

#include "fast/engine_base.hpp"
#include "fast/family_edges.hpp"

namespace rheo::fast {
namespace {

// Edges the sweep may compute past a vertex's last out-edge before it
// completes the vertex: to the end of that edge's chunk, plus the vector
// alignment of a range's first edge. The ring of forces holds them on top.
constexpr std::int64_t kSweepSlack = kGeneralChunk + 2 * kBlock;

class GeneralEngine final : public FastEngineBase {
 public:
  GeneralEngine(const Model& model, const FastOptions& options, const KernelTable* table)
      : FastEngineBase(model, options, table), order_(generalOrder(model.mesh)) {
    n_ = static_cast<std::int64_t>(model.vertexCount());
    e_ = static_cast<std::int64_t>(model.edgeCount());
    const auto nv = static_cast<std::size_t>(n_);
    const auto ne = static_cast<std::size_t>(roundUp(std::max<std::int64_t>(e_, 1), kBlock) + kBlock);
    for (auto& xv : xv_) xv.assign(8 * nv, 0.0f);
    fext_.assign(4 * nv, 0.0f);
    hm_.assign(nv, 0.0f);
    for (std::size_t i = 0; i < static_cast<std::size_t>(n_); ++i) {
      const std::uint32_t m = order_.oldId[i];
      hm_[i] = model.fixed[m] ? 0.0f : static_cast<float>(model.step / model.mass[m]);
    }
    ea_.assign(ne, 0);
    eb_.assign(ne, 0);
    for (auto& lv : lv_) lv.assign(ne, 0.0f);
    rest_.assign(ne, 1.0f);
    for (std::size_t k = 0; k < static_cast<std::size_t>(e_); ++k) {
      ea_[k] = 8 * order_.ea[k];  // record offsets (the kernel's index arithmetic done once)
      eb_[k] = 8 * order_.eb[k];
      rest_[k] = static_cast<float>(model.restLength[order_.modelEdge[k]]);
    }
    if (model.family != Family::ThreeElement) family_.emplace(model, order_.modelEdge);
    else storeMaterials(model.material);
    // Vertex ranges balanced by edge count, cut on multiples of 16 vertices
    // (no cache line of the new state has two writers).
    halo_ = roundUp(std::max<std::int64_t>(order_.maxOffset, 1), kBlock);
    vertexCut_.assign(static_cast<std::size_t>(pool_.size()) + 1, n_);
    vertexCut_[0] = 0;
    for (int t = 1, v = 0; t < pool_.size(); ++t) {
      const double want = static_cast<double>(e_) * t / pool_.size();
      while (v < n_ && static_cast<double>(order_.startBegin[static_cast<std::size_t>(v)]) < want) v += 16;
      vertexCut_[static_cast<std::size_t>(t)] = std::min<std::int64_t>(v, n_);
    }
    while (forceSize_ < order_.maxOutDegree + kSweepSlack) forceSize_ *= 2;
    forceMirror_ = roundUp(std::max<std::int64_t>(order_.maxOutDegree, 1), kBlock);
    choosePullOrPush(options.sums);
    forces_.resize(static_cast<std::size_t>(pool_.size()));
    // Per thread, the edges from below its range into it (start < begin <= end).
    haloEdge_.resize(static_cast<std::size_t>(pool_.size()));
    for (std::size_t t = 1; t < haloEdge_.size(); ++t) {
      const std::int64_t begin = vertexCut_[t];
      const std::uint32_t k0 = order_.startBegin[static_cast<std::size_t>(std::max<std::int64_t>(begin - halo_, 0))];
      for (std::uint32_t k = k0; k < order_.startBegin[static_cast<std::size_t>(begin)]; ++k)
        if (order_.eb[k] >= begin) haloEdge_[t].push_back(static_cast<std::int32_t>(k));
    }
    for (auto& r : forces_) {
      r = threadScratch(4 * (forceSize_ + forceMirror_ + 2));  // + the rows of -0 and +0 (GeneralArgs::force)
      std::fill_n(r.begin() + 4 * (forceSize_ + forceMirror_), 4, -0.0f);
    }
    setState(restState(model));
  }

  // Pull (GeneralArgs::pull) where asked, or on "auto" where the ring of
  // forces that holds the band is at most kPullRingBytes: there it saves the
  // push's read-modify-write of a sum per edge (15x15x16, 32 KiB: 5 % on 1
  // thread, 11 % on 2; 30x30x30, 128 KiB: 3 % and 7 %; 40x40x30, 128 KiB:
  // even); with a larger band its loads reach into L2 (60x60x52 and the
  // 1.18 M-edge gmsh mesh, 512 KiB: 10 % and 26 % slower on 1 thread).
  // docs/fast-engine.md, session 8. The families' sweep always pushes.
  void choosePullOrPush(GeneralSums sums) {
    constexpr std::int64_t kPullRingBytes = std::int64_t{128} * 1024;
    const auto nv = static_cast<std::size_t>(n_);
    std::vector<std::uint32_t> inEdge(static_cast<std::size_t>(e_)), inBegin(nv + 1, 0);
    for (std::size_t k = 0; k < inEdge.size(); ++k) ++inBegin[static_cast<std::size_t>(order_.eb[k]) + 1];
    for (std::size_t i = 0; i < nv; ++i) inBegin[i + 1] += inBegin[i];
    std::vector<std::uint32_t> fill(inBegin.begin(), inBegin.end() - 1);
    for (std::size_t k = 0; k < inEdge.size(); ++k)
      inEdge[fill[static_cast<std::size_t>(order_.eb[k])]++] = static_cast<std::uint32_t>(k);
    // The band: from a vertex's first in-edge to kSweepSlack past its last
    // out-edge, where the sweep has completed it; by quads a vertex of a
    // whole block waits for the block's last (GeneralArgs::quad).
    std::int64_t band = order_.maxOutDegree + kSweepSlack, pullSize = kBlock;
    const auto done = [&](std::size_t i) {  // the edges computed before vertex i is completed
      const std::size_t blockEnd = (i / kBlock + 1) * kBlock;
      return std::int64_t{order_.startBegin[table_->quads && blockEnd <= nv ? blockEnd : i + 1]} + kSweepSlack;
    };
    for (std::size_t i = 0; i < nv; ++i) {
      band = std::max<std::int64_t>(band, done(i) - order_.startBegin[i]);
      if (inBegin[i] < inBegin[i + 1]) band = std::max<std::int64_t>(band, done(i) - inEdge[inBegin[i]]);
    }
    while (pullSize < band) pullSize *= 2;
    pull_ = !family_ && (sums == GeneralSums::Pull || (sums == GeneralSums::Auto && 16 * pullSize <= kPullRingBytes));
    if (pull_) {
      forceSize_ = pullSize;
      inBegin_ = std::move(inBegin);
      inSlot_.resize(inEdge.size());
      for (std::size_t j = 0; j < inEdge.size(); ++j)
        inSlot_[j] = static_cast<std::int32_t>(4 * (inEdge[j] & (forceSize_ - 1)));
      if (table_->quads) storeQuads();
      return;
    }
    while (sumSize_ <= halo_) sumSize_ *= 2;
    endSlot_.assign(eb_.size(), 0);
    for (std::size_t k = 0; k < eb_.size(); ++k)
      endSlot_[k] = static_cast<std::int32_t>(4 * (eb_[k] / 8 & (sumSize_ - 1)));
    sums_.resize(static_cast<std::size_t>(pool_.size()));
    for (auto& r : sums_) r = threadScratch(4 * sumSize_);
  }

  // GeneralArgs::quad and quadSlot from inBegin_, inSlot_ and the CSR.
  void storeQuads() {
    const auto negZero = static_cast<std::int32_t>(4 * (forceSize_ + forceMirror_)), posZero = negZero + 4;
    quad_.assign(static_cast<std::size_t>(n_ / kBlock * 4), VertexQuad{});
    quadSlot_.clear();
    const auto inDegree = [&](std::size_t v) { return inBegin_[v + 1] - inBegin_[v]; };
    const auto outDegree = [&](std::size_t v) { return order_.startBegin[v + 1] - order_.startBegin[v]; };
    for (std::size_t b = 0; b < quad_.size() / 4; ++b) {
      // The block's vertices by degree, cut into quads: little padding.
      std::array<std::uint8_t, kBlock> local;
      std::iota(local.begin(), local.end(), 0);
      std::stable_sort(local.begin(), local.end(), [&](std::uint8_t p, std::uint8_t q) {
        const std::size_t u = kBlock * b + p, v = kBlock * b + q;
        return std::pair(inDegree(u) + outDegree(u), inDegree(u)) > std::pair(inDegree(v) + outDegree(v), inDegree(v));
      });
      for (std::size_t k = 0; k < 4; ++k) {
        VertexQuad& g = quad_[4 * b + k];
        std::size_t vertex[4];
        for (std::size_t l = 0; l < 4; ++l) {
          vertex[l] = kBlock * b + local[4 * k + l];
          for (std::size_t c = 0; c < 4; ++c) g.lane[4 * l + c] = local[4 * k + l];
        }
        g.begin = static_cast<std::uint32_t>(quadSlot_.size());
        for (const std::size_t v : vertex) {
          g.in = std::max(g.in, inDegree(v));
          g.out = std::max(g.out, outDegree(v));
        }
        for (std::uint32_t j = 0; j < g.in; ++j)
          for (const std::size_t v : vertex) quadSlot_.push_back(j < inDegree(v) ? inSlot_[inBegin_[v] + j] : negZero);
        for (std::uint32_t j = 0; j < g.out; ++j)
          for (const std::size_t v : vertex)
            quadSlot_.push_back(j < outDegree(v)
                                    ? static_cast<std::int32_t>(4 * ((order_.startBegin[v] + j) & (forceSize_ - 1)))
                                    : posZero);
      }
    }
  }

  void setState(const State& s) override {
    for (std::size_t i = 0; i < static_cast<std::size_t>(n_); ++i) {
      const std::uint32_t m = order_.oldId[i];
      for (std::size_t c = 0; c < 3; ++c) {
        xv_[cur_][8 * i + c] = static_cast<float>(s.x[m][c]);
        xv_[cur_][8 * i + 4 + c] = static_cast<float>(s.v[m][c]);
      }
    }
    for (std::size_t k = 0; k < static_cast<std::size_t>(e_); ++k) lv_[cur_][k] = static_cast<float>(s.lv[order_.modelEdge[k]]);
    if (family_) {
      const auto nq = static_cast<std::size_t>(family_->nq);
      for (std::size_t k = 0; k < static_cast<std::size_t>(e_); ++k)
        for (std::size_t j = 0; j < nq; ++j) {  // a State without internal variables: at rest
          const std::size_t i = order_.modelEdge[k] * nq + j;
          family_->q[cur_][k * nq + j] = i < s.q.size() ? static_cast<float>(s.q[i]) : 0.0f;
        }
    }
    step_ = s.stepIndex;
    forgetLoads();
  }

  void getState(State& s) const override {
    s.x.resize(static_cast<std::size_t>(n_));
    s.v.resize(static_cast<std::size_t>(n_));
    s.lv.resize(static_cast<std::size_t>(e_));
    getVertices(s.x, s.v);
    for (std::size_t k = 0; k < static_cast<std::size_t>(e_); ++k) s.lv[order_.modelEdge[k]] = lv_[cur_][k];
    s.q = modelOrderQ();
    s.stepIndex = step_;
  }

  void getVertices(std::span<Vec3> x, std::span<Vec3> v) const override {
    for (std::size_t m = 0; m < x.size(); ++m)
      for (std::size_t c = 0; c < 3; ++c) x[m][c] = xv_[cur_][std::size_t{8} * order_.newId[m] + c];
    for (std::size_t m = 0; m < v.size(); ++m)
      for (std::size_t c = 0; c < 3; ++c) v[m][c] = xv_[cur_][std::size_t{8} * order_.newId[m] + 4 + c];
  }

  std::size_t vertexBytes() const override { return 6 * sizeof(float); }

  void packVertices(std::span<const std::uint32_t> ids, std::span<std::byte> out) const override {
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const float* r = &xv_[cur_][std::size_t{8} * order_.newId[ids[k]]];
      std::memcpy(out.data() + 24 * k, r, 12);
      std::memcpy(out.data() + 24 * k + 12, r + 4, 12);
    }
  }

  void unpackVertices(std::span<const std::uint32_t> ids, std::span<const std::byte> in) override {
    for (std::size_t k = 0; k < ids.size(); ++k) {
      float* r = &xv_[cur_][std::size_t{8} * order_.newId[ids[k]]];
      std::memcpy(r, in.data() + 24 * k, 12);
      std::memcpy(r + 4, in.data() + 24 * k + 12, 12);
    }
  }

  std::uint64_t stateHash() const override {
    StateHasher h;  // in model order, like the lattice path
    for (std::size_t c = 0; c < 3; ++c)
      for (std::size_t i = 0; i < static_cast<std::size_t>(n_); ++i)
        h.add(bitsOf(xv_[cur_][std::size_t{8} * order_.newId[i] + c]));
    for (std::size_t c = 0; c < 3; ++c)
      for (std::size_t i = 0; i < static_cast<std::size_t>(n_); ++i) h.add(bitsOf(xv_[cur_][std::size_t{8} * order_.newId[i] + 4 + c]));
    std::vector<float> lv(static_cast<std::size_t>(e_));
    for (std::size_t k = 0; k < lv.size(); ++k) lv[order_.modelEdge[k]] = lv_[cur_][k];
    for (float l : lv) h.add(bitsOf(l));
    for (double q : modelOrderQ()) h.add(bitsOf(static_cast<float>(q)));
    return h.value();
  }

  std::vector<std::string> report() const override {
    const std::string law = family_ ? ", scalar per-edge " + std::string(familyInfo(family_->family).name) + " law" : "";
    std::size_t twice = 0;  // edges computed by two threads
    for (const auto& h : haloEdge_) twice += h.size();
    return {std::string("fast engine: general path (") + order_.orderName + ", bandwidth " +
            std::to_string(order_.maxOffset) + ", 32-byte vertex records, one sweep, end shares " +
            (pull_ ? "pulled from a ring of " + std::to_string(forceSize_) + " edge forces"
                   : "pushed into a ring of " + std::to_string(sumSize_) + " vertex sums") +
            "), " + table_->target + law + (approxSqrt_ ? ", approximate rsqrt" : "") + ", " +
            std::to_string(pool_.size()) + " thread(s)" +
            (pool_.size() > 1 && !family_
                 ? ", " + std::to_string(twice) + " edges into a range from below computed twice"
                 : "")};
  }

 protected:
  void runSteps(int thread, std::int64_t steps) override {
    const auto t = static_cast<std::size_t>(thread);
    for (std::int64_t s = 0; s < steps && !stop_; ++s) {
      const GeneralArgs a = args(thread);
      const bool bad = vertexCut_[t] < vertexCut_[t + 1] &&
                       (family_ ? familyStep(a, *family_, family_->q[cur_].data(), family_->q[cur_ ^ 1].data(),
                                             vertexCut_[t], vertexCut_[t + 1])
                                : table_->generalStep(a, vertexCut_[t], vertexCut_[t + 1]));
      endStep(thread, bad, [&] { cur_ ^= 1; });
    }
  }

  void storeLoads(const std::vector<Vec3>& force, bool active) override {
    loadsActive_ = active;
    loaded_.clear();
    for (std::size_t i = 0; i < static_cast<std::size_t>(n_); ++i) {
      for (std::size_t c = 0; c < 3; ++c) fext_[4 * i + c] = static_cast<float>(force[order_.oldId[i]][c]);
      if (hasBits(i)) loaded_.push_back(static_cast<std::uint32_t>(i));
    }
    loaded_.push_back(kNoVertex);
  }

  void storeVertexLoad(std::uint32_t vertex, const Vec3& force) override {
    const std::size_t i = order_.newId[vertex];
    for (std::size_t c = 0; c < 3; ++c) fext_[4 * i + c] = static_cast<float>(force[c]);
    // Listed from now on (a row back at +0 reads as +0); a tool touches few vertices per step.
    if (const auto at = std::lower_bound(loaded_.begin(), loaded_.end(), static_cast<std::uint32_t>(i));
        *at != i && hasBits(i))
      loaded_.insert(at, static_cast<std::uint32_t>(i));
  }

  /// Whether row i of fext_ has a bit set (is not +0, +0, +0).
  bool hasBits(std::size_t i) const {
    return bitsOf(fext_[4 * i]) != 0 || bitsOf(fext_[4 * i + 1]) != 0 || bitsOf(fext_[4 * i + 2]) != 0;
  }

  void readVertices(std::span<const std::uint32_t> ids, std::span<Vec3> x, std::span<Vec3> v) const override {
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const std::size_t i = order_.newId[ids[k]];
      for (std::size_t c = 0; c < 3; ++c) {
        x[k][c] = xv_[cur_][8 * i + c];
        v[k][c] = xv_[cur_][8 * i + 4 + c];
      }
    }
  }

  void storeMaterials(std::span<const Material> material) override {
    const auto ne = rest_.size();
    const bool uniform = uniformMaterial(material);
    if (!material.empty()) coefConst_ = toFloat(material[0]);
    for (auto& arr : coef_) {
      if (uniform) arr.clear();
      else arr.assign(ne, 0.0f);
    }
    if (uniform) return;
    for (std::size_t k = 0; k < static_cast<std::size_t>(e_); ++k) {
      const Coefficients q = toFloat(material[order_.modelEdge[k]]);
      coef_[0][k] = q.a;
      coef_[1][k] = q.b;
      coef_[2][k] = q.c2;
    }
  }

  BlowUp locateBlowUp() override {
    // Called after the buffers were swapped: the new state is cur_, the old
    // one cur_ ^ 1. A collapsed edge is reported on the old state, which
    // then stays current (as the reference does: it stops before updating).
    const float* old = xv_[cur_ ^ 1].data();
    for (std::size_t k = 0; k < model_.edgeCount(); ++k) {
      const Edge& e = model_.mesh.edges[k];
      const std::size_t a = std::size_t{8} * order_.newId[e.a], b = std::size_t{8} * order_.newId[e.b];
      const float r2 = squaredLength(old[b] - old[a], old[b + 1] - old[a + 1], old[b + 2] - old[a + 2]);
      if (!(r2 > 0.0f && std::isfinite(r2))) {
        cur_ ^= 1;
        return BlowUp{0, static_cast<std::uint32_t>(k), true, "edge length zero or not finite"};
      }
    }
    if (family_) {
      const std::vector<double> q = modelOrderQ();
      const auto nq = static_cast<std::size_t>(family_->nq);
      for (std::size_t j = 0; j < q.size(); ++j)
        if (!std::isfinite(q[j])) return BlowUp{0, static_cast<std::uint32_t>(j / nq), true, "internal variable not finite"};
    }
    std::vector<float> lv(static_cast<std::size_t>(e_));
    for (std::size_t k = 0; k < lv.size(); ++k) lv[order_.modelEdge[k]] = lv_[cur_][k];
    for (std::size_t k = 0; k < lv.size(); ++k)
      if (!std::isfinite(lv[k])) return BlowUp{0, static_cast<std::uint32_t>(k), true, "Voigt length not finite"};
    for (std::size_t m = 0; m < static_cast<std::size_t>(n_); ++m) {
      if (model_.fixed[m]) continue;
      const std::uint32_t i = order_.newId[m];
      for (std::size_t c = 0; c < 3; ++c)
        if (!std::isfinite(xv_[cur_][std::size_t{8} * i + c]))
          return BlowUp{0, static_cast<std::uint32_t>(m), false, "position not finite"};
      for (std::size_t c = 0; c < 3; ++c)
        if (!std::isfinite(xv_[cur_][8 * i + 4 + c])) return BlowUp{0, static_cast<std::uint32_t>(m), false, "velocity not finite"};
    }
    return BlowUp{0, 0, false, "value not finite"};
  }

 private:
  /// The internal variables ([n_e][nq], model edge order) of the families at step n; empty for three-element.
  std::vector<double> modelOrderQ() const {
    if (!family_) return {};
    const auto nq = static_cast<std::size_t>(family_->nq);
    std::vector<double> q(static_cast<std::size_t>(e_) * nq);
    for (std::size_t k = 0; k < static_cast<std::size_t>(e_); ++k)
      for (std::size_t j = 0; j < nq; ++j) q[order_.modelEdge[k] * nq + j] = family_->q[cur_][k * nq + j];
    return q;
  }

  GeneralArgs args(int thread) {
    const auto t = static_cast<std::size_t>(thread);
    GeneralArgs a;
    a.vertices = n_;
    a.xv = xv_[cur_].data();
    a.xvOut = xv_[cur_ ^ 1].data();
    a.fext = loadsActive_ ? fext_.data() : nullptr;
    a.loaded = loaded_.data();
    a.loadedCount = static_cast<std::int64_t>(loaded_.size()) - 1;
    for (int c = 0; c < 3; ++c) a.coef[c] = coef_[c].empty() ? nullptr : coef_[c].data();
    a.hm = hm_.data();
    a.ea = ea_.data();
    a.eb = eb_.data();
    a.endSlot = endSlot_.data();
    a.startBegin = order_.startBegin.data();
    a.pull = pull_;
    a.inBegin = inBegin_.data();
    a.inSlot = inSlot_.data();
    a.quad = quad_.data();  // empty (null) unless the target takes quads
    a.quadSlot = quadSlot_.data();
    a.edges = e_;
    a.halo = halo_;
    a.haloEdge = haloEdge_[t].data();
    a.haloEdges = static_cast<std::int64_t>(haloEdge_[t].size());
    a.lvIn = lv_[cur_].data();
    a.lvOut = lv_[cur_ ^ 1].data();
    a.rest = rest_.data();
    a.coefConst = coefConst_;
    a.sum = pull_ ? nullptr : sums_[t].data();
    a.sumSize = sumSize_;
    a.force = forces_[t].data();
    a.forceSize = forceSize_;
    a.forceMirror = forceMirror_;
    a.h = static_cast<float>(model_.step);
    a.symplectic = model_.integrator == Integrator::Symplectic;
    a.approxSqrt = approxSqrt_;
    // New state larger than the caches: non-temporal stores (as the lattice path).
    a.stream = static_cast<double>(n_) * 32.0 + static_cast<double>(e_) * 4.0 > 2.0 * 1024 * 1024;
    return a;
  }

  GeneralOrder order_;
  std::int64_t n_ = 0, e_ = 0, halo_ = 0;
  int cur_ = 0;                    // which buffer holds step n
  AlignedVector<float> xv_[2];     // [n][8] x, y, z, 0, vx, vy, vz, 0 (steps n and n+1)
  AlignedVector<float> lv_[2];     // [padded e] Voigt lengths, m (steps n and n+1)
  AlignedVector<float> fext_;      // [n][4] loads, N
  std::vector<std::uint32_t> loaded_{kNoVertex};  // GeneralArgs::loaded
  AlignedVector<float> hm_, rest_, coef_[3];
  AlignedVector<std::int32_t> ea_, eb_, endSlot_, inSlot_;  // endSlot: push; inSlot: pull
  std::vector<std::uint32_t> inBegin_;                      // [n + 1] pull: GeneralArgs::inBegin
  std::vector<VertexQuad> quad_;                            // pull: GeneralArgs::quad
  AlignedVector<std::int32_t> quadSlot_;                    // pull: GeneralArgs::quadSlot
  bool pull_ = false;                                       // GeneralArgs::pull
  Coefficients coefConst_;
  std::optional<FamilyEdges> family_;  // the other element families (scalar per-edge law in the sweep)
  bool loadsActive_ = false;
  std::vector<std::int64_t> vertexCut_;
  std::int64_t sumSize_ = kBlock, forceSize_ = kBlock, forceMirror_ = kBlock;
  std::vector<ThreadScratch> sums_, forces_;         // per thread: [sumSize][4] (push), [forceSize + forceMirror][4], N
  std::vector<std::vector<std::int32_t>> haloEdge_;  // per thread: GeneralArgs::haloEdge
};

}  // namespace

std::unique_ptr<Engine> makeGeneralEngine(const Model& model, const FastOptions& options, const KernelTable* table) {
  return std::make_unique<GeneralEngine>(model, options, table);
}

}  // namespace rheo::fast
