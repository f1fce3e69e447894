// The fast engine's general path (docs/fast-engine.md), for every mesh: per
// step, an edge pass over edge ranges (forces stored per edge), barrier, a
// mass pass over vertex ranges (CSR gather), barrier. Vertices are stored in
// RCM order as 32-byte records.
#include <algorithm>
#include <cmath>

#include "fast/engine_base.hpp"
#include "fast/family_edges.hpp"

namespace rheo::fast {
namespace {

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
    if (model.family != Family::ThreeElement) family_.emplace(model, order_.modelEdge);
    else storeMaterials(model.material);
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
    if (family_) {
      const auto nq = static_cast<std::size_t>(family_->nq);
      for (std::size_t k = 0; k < static_cast<std::size_t>(e_); ++k)
        for (std::size_t j = 0; j < nq; ++j) {  // a State without internal variables: at rest
          const std::size_t i = order_.modelEdge[k] * nq + j;
          family_->q[k * nq + j] = i < s.q.size() ? static_cast<float>(s.q[i]) : 0.0f;
        }
    }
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
    s.q = modelOrderQ();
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
    for (double q : modelOrderQ()) h.add(bitsOf(static_cast<float>(q)));
    return h.value();
  }

  std::vector<std::string> report() const override {
    const std::string law = family_ ? ", scalar per-edge " + std::string(familyInfo(family_->family).name) + " law" : "";
    return {std::string("fast engine: general path (RCM order, 32-byte vertex records, CSR gather), ") + table_->target + law +
            (approxSqrt_ ? ", approximate rsqrt" : "") + ", " + std::to_string(pool_.size()) + " thread(s)"};
  }

 protected:
  void runSteps(int thread, std::int64_t steps) override {
    const auto t = static_cast<std::size_t>(thread);
    for (std::int64_t s = 0; s < steps && !stop_; ++s) {
      const GeneralArgs a = args();
      badFlag(thread) = family_ ? familyEdgePass(a, *family_, edgeCut_[t], edgeCut_[t + 1])
                                : table_->generalEdges(a, edgeCut_[t], edgeCut_[t + 1]);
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
    if (family_) {
      const std::vector<double> q = modelOrderQ();
      const auto nq = static_cast<std::size_t>(family_->nq);
      for (std::size_t j = 0; j < q.size(); ++j)
        if (!std::isfinite(q[j])) return BlowUp{0, static_cast<std::uint32_t>(j / nq), true, "internal variable not finite"};
    }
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
  /// The internal variables ([n_e][nq], model edge order) of the families; empty for three-element.
  std::vector<double> modelOrderQ() const {
    if (!family_) return {};
    const auto nq = static_cast<std::size_t>(family_->nq);
    std::vector<double> q(static_cast<std::size_t>(e_) * nq);
    for (std::size_t k = 0; k < static_cast<std::size_t>(e_); ++k)
      for (std::size_t j = 0; j < nq; ++j) q[order_.modelEdge[k] * nq + j] = family_->q[k * nq + j];
    return q;
  }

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
  std::optional<FamilyEdges> family_;  // the other element families (scalar per-edge path)
  bool loadsActive_ = false;
  std::vector<std::int64_t> edgeCut_, vertexCut_;
};

}  // namespace

std::unique_ptr<Engine> makeGeneralEngine(const Model& model, const FastOptions& options, const KernelTable* table) {
  return std::make_unique<GeneralEngine>(model, options, table);
}

}  // namespace rheo::fast
