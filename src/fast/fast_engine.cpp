// The fast engine (docs/fast-engine.md): float32 SoA storage, SIMD kernels
// chosen at run time, a persistent thread pool, no atomics in the step.
//
// Lattice path, per step and per thread (range [begin, end) of vertices):
// one sweep computes every edge slot of each vector of start vertices and,
// right after, the mass pass of that vector, which gathers end-vertex forces
// from a small ring of recent edge forces at the classes' fixed offsets. The
// halo below `begin` is recomputed by the thread itself, so threads meet
// only once per step (one barrier); state is double-buffered (n -> n+1).
//
// General path, per step: edge pass over edge ranges (forces stored per
// edge), barrier, mass pass over vertex ranges (CSR gather), barrier.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "engines/builtin.hpp"
#include "fast/kernels.hpp"
#include "fast/layout.hpp"
#include "fast/thread_pool.hpp"
#include "rheo/fast_engine.hpp"

namespace rheo {
namespace fast {
namespace {

std::int64_t roundUp(std::int64_t x, std::int64_t m) { return (x + m - 1) / m * m; }

/// |d|^2 in float, in the kernels' order (so a collapse is found where they found it).
float squaredLength(float dx, float dy, float dz) { return dx * dx + dy * dy + dz * dz; }

std::uint64_t bitsOf(float f) {
  std::uint32_t u = 0;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

/// Splits [0, total) into `parts` ranges of whole blocks, weights `weight(block)`.
std::vector<std::int64_t> splitBlocks(std::int64_t total, int parts) {
  const std::int64_t blocks = (total + kBlock - 1) / kBlock;
  std::vector<std::int64_t> cut(static_cast<std::size_t>(parts) + 1);
  for (int p = 0; p <= parts; ++p) cut[static_cast<std::size_t>(p)] = blocks * p / parts * kBlock;
  return cut;
}

bool uniformMaterial(std::span<const Material> m) {
  return std::all_of(m.begin(), m.end(), [&](const Material& x) { return x == m[0]; });
}

Coefficients toFloat(const Material& mat) {
  const EdgeCoefficients<double> k = edgeCoefficients(mat);
  return {static_cast<float>(k.a), static_cast<float>(k.b), static_cast<float>(k.c2)};
}

/// What the engines of both paths share: the model, loads and tools, the
/// pool, blow-ups.
class FastEngineBase : public Engine {
 public:
  FastEngineBase(const Model& model, const FastOptions& options, const KernelTable* table)
      : model_(model), table_(table), approxSqrt_(options.approxSqrt), pool_(options.threads), barrier_(pool_.size()),
        bad_(static_cast<std::size_t>(pool_.size())), tools_(model), loadForce_(model.vertexCount()) {}

  std::string_view name() const override { return "fast"; }
  std::int64_t stepIndex() const override { return step_; }
  ToolSet* tools() override { return &tools_; }

  Status setMaterials(std::span<const Material> material) override {
    if (auto s = checkMaterials(model_, material); !s) return s;
    storeMaterials(material);
    return okStatus();
  }

  std::optional<BlowUp> advance(std::int64_t steps) override {
    if (steps <= 0) return std::nullopt;
    blowUp_.reset();
    stop_ = false;
    updateLoads();
    pool_.run([&](int t) { runSteps(t, steps); });
    return blowUp_;
  }

 protected:
  /// One thread's share of `steps` steps.
  virtual void runSteps(int thread, std::int64_t steps) = 0;
  /// Writes the loads of the current step (model vertex ids, N) into storage;
  /// `active` false: no load acts.
  virtual void storeLoads(const std::vector<Vec3>& force, bool active) = 0;
  /// Writes one vertex's load (model id, N); the loads must be active.
  virtual void storeVertexLoad(std::uint32_t vertex, const Vec3& force) = 0;
  /// Reads x and v (SI) of model vertices from the current state.
  virtual void readVertices(std::span<const std::uint32_t> ids, std::span<Vec3> x, std::span<Vec3> v) const = 0;
  /// Stores per-edge materials ([n_e], checked) as the kernels' coefficients.
  virtual void storeMaterials(std::span<const Material> material) = 0;
  /// The first non-finite value of the state just computed (reference order:
  /// Voigt lengths by edge, then positions and velocities by vertex).
  virtual BlowUp locateBlowUp() = 0;

  bool& badFlag(int thread) { return bad_[static_cast<std::size_t>(thread)].value; }

  /// Barrier at the end of a step; the last thread decides whether to stop,
  /// counts the step and prepares the next one's loads.
  template <class Commit>
  void endStep(int thread, bool bad, Commit&& commit) {
    badFlag(thread) = bad;
    barrier_.arriveAndWait([&] {
      bool any = false;
      for (int t = 0; t < pool_.size(); ++t) any = any || badFlag(t);
      commit();
      if (any) {
        blowUp_ = locateBlowUp();
        blowUp_->step = step_;
        stop_ = true;
        return;
      }
      ++step_;
      updateLoads();
    });
  }

  /// Prepares the external forces of the current step: recomputes the load
  /// vector when the set of active loads changes, then adds the tools' forces
  /// of this step on the vertices they touch (undoing the last step's).
  void updateLoads() {
    const double t = model_.timeAt(step_);
    bool same = loadsKnown_ && activeLoads_.size() == model_.loads.size();
    activeLoads_.resize(model_.loads.size());
    for (std::size_t i = 0; i < activeLoads_.size(); ++i) {
      const std::uint8_t on = model_.loads[i].activeAt(t) ? 1 : 0;
      same = same && activeLoads_[i] == on;
      activeLoads_[i] = on;
    }
    const bool tools = !tools_.empty();
    if (!same || tools != toolsStored_) {
      loadsKnown_ = true;
      toolsStored_ = tools;
      touched_.clear();
      const std::vector<std::uint8_t>& active = activeLoads_;
      std::fill(loadForce_.begin(), loadForce_.end(), Vec3{});
      accumulateLoads(model_, t, loadForce_);
      storeLoads(loadForce_, tools || std::find(active.begin(), active.end(), 1) != active.end());
    }
    if (!tools) return;
    for (std::uint32_t v : touched_) storeVertexLoad(v, loadForce_[v]);
    touched_.clear();
    for (const VertexForce& f : tools_.evaluate(t, reader_)) {
      storeVertexLoad(f.vertex, loadForce_[f.vertex] + f.force);
      touched_.push_back(f.vertex);
    }
  }

  void forgetLoads() { loadsKnown_ = false; }

  const Model& model_;
  const KernelTable* table_;
  bool approxSqrt_;
  ThreadPool pool_;
  SpinBarrier barrier_;
  struct alignas(64) Flag {
    bool value = false;
  };
  std::vector<Flag> bad_;  // per thread, one cache line apart
  std::int64_t step_ = 0;
  bool stop_ = false;
  std::optional<BlowUp> blowUp_;

 private:
  ToolSet tools_;
  const VertexReader reader_ = [this](std::span<const std::uint32_t> ids, std::span<Vec3> x, std::span<Vec3> v) {
    readVertices(ids, x, v);
  };
  std::vector<Vec3> loadForce_;            // [n_m] N, the active loads
  std::vector<std::uint8_t> activeLoads_;  // [n_loads] 1 = acts at this step
  std::vector<std::uint32_t> touched_;     // vertices holding a tool force
  bool loadsKnown_ = false;
  bool toolsStored_ = false;               // storage holds loads with tools on
};

// ---------------------------------------------------------------------------
// Lattice path.

class LatticeEngine final : public FastEngineBase {
 public:
  LatticeEngine(const Model& model, const FastOptions& options, const KernelTable* table, LatticeClasses classes)
      : FastEngineBase(model, options, table), cls_(std::move(classes)) {
    n_ = static_cast<std::int64_t>(model.vertexCount());
    halo_ = roundUp(std::max<std::int64_t>(cls_.maxOffset, 1), kBlock);
    padded_ = halo_ + roundUp(n_, kBlock) + halo_ + kBlock;
    // A ring per class, just long enough for its offset: the in-plane classes
    // need a few vectors, only those crossing layers a whole layer.
    for (int c = 0; c < cls_.classes; ++c) {
      std::int64_t size = kBlock;
      while (size < cls_.offset[c] + kBlock) size *= 2;
      ringStart_[c] = ringFloats_;
      ringSize_[c] = size;
      ringFloats_ += 3 * (size + kBlock);
    }
    auto sz = static_cast<std::size_t>(padded_);
    for (int b = 0; b < 2; ++b)
      for (int c = 0; c < 3; ++c) {
        x_[b][c].assign(sz, 0.0f);
        v_[b][c].assign(sz, 0.0f);
      }
    for (int c = 0; c < 3; ++c) fext_[c].assign(sz, 0.0f);
    hm_.assign(sz, 0.0f);
    mask_.assign(sz, 0u);
    for (std::int64_t i = 0; i < n_; ++i) {
      const auto u = static_cast<std::size_t>(i);
      hm_[idx(i)] = model.fixed[u] ? 0.0f : static_cast<float>(model.step / model.mass[u]);
      mask_[idx(i)] = cls_.mask[u];
    }
    for (int c = 0; c < cls_.classes; ++c)
      for (int b = 0; b < 2; ++b) lv_[b][c].assign(sz, 0.0f);
    setupRest();
    storeMaterials(model.material);
    const auto cut = splitBlocks(n_, pool_.size());
    ranges_.assign(cut.begin(), cut.end());
    ring_.resize(static_cast<std::size_t>(pool_.size()));
    for (auto& r : ring_) r.assign(static_cast<std::size_t>(ringFloats_), 0.0f);
    setState(restState(model));
  }

  void setState(const State& s) override {
    for (std::int64_t i = 0; i < n_; ++i) {
      const auto u = static_cast<std::size_t>(i);
      for (int c = 0; c < 3; ++c) {
        x_[cur_][c][idx(i)] = static_cast<float>(s.x[u][static_cast<std::size_t>(c)]);
        v_[cur_][c][idx(i)] = static_cast<float>(s.v[u][static_cast<std::size_t>(c)]);
      }
    }
    for (std::size_t k = 0; k < model_.edgeCount(); ++k) lvAt(cur_, k) = static_cast<float>(s.lv[k]);
    step_ = s.stepIndex;
    forgetLoads();
  }

  void getState(State& s) const override {
    s.x.resize(static_cast<std::size_t>(n_));
    s.v.resize(static_cast<std::size_t>(n_));
    s.lv.resize(model_.edgeCount());
    for (std::int64_t i = 0; i < n_; ++i)
      for (int c = 0; c < 3; ++c) {
        s.x[static_cast<std::size_t>(i)][static_cast<std::size_t>(c)] = x_[cur_][c][idx(i)];
        s.v[static_cast<std::size_t>(i)][static_cast<std::size_t>(c)] = v_[cur_][c][idx(i)];
      }
    for (std::size_t k = 0; k < model_.edgeCount(); ++k) s.lv[k] = lvAt(cur_, k);
    s.stepIndex = step_;
  }

  std::uint64_t stateHash() const override {
    StateHasher h;
    for (int c = 0; c < 3; ++c)
      for (std::int64_t i = 0; i < n_; ++i) h.add(bitsOf(x_[cur_][c][idx(i)]));
    for (int c = 0; c < 3; ++c)
      for (std::int64_t i = 0; i < n_; ++i) h.add(bitsOf(v_[cur_][c][idx(i)]));
    for (std::size_t k = 0; k < model_.edgeCount(); ++k) h.add(bitsOf(lvAt(cur_, k)));
    return h.value();
  }

  std::vector<std::string> report() const override {
    return {"fast engine: lattice path (" + std::to_string(cls_.classes) + " edge classes at fixed offsets), " +
            table_->target + (approxSqrt_ ? ", approximate rsqrt" : "") + ", " + std::to_string(pool_.size()) +
            " thread(s)"};
  }

 protected:
  void runSteps(int thread, std::int64_t steps) override {
    const std::int64_t begin = ranges_[static_cast<std::size_t>(thread)];
    const std::int64_t end = ranges_[static_cast<std::size_t>(thread) + 1];
    LatticeArgs a[2] = {args(0), args(1)};  // loads do not change while the threads run,
    for (std::int64_t s = 0; s < steps && !stop_; ++s) {  // except their on/off, re-read per step
      LatticeArgs& now = a[cur_];
      for (int c = 0; c < 3; ++c) now.fext[c] = loadsActive_ ? fext_[c].data() : nullptr;
      now.ring = ring_[static_cast<std::size_t>(thread)].data();
      const bool bad = begin < end && table_->latticeStep(now, begin, end);
      endStep(thread, bad, [&] { cur_ ^= 1; });
    }
  }

  void storeLoads(const std::vector<Vec3>& force, bool active) override {
    loadsActive_ = active;
    for (std::int64_t i = 0; i < n_; ++i) storeVertexLoad(static_cast<std::uint32_t>(i), force[static_cast<std::size_t>(i)]);
  }

  void storeVertexLoad(std::uint32_t vertex, const Vec3& force) override {
    for (int c = 0; c < 3; ++c) fext_[c][idx(vertex)] = static_cast<float>(force[static_cast<std::size_t>(c)]);
  }

  void readVertices(std::span<const std::uint32_t> ids, std::span<Vec3> x, std::span<Vec3> v) const override {
    for (std::size_t k = 0; k < ids.size(); ++k)
      for (int c = 0; c < 3; ++c) {
        x[k][static_cast<std::size_t>(c)] = x_[cur_][c][idx(ids[k])];
        v[k][static_cast<std::size_t>(c)] = v_[cur_][c][idx(ids[k])];
      }
  }

  BlowUp locateBlowUp() override {
    // Called after the buffers were swapped: the new state is cur_, the old
    // one cur_ ^ 1. A collapsed edge is reported on the old state, which
    // then stays current (as the reference does: it stops before updating).
    for (std::size_t k = 0; k < model_.edgeCount(); ++k) {
      const Edge& e = model_.mesh.edges[k];
      const int old = cur_ ^ 1;
      const float r2 = squaredLength(x_[old][0][idx(e.b)] - x_[old][0][idx(e.a)], x_[old][1][idx(e.b)] - x_[old][1][idx(e.a)],
                                     x_[old][2][idx(e.b)] - x_[old][2][idx(e.a)]);
      if (!(r2 > 0.0f && std::isfinite(r2))) {
        cur_ ^= 1;
        return BlowUp{0, static_cast<std::uint32_t>(k), true, "edge length zero or not finite"};
      }
    }
    for (std::size_t k = 0; k < model_.edgeCount(); ++k)
      if (!std::isfinite(lvAt(cur_, k))) return BlowUp{0, static_cast<std::uint32_t>(k), true, "Voigt length not finite"};
    for (std::int64_t i = 0; i < n_; ++i) {
      const auto id = static_cast<std::uint32_t>(i);
      if (model_.fixed[static_cast<std::size_t>(i)]) continue;
      for (int c = 0; c < 3; ++c)
        if (!std::isfinite(x_[cur_][c][idx(i)])) return BlowUp{0, id, false, "position not finite"};
      for (int c = 0; c < 3; ++c)
        if (!std::isfinite(v_[cur_][c][idx(i)])) return BlowUp{0, id, false, "velocity not finite"};
    }
    return BlowUp{0, 0, false, "value not finite"};
  }

 private:
  std::size_t idx(std::int64_t vertex) const { return static_cast<std::size_t>(vertex + halo_); }
  float& lvAt(int b, std::size_t k) { return lv_[b][cls_.edgeClass[k]][idx(model_.mesh.edges[k].a)]; }
  float lvAt(int b, std::size_t k) const { return lv_[b][cls_.edgeClass[k]][idx(model_.mesh.edges[k].a)]; }

  void setupRest() {
    const auto sz = static_cast<std::size_t>(padded_);
    for (int c = 0; c < cls_.classes; ++c) {
      restConst_[c] = -1.0f;
      restUniform_[c] = true;
    }
    for (std::size_t k = 0; k < model_.edgeCount(); ++k) {
      const int c = cls_.edgeClass[k];
      const auto L = static_cast<float>(model_.restLength[k]);
      if (restConst_[c] < 0.0f) restConst_[c] = L;
      restUniform_[c] = restUniform_[c] && restConst_[c] == L;
    }
    for (int c = 0; c < cls_.classes; ++c)
      if (!restUniform_[c]) rest_[c].assign(sz, 1.0f);
    for (std::size_t k = 0; k < model_.edgeCount(); ++k) {
      const int c = cls_.edgeClass[k];
      if (!restUniform_[c]) rest_[c][idx(model_.mesh.edges[k].a)] = static_cast<float>(model_.restLength[k]);
    }
  }

  /// One constant when every edge has the same material, else slots by class.
  void storeMaterials(std::span<const Material> material) override {
    const bool uniform = uniformMaterial(material);
    if (!material.empty()) coefConst_ = toFloat(material[0]);
    for (int c = 0; c < cls_.classes; ++c)
      for (auto& arr : coef_[c]) {
        if (uniform) arr.clear();
        else arr.assign(static_cast<std::size_t>(padded_), 0.0f);
      }
    if (uniform) return;
    for (std::size_t k = 0; k < material.size(); ++k) {
      const int c = cls_.edgeClass[k];
      const std::size_t i = idx(model_.mesh.edges[k].a);
      const Coefficients q = toFloat(material[k]);
      coef_[c][0][i] = q.a;
      coef_[c][1][i] = q.b;
      coef_[c][2][i] = q.c2;
    }
  }

  LatticeArgs args(int b) {
    LatticeArgs a;
    a.pad = halo_;
    a.halo = halo_;
    a.classes = cls_.classes;
    for (int c = 0; c < 3; ++c) {
      a.x[c] = x_[b][c].data();
      a.v[c] = v_[b][c].data();
      a.xOut[c] = x_[b ^ 1][c].data();
      a.vOut[c] = v_[b ^ 1][c].data();
      a.fext[c] = loadsActive_ ? fext_[c].data() : nullptr;
    }
    a.hm = hm_.data();
    a.mask = mask_.data();
    for (int c = 0; c < cls_.classes; ++c) {
      a.offset[c] = cls_.offset[c];
      a.lvIn[c] = lv_[b][c].data();
      a.lvOut[c] = lv_[b ^ 1][c].data();
      a.rest[c] = restUniform_[c] ? nullptr : rest_[c].data();
      a.restConst[c] = restConst_[c];
      for (int q = 0; q < 3; ++q) a.coef[c][q] = coef_[c][q].empty() ? nullptr : coef_[c][q].data();
    }
    a.coefConst = coefConst_;
    a.h = static_cast<float>(model_.step);
    a.symplectic = model_.integrator == Integrator::Symplectic;
    a.approxSqrt = approxSqrt_;
    // Stream the new state past the caches when it cannot stay in them anyway
    // (more than 2 MB written per step: the L2 of both cores).
    a.stream = static_cast<double>(n_) * (24.0 + 4.0 * cls_.classes) > 2.0 * 1024 * 1024;
    for (int c = 0; c < cls_.classes; ++c) {
      a.ringStart[c] = ringStart_[c];
      a.ringSize[c] = ringSize_[c];
    }
    return a;
  }

  LatticeClasses cls_;
  std::int64_t n_ = 0, halo_ = 0, padded_ = 0, ringFloats_ = 0;
  std::int64_t ringStart_[kMaxClasses] = {}, ringSize_[kMaxClasses] = {};
  int cur_ = 0;  // which of the double buffers holds step n
  AlignedVector<float> x_[2][3], v_[2][3], fext_[3], hm_;
  AlignedVector<std::uint32_t> mask_;
  AlignedVector<float> lv_[2][kMaxClasses], rest_[kMaxClasses], coef_[kMaxClasses][3];
  float restConst_[kMaxClasses] = {};
  bool restUniform_[kMaxClasses] = {};
  Coefficients coefConst_;
  bool loadsActive_ = false;
  std::vector<std::int64_t> ranges_;
  std::vector<AlignedVector<float>> ring_;
};

// ---------------------------------------------------------------------------
// General path.

class GeneralEngine final : public FastEngineBase {
 public:
  GeneralEngine(const Model& model, const FastOptions& options, const KernelTable* table)
      : FastEngineBase(model, options, table), order_(generalOrder(model.mesh)) {
    n_ = static_cast<std::int64_t>(model.vertexCount());
    e_ = static_cast<std::int64_t>(model.edgeCount());
    const auto nv = static_cast<std::size_t>(n_);
    const auto ne = static_cast<std::size_t>(roundUp(std::max<std::int64_t>(e_, 1), kBlock));
    xv_.assign(8 * nv, 0.0f);
    fext_.assign(4 * nv, 0.0f);
    force_.assign(4 * ne, 0.0f);
    hm_.assign(nv, 0.0f);
    for (std::size_t i = 0; i < static_cast<std::size_t>(n_); ++i) {
      const std::uint32_t m = order_.oldId[i];
      hm_[i] = model.fixed[m] ? 0.0f : static_cast<float>(model.step / model.mass[m]);
    }
    ea_.assign(ne, 0);
    eb_.assign(ne, 0);
    lv_.assign(ne, 0.0f);
    rest_.assign(ne, 1.0f);
    for (std::size_t k = 0; k < static_cast<std::size_t>(e_); ++k) {
      ea_[k] = order_.ea[k];
      eb_[k] = order_.eb[k];
      rest_[k] = static_cast<float>(model.restLength[order_.modelEdge[k]]);
    }
    storeMaterials(model.material);
    edgeCut_ = splitBlocks(e_, pool_.size());
    // Vertex ranges balanced by incidence count (the mass pass's work); cut
    // on multiples of 16 vertices so no two threads write one cache line.
    vertexCut_.assign(static_cast<std::size_t>(pool_.size()) + 1, n_);
    vertexCut_[0] = 0;
    const double total = static_cast<double>(order_.incBegin.back()) + static_cast<double>(n_);
    for (int t = 1, v = 0; t < pool_.size(); ++t) {
      const double want = total * t / pool_.size();
      while (v < n_ && static_cast<double>(order_.incBegin[static_cast<std::size_t>(v)]) + v < want) v += 16;
      vertexCut_[static_cast<std::size_t>(t)] = std::min<std::int64_t>(v, n_);
    }
    setState(restState(model));
  }

  void setState(const State& s) override {
    for (std::size_t i = 0; i < static_cast<std::size_t>(n_); ++i) {
      const std::uint32_t m = order_.oldId[i];
      for (std::size_t c = 0; c < 3; ++c) {
        xv_[8 * i + c] = static_cast<float>(s.x[m][c]);
        xv_[8 * i + 4 + c] = static_cast<float>(s.v[m][c]);
      }
    }
    for (std::size_t k = 0; k < static_cast<std::size_t>(e_); ++k) lv_[k] = static_cast<float>(s.lv[order_.modelEdge[k]]);
    step_ = s.stepIndex;
    forgetLoads();
  }

  void getState(State& s) const override {
    s.x.resize(static_cast<std::size_t>(n_));
    s.v.resize(static_cast<std::size_t>(n_));
    s.lv.resize(static_cast<std::size_t>(e_));
    for (std::size_t i = 0; i < static_cast<std::size_t>(n_); ++i) {
      const std::uint32_t m = order_.oldId[i];
      for (std::size_t c = 0; c < 3; ++c) {
        s.x[m][c] = xv_[8 * i + c];
        s.v[m][c] = xv_[8 * i + 4 + c];
      }
    }
    for (std::size_t k = 0; k < static_cast<std::size_t>(e_); ++k) s.lv[order_.modelEdge[k]] = lv_[k];
    s.stepIndex = step_;
  }

  std::uint64_t stateHash() const override {
    StateHasher h;  // in model order, like the lattice path
    for (std::size_t c = 0; c < 3; ++c)
      for (std::size_t i = 0; i < static_cast<std::size_t>(n_); ++i) h.add(bitsOf(xv_[8 * order_.newId[i] + c]));
    for (std::size_t c = 0; c < 3; ++c)
      for (std::size_t i = 0; i < static_cast<std::size_t>(n_); ++i) h.add(bitsOf(xv_[8 * order_.newId[i] + 4 + c]));
    std::vector<float> lv(static_cast<std::size_t>(e_));
    for (std::size_t k = 0; k < lv.size(); ++k) lv[order_.modelEdge[k]] = lv_[k];
    for (float l : lv) h.add(bitsOf(l));
    return h.value();
  }

  std::vector<std::string> report() const override {
    return {std::string("fast engine: general path (RCM order, 32-byte vertex records, CSR gather), ") + table_->target +
            (approxSqrt_ ? ", approximate rsqrt" : "") + ", " + std::to_string(pool_.size()) + " thread(s)"};
  }

 protected:
  void runSteps(int thread, std::int64_t steps) override {
    const auto t = static_cast<std::size_t>(thread);
    for (std::int64_t s = 0; s < steps && !stop_; ++s) {
      const GeneralArgs a = args();
      badFlag(thread) = table_->generalEdges(a, edgeCut_[t], edgeCut_[t + 1]);
      barrier_.arriveAndWait([&] {
        for (int p = 0; p < pool_.size(); ++p)
          if (badFlag(p)) {
            blowUp_ = locateEdgeBlowUp();
            blowUp_->step = step_;
            stop_ = true;
          }
      });
      if (stop_) break;
      const bool badMasses = table_->generalMasses(a, vertexCut_[t], vertexCut_[t + 1]);
      endStep(thread, badMasses, [] {});
    }
  }

  void storeLoads(const std::vector<Vec3>& force, bool active) override {
    loadsActive_ = active;
    for (std::size_t i = 0; i < static_cast<std::size_t>(n_); ++i)
      for (std::size_t c = 0; c < 3; ++c) fext_[4 * i + c] = static_cast<float>(force[order_.oldId[i]][c]);
  }

  void storeVertexLoad(std::uint32_t vertex, const Vec3& force) override {
    const std::size_t i = order_.newId[vertex];
    for (std::size_t c = 0; c < 3; ++c) fext_[4 * i + c] = static_cast<float>(force[c]);
  }

  void readVertices(std::span<const std::uint32_t> ids, std::span<Vec3> x, std::span<Vec3> v) const override {
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const std::size_t i = order_.newId[ids[k]];
      for (std::size_t c = 0; c < 3; ++c) {
        x[k][c] = xv_[8 * i + c];
        v[k][c] = xv_[8 * i + 4 + c];
      }
    }
  }

  void storeMaterials(std::span<const Material> material) override {
    const auto ne = force_.size() / 4;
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

  /// After the edge pass: the first collapsed edge, else the first edge whose
  /// new Voigt length is not finite (positions are still those of step n).
  BlowUp locateEdgeBlowUp() const {
    for (std::size_t k = 0; k < model_.edgeCount(); ++k) {
      const Edge& e = model_.mesh.edges[k];
      const std::uint32_t a = order_.newId[e.a], b = order_.newId[e.b];
      const float r2 = squaredLength(xv_[8 * b] - xv_[8 * a], xv_[8 * b + 1] - xv_[8 * a + 1], xv_[8 * b + 2] - xv_[8 * a + 2]);
      if (!(r2 > 0.0f && std::isfinite(r2)))
        return BlowUp{0, static_cast<std::uint32_t>(k), true, "edge length zero or not finite"};
    }
    return locateValues();
  }

  BlowUp locateBlowUp() override { return locateValues(); }

  BlowUp locateValues() const {
    std::vector<float> lv(static_cast<std::size_t>(e_));
    for (std::size_t k = 0; k < lv.size(); ++k) lv[order_.modelEdge[k]] = lv_[k];
    for (std::size_t k = 0; k < lv.size(); ++k)
      if (!std::isfinite(lv[k])) return BlowUp{0, static_cast<std::uint32_t>(k), true, "Voigt length not finite"};
    for (std::size_t m = 0; m < static_cast<std::size_t>(n_); ++m) {
      if (model_.fixed[m]) continue;
      const std::uint32_t i = order_.newId[m];
      for (std::size_t c = 0; c < 3; ++c)
        if (!std::isfinite(xv_[8 * i + c])) return BlowUp{0, static_cast<std::uint32_t>(m), false, "position not finite"};
      for (std::size_t c = 0; c < 3; ++c)
        if (!std::isfinite(xv_[8 * i + 4 + c])) return BlowUp{0, static_cast<std::uint32_t>(m), false, "velocity not finite"};
    }
    return BlowUp{0, 0, false, "value not finite"};
  }

 private:
  GeneralArgs args() {
    GeneralArgs a;
    a.xv = xv_.data();
    a.fext = loadsActive_ ? fext_.data() : nullptr;
    a.force = force_.data();
    for (int c = 0; c < 3; ++c) a.coef[c] = coef_[c].empty() ? nullptr : coef_[c].data();
    a.hm = hm_.data();
    a.ea = ea_.data();
    a.eb = eb_.data();
    a.edges = e_;
    a.lv = lv_.data();
    a.rest = rest_.data();
    a.coefConst = coefConst_;
    a.incBegin = order_.incBegin.data();
    a.incSplit = order_.incSplit.data();
    a.inc = order_.inc.data();
    a.h = static_cast<float>(model_.step);
    a.symplectic = model_.integrator == Integrator::Symplectic;
    a.approxSqrt = approxSqrt_;
    return a;
  }

  GeneralOrder order_;
  std::int64_t n_ = 0, e_ = 0;
  AlignedVector<float> xv_;     // [n][8] x, y, z, 0, vx, vy, vz, 0
  AlignedVector<float> fext_;   // [n][4] loads, N
  AlignedVector<float> force_;  // [padded e][4] f e per edge, N
  AlignedVector<float> hm_, lv_, rest_, coef_[3];
  AlignedVector<std::int32_t> ea_, eb_;
  Coefficients coefConst_;
  bool loadsActive_ = false;
  std::vector<std::int64_t> edgeCut_, vertexCut_;
};

}  // namespace
}  // namespace fast

Result<FastOptions> fastOptionsFrom(const EngineConfig& config) {
  FastOptions o;
  o.threads = config.threads;
  if (config.section == nullptr) return o;
  const ConfigSection& s = *config.section;
  auto path = s.string("path", "auto");
  if (!path) return path.error();
  if (*path == "auto") {
    o.path = FastPath::Auto;
  } else if (*path == "lattice") {
    o.path = FastPath::Lattice;
  } else if (*path == "general") {
    o.path = FastPath::General;
  } else {
    return Error{s.where("path") + ": must be \"auto\", \"lattice\" or \"general\", got \"" + *path + "\""};
  }
  auto target = s.string("target", "");
  if (!target) return target.error();
  o.target = *target;
  auto sqrtMode = s.string("sqrt", "exact");
  if (!sqrtMode) return sqrtMode.error();
  if (*sqrtMode != "exact" && *sqrtMode != "approx")
    return Error{s.where("sqrt") + ": must be \"exact\" or \"approx\", got \"" + *sqrtMode + "\""};
  o.approxSqrt = *sqrtMode == "approx";
  if (auto st = s.checkAllUsed(); !st) return st.error();
  if (!o.target.empty() && fast::kernelTable(o.target.c_str()) == nullptr) {
    std::string known;
    for (const std::string& t : fastSupportedTargets()) known += (known.empty() ? "" : ", ") + t;
    return Error{s.where("target") + ": SIMD target \"" + o.target + "\" is not available here (available: " + known +
                 ")"};
  }
  return o;
}

Result<std::unique_ptr<Engine>> makeFastEngine(const Model& model, const FastOptions& options) {
  if (options.threads < 1) return Error{"fast engine: threads must be >= 1, got " + std::to_string(options.threads)};
  const fast::KernelTable* table = fast::kernelTable(options.target.c_str());
  if (table == nullptr) return Error{"fast engine: SIMD target \"" + options.target + "\" is not available here"};
  if (options.path != FastPath::General) {
    if (auto classes = fast::latticeClasses(model.mesh))
      return std::unique_ptr<Engine>(new fast::LatticeEngine(model, options, table, std::move(*classes)));
    if (options.path == FastPath::Lattice)
      return Error{"fast engine: path \"lattice\" needs a generated box lattice; this mesh is not one"};
  }
  return std::unique_ptr<Engine>(new fast::GeneralEngine(model, options, table));
}

std::vector<std::string> fastSupportedTargets() {
  std::vector<std::string> out;
  for (const char* name : {"AVX3_ZEN4", "AVX3_DL", "AVX3", "AVX2", "SSE4", "SSSE3", "EMU128", "SCALAR"})
    if (fast::kernelTable(name) != nullptr) out.emplace_back(name);
  return out;
}

void registerFastEngine() {
  registerEngine("fast", "float32 SIMD (Highway, runtime dispatch), thread pool, lattice fast path",
                 [](const Model& model, const EngineConfig& config) -> Result<std::unique_ptr<Engine>> {
                   auto options = fastOptionsFrom(config);
                   if (!options) return options.error();
                   return makeFastEngine(model, *options);
                 });
}

}  // namespace rheo
