#pragma once
// The fast engine's per-edge path for the element families other than the
// three-element (docs/materials.md): scalar float code around the shared law
// rheo::elementStep, on the general path's storage. The three-element keeps
// the SIMD kernels (kernels.cpp).
#include <cstdint>
#include <span>

#include "fast/kernels.hpp"
#include "fast/layout.hpp"
#include "rheo/model.hpp"

namespace rheo::fast {

/// Parameters and internal variables of every edge, in the general path's edge order.
struct FamilyEdges {
  Family family = Family::ThreeElement;
  int nq = 0;                  ///< internal variables per edge
  AlignedVector<float> param;  ///< [e][kMaxElementParams] SI
  AlignedVector<float> q;      ///< [e][nq] internal variables (updated in place by the edge pass)

  /// Stores the model's family and parameters; `modelEdge[k]` is the model edge of edge k.
  FamilyEdges(const Model& model, std::span<const std::uint32_t> modelEdge);
};

/// The edge pass over edges [e0, e1): writes f e of each edge into a.force
/// (as GeneralArgs documents) and advances q; true when an edge collapsed or
/// a new internal variable is not finite.
bool familyEdgePass(const GeneralArgs& a, FamilyEdges& f, std::int64_t e0, std::int64_t e1);

}  // namespace rheo::fast
