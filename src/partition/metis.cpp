// METIS graph partitioning of a subset's induced graph (k-way and recursive
// bisection, the better cut kept), followed by a greedy rebalancing pass so
// that METIS groups can be held to the same balance as coordinate slabs.
#include <algorithm>
#include <cmath>

#include "internal.hpp"

#ifdef RHEO_HAVE_METIS
#include <metis.h>
#endif

namespace rheo {

bool metisAvailable() {
#ifdef RHEO_HAVE_METIS
  return true;
#else
  return false;
#endif
}

namespace partition_detail {
namespace {

/// Neighbour counts of one vertex by label (degrees are small: a short list).
struct Connections {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> byLabel;  // (label, count)
  std::uint32_t to(std::uint32_t l) const {
    for (auto [label, count] : byLabel)
      if (label == l) return count;
    return 0;
  }
};

Connections connections(const Graph& graph, const Subset& subset, const std::vector<std::uint32_t>& position,
                        const std::vector<std::uint32_t>& label, std::uint32_t v) {
  Connections c;
  for (std::uint32_t u : graph.of(v)) {
    if (!subset.contains(u)) continue;
    const std::uint32_t l = label[position[u]];
    auto it = std::find_if(c.byLabel.begin(), c.byLabel.end(), [l](auto& p) { return p.first == l; });
    if (it == c.byLabel.end()) c.byLabel.emplace_back(l, 1);
    else ++it->second;
  }
  return c;
}

struct Move {
  std::size_t member = 0;  // subset position
  std::uint32_t to = 0;
  long score = 0;
  bool found = false;
};

}  // namespace

void rebalance(const Graph& graph, const Subset& subset, std::vector<std::uint32_t>& label, int parts,
               std::uint32_t cap) {
  const std::size_t n = subset.ids.size();
  const std::uint32_t lo = static_cast<std::uint32_t>(n / static_cast<std::size_t>(parts));
  const bool exact = cap == (n + static_cast<std::size_t>(parts) - 1) / static_cast<std::size_t>(parts);
  const std::uint32_t floor = exact ? lo : 1;  // smallest group allowed
  std::vector<std::uint32_t> position(graph.offsets.size() - 1, 0);
  for (std::size_t i = 0; i < n; ++i) position[subset.ids[i]] = static_cast<std::uint32_t>(i);
  std::vector<std::uint32_t> size(static_cast<std::size_t>(parts), 0);
  for (std::uint32_t l : label) ++size[l];
  for (;;) {
    const auto big = static_cast<std::uint32_t>(std::max_element(size.begin(), size.end()) - size.begin());
    const auto small = static_cast<std::uint32_t>(std::min_element(size.begin(), size.end()) - size.begin());
    const bool shed = size[big] > cap;
    if (!shed && size[small] >= floor) return;
    // Moves that reduce the sum of squared sizes: donor size > receiver + 1.
    // Preferred: out of `big` into a group below cap, or into `small` from a
    // group above the floor; then any such move; score = cut edges saved.
    Move best, fallback;
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t from = label[i];
      if (shed ? from != big : from == small) continue;
      const Connections c = connections(graph, subset, position, label, subset.ids[i]);
      for (auto [to, count] : c.byLabel) {
        if (to == from || (!shed && to != small) || size[from] <= size[to] + 1) continue;
        const long score = static_cast<long>(count) - static_cast<long>(c.to(from));
        const bool preferred = shed ? size[to] < cap : size[from] > floor;
        Move& slot = preferred ? best : fallback;
        if (!slot.found || score > slot.score) slot = {i, to, score, true};
      }
    }
    Move m = best.found ? best : fallback;
    if (!m.found) {  // no boundary vertex helps (a disconnected piece): big -> small
      for (std::size_t i = 0; i < n && !m.found; ++i)
        if (label[i] == big) m = {i, small, 0, true};
      if (!m.found || size[big] <= size[small] + 1) return;
    }
    --size[label[m.member]];
    ++size[m.to];
    label[m.member] = m.to;
  }
}

Result<Labels> splitMetis(const Graph& graph, const Subset& subset, int parts, const PartitionOptions& options) {
#ifndef RHEO_HAVE_METIS
  (void)graph, (void)subset, (void)parts, (void)options;
  return Error{"partition: this build has no METIS"};
#else
  const std::size_t n = subset.ids.size();
  std::vector<std::uint32_t> position(graph.offsets.size() - 1, 0);
  for (std::size_t i = 0; i < n; ++i) position[subset.ids[i]] = static_cast<std::uint32_t>(i);
  std::vector<idx_t> xadj{0}, adjncy;
  xadj.reserve(n + 1);
  for (std::uint32_t v : subset.ids) {
    for (std::uint32_t u : graph.of(v))
      if (subset.contains(u)) adjncy.push_back(static_cast<idx_t>(position[u]));
    xadj.push_back(static_cast<idx_t>(adjncy.size()));
  }
  const std::uint32_t cap = balanceCap(n, parts, options.imbalance);
  std::vector<std::uint32_t> byVertex(graph.offsets.size() - 1, 0);
  Result<Labels> best = Error{"partition: METIS failed"};
  std::uint64_t bestCut = 0;
  for (int variant = 0; variant < 3; ++variant) {  // k-way contiguous, k-way, recursive
    idx_t opts[METIS_NOPTIONS];
    METIS_SetDefaultOptions(opts);
    opts[METIS_OPTION_OBJTYPE] = METIS_OBJTYPE_CUT;
    opts[METIS_OPTION_NUMBERING] = 0;
    opts[METIS_OPTION_SEED] = options.seed;
    opts[METIS_OPTION_UFACTOR] = std::max<idx_t>(1, static_cast<idx_t>(std::lround((options.imbalance - 1) * 1000)));
    if (variant == 0) opts[METIS_OPTION_CONTIG] = 1;
    idx_t nv = static_cast<idx_t>(n), ncon = 1, np = parts, cut = 0;
    std::vector<idx_t> part(n, 0);
    const int rc = variant < 2
        ? METIS_PartGraphKway(&nv, &ncon, xadj.data(), adjncy.data(), nullptr, nullptr, nullptr, &np, nullptr,
                              nullptr, opts, &cut, part.data())
        : METIS_PartGraphRecursive(&nv, &ncon, xadj.data(), adjncy.data(), nullptr, nullptr, nullptr, &np,
                                   nullptr, nullptr, opts, &cut, part.data());
    if (rc != METIS_OK) continue;  // e.g. CONTIG on a disconnected graph
    Labels labels{std::vector<std::uint32_t>(part.begin(), part.end()), "metis"};
    rebalance(graph, subset, labels.label, parts, cap);
    for (std::size_t i = 0; i < n; ++i) byVertex[subset.ids[i]] = labels.label[i];
    const std::uint64_t crossing = crossingInSubset(graph, subset, byVertex);
    if (!best || crossing < bestCut) {
      best = std::move(labels);
      bestCut = crossing;
    }
  }
  return best;
#endif
}

}  // namespace partition_detail
}  // namespace rheo
