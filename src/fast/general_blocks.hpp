#pragma once
// The general path's vertex blocks (docs/fast-engine.md): per block of kBlock
// vertices, the ring slots of the edge forces its vertices gather, so that a
// block's force sums are computed one vector of vertices at a time.
#include <cstdint>

#include "fast/layout.hpp"

namespace rheo::fast {

/// Where the vertices of each block of kBlock vertices find their edges'
/// forces in a thread's force ring (edge k at slot k & (forceSize - 1),
/// slot forceSize always zero).
struct GeneralBlocks {
  /// [roundUp(n, kBlock) + 1] first edge of vertex v (startBegin; the edge count past n).
  AlignedVector<std::int32_t> start;
  /// [blocks + 1] block b's rows of inSlot are [inRow[b], inRow[b + 1]).
  AlignedVector<std::int32_t> inRow;
  /// [blocks] the largest out-degree of block b's vertices.
  AlignedVector<std::int32_t> outRows;
  /// [rows][kBlock] ring slot of lane l's j-th ending edge (edge order) in
  /// row inRow[b] + j; forceSize where lane l has fewer.
  AlignedVector<std::int32_t> inSlot;
  /// Ring capacity in edges, a power of two: a block is completed after the
  /// vector of edges holding its last starting edge, and by then every edge
  /// it gathers is among the latest forceSize edges.
  std::int64_t forceSize = kBlock;
};

/// The blocks of a general order.
GeneralBlocks generalBlocks(const GeneralOrder& order);

}  // namespace rheo::fast
