// The general path's vertex blocks (general_blocks.hpp).
#include "fast/general_blocks.hpp"

#include <algorithm>
#include <cstddef>

namespace rheo::fast {

GeneralBlocks generalBlocks(const GeneralOrder& order) {
  const auto n = static_cast<std::int64_t>(order.oldId.size());
  const auto ne = static_cast<std::int64_t>(order.ea.size());
  const std::int64_t blocks = (n + kBlock - 1) / kBlock;
  GeneralBlocks g;
  g.start.assign(static_cast<std::size_t>(blocks * kBlock + 1), static_cast<std::int32_t>(ne));
  for (std::int64_t v = 0; v <= n; ++v) g.start[static_cast<std::size_t>(v)] = static_cast<std::int32_t>(order.startBegin[static_cast<std::size_t>(v)]);
  // Edges ending at each vertex, in edge order (CSR).
  std::vector<std::int32_t> inBegin(static_cast<std::size_t>(n + 1), 0), inEdge(static_cast<std::size_t>(ne));
  for (std::int64_t k = 0; k < ne; ++k) ++inBegin[static_cast<std::size_t>(order.eb[static_cast<std::size_t>(k)]) + 1];
  for (std::int64_t v = 0; v < n; ++v) inBegin[static_cast<std::size_t>(v + 1)] += inBegin[static_cast<std::size_t>(v)];
  std::vector<std::int32_t> fill(inBegin.begin(), inBegin.end() - 1);
  for (std::int64_t k = 0; k < ne; ++k) inEdge[static_cast<std::size_t>(fill[static_cast<std::size_t>(order.eb[static_cast<std::size_t>(k)])]++)] = static_cast<std::int32_t>(k);
  // Rows per block, and the ring a block needs: from its oldest edge to one
  // vector past its last starting edge.
  g.inRow.assign(static_cast<std::size_t>(blocks + 1), 0);
  g.outRows.assign(static_cast<std::size_t>(blocks), 0);
  std::int64_t need = kBlock;
  for (std::int64_t b = 0; b < blocks; ++b) {
    const std::int64_t w0 = b * kBlock, w1 = std::min(n, w0 + kBlock);
    std::int32_t rows = 0, out = 0;
    std::int64_t oldest = g.start[static_cast<std::size_t>(w0)];
    for (std::int64_t v = w0; v < w1; ++v) {
      const auto i = static_cast<std::size_t>(v);
      rows = std::max(rows, inBegin[i + 1] - inBegin[i]);
      out = std::max(out, g.start[i + 1] - g.start[i]);
      if (inBegin[i + 1] > inBegin[i]) oldest = std::min<std::int64_t>(oldest, inEdge[static_cast<std::size_t>(inBegin[i])]);
    }
    g.inRow[static_cast<std::size_t>(b + 1)] = g.inRow[static_cast<std::size_t>(b)] + rows;
    g.outRows[static_cast<std::size_t>(b)] = out;
    need = std::max(need, g.start[static_cast<std::size_t>(w1)] + 2 * kBlock - oldest);
  }
  while (g.forceSize < need) g.forceSize *= 2;
  g.inSlot.assign(static_cast<std::size_t>(g.inRow.back() * kBlock), static_cast<std::int32_t>(g.forceSize));
  for (std::int64_t v = 0; v < n; ++v) {
    const auto i = static_cast<std::size_t>(v);
    const std::int64_t row = g.inRow[static_cast<std::size_t>(v / kBlock)], lane = v % kBlock;
    for (std::int32_t j = inBegin[i]; j < inBegin[i + 1]; ++j)
      g.inSlot[static_cast<std::size_t>((row + j - inBegin[i]) * kBlock + lane)] =
          static_cast<std::int32_t>(inEdge[static_cast<std::size_t>(j)] & (g.forceSize - 1));
  }
  return g;
}

}  // namespace rheo::fast
