// The fast engine's per-edge path for the element families (family_edges.hpp).
#include "fast/family_edges.hpp"

#include <algorithm>
#include <cmath>

#include "fast/engine_base.hpp"
#include "rheo/element_law.hpp"

namespace rheo::fast {

FamilyEdges::FamilyEdges(const Model& model, std::span<const std::uint32_t> modelEdge)
    : family(model.family), nq(internalCount(model)) {
  const std::size_t ne = modelEdge.size();
  param.assign(ne * kMaxElementParams, 0.0f);
  q.assign(ne * static_cast<std::size_t>(nq), 0.0f);
  for (std::size_t k = 0; k < ne; ++k)
    for (std::size_t j = 0; j < kMaxElementParams; ++j)
      param[k * kMaxElementParams + j] = static_cast<float>(model.elementParams[modelEdge[k]][j]);
}

bool familyEdgePass(const GeneralArgs& a, FamilyEdges& f, std::int64_t e0, std::int64_t e1) {
  bool bad = false;
  const auto nq = static_cast<std::size_t>(f.nq);
  for (std::int64_t e = e0; e < std::min(e1, a.edges); ++e) {
    const auto k = static_cast<std::size_t>(e);
    const float* xa = a.xv + 8 * static_cast<std::size_t>(a.ea[k]);
    const float* xb = a.xv + 8 * static_cast<std::size_t>(a.eb[k]);
    const float dx = xb[0] - xa[0], dy = xb[1] - xa[1], dz = xb[2] - xa[2];  // (1)
    const float r2 = squaredLength(dx, dy, dz);
    if (!(r2 > 0.0f && std::isfinite(r2))) {
      bad = true;
      continue;
    }
    const float length = std::sqrt(r2), inv = 1.0f / length;                  // (3)
    const float ex = dx * inv, ey = dy * inv, ez = dz * inv;                   // (4) e
    const float dldt = ex * (xb[4] - xa[4]) + ey * (xb[5] - xa[5]) + ez * (xb[6] - xa[6]);  // (2), (5)
    float* q = f.q.data() + k * nq;
    const float sigma = elementStep(f.family, f.param.data() + k * kMaxElementParams, q, length - a.rest[k], dldt,
                                    a.h, q);                                   // (6)-(7), (9) in place
    for (std::size_t j = 0; j < nq; ++j) bad = bad || !std::isfinite(q[j]);
    float* out = a.force + 4 * k;                                              // (8) f e, f = -sigma
    out[0] = -sigma * ex;
    out[1] = -sigma * ey;
    out[2] = -sigma * ez;
    out[3] = 0.0f;
  }
  return bad;
}

}  // namespace rheo::fast
