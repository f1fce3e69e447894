// Slabs and blocks: cuts along lattice axes (between whole vertex layers on a
// generated lattice, by coordinate elsewhere), and the choice of axis or grid
// with the fewest crossing edges when the caller leaves it open.
#include <algorithm>
#include <numeric>

#include "internal.hpp"

namespace rheo::partition_detail {
namespace {

constexpr const char* kAxisName[] = {"x", "y", "z"};

/// The position of vertex v along an axis: a layer index or a coordinate.
struct AxisKey {
  const Mesh& mesh;
  bool layers;
  double operator()(std::uint32_t v, int axis) const {
    if (!layers) return mesh.positions[v][static_cast<std::size_t>(axis)];
    const auto& s = *mesh.lattice;
    const std::uint32_t nx = static_cast<std::uint32_t>(s.nx), ny = static_cast<std::uint32_t>(s.ny);
    const std::uint32_t layer = axis == 0 ? v % nx : axis == 1 ? (v / nx) % ny : v / (nx * ny);
    return layer;  // whole layers: the lattice index along the axis
  }
};

/// Splits `members` (subset positions) into k runs along an axis and writes
/// run index * stride into label. With whole layers, cuts fall only between
/// different keys, as near as possible to equal counts.
Status splitAxis(const Subset& subset, const AxisKey& key, const std::vector<std::uint32_t>& members,
                 int axis, int k, std::uint32_t stride, std::vector<std::uint32_t>& label) {
  std::vector<std::pair<double, std::uint32_t>> order;
  order.reserve(members.size());
  for (std::uint32_t m : members) order.emplace_back(key(subset.ids[m], axis), m);
  std::sort(order.begin(), order.end());
  const std::size_t n = order.size();
  std::vector<std::size_t> cuts{0};
  if (key.layers) {
    std::vector<std::size_t> steps;  // positions where a new layer begins
    for (std::size_t p = 1; p < n; ++p)
      if (order[p].first != order[p - 1].first) steps.push_back(p);
    if (steps.size() + 1 < static_cast<std::size_t>(k))
      return Error{"cannot cut " + std::to_string(steps.size() + 1) + " layers along " + kAxisName[axis] +
                   " into " + std::to_string(k) + " groups"};
    std::size_t next = 0;  // first usable step
    for (int i = 1; i < k; ++i) {
      const double ideal = static_cast<double>(i) * static_cast<double>(n) / k;
      const std::size_t last = steps.size() - static_cast<std::size_t>(k - i);  // leave room
      std::size_t best = next;
      for (std::size_t s = next; s <= last; ++s)
        if (std::abs(static_cast<double>(steps[s]) - ideal) < std::abs(static_cast<double>(steps[best]) - ideal))
          best = s;
      cuts.push_back(steps[best]);
      next = best + 1;
    }
  } else {
    if (n < static_cast<std::size_t>(k))
      return Error{"cannot cut " + std::to_string(n) + " vertices into " + std::to_string(k) + " groups"};
    for (int i = 1; i < k; ++i) cuts.push_back(static_cast<std::size_t>(i) * n / static_cast<std::size_t>(k));
  }
  cuts.push_back(n);
  for (int r = 0; r < k; ++r)
    for (std::size_t p = cuts[r]; p < cuts[r + 1]; ++p)
      label[order[p].second] += static_cast<std::uint32_t>(r) * stride;
  return okStatus();
}

/// A px x py x pz grid: x first, then y inside each x run, then z.
Result<std::vector<std::uint32_t>> gridLabels(const Subset& subset, const AxisKey& key,
                                              std::array<int, 3> grid) {
  std::vector<std::uint32_t> label(subset.ids.size(), 0);
  std::vector<std::vector<std::uint32_t>> runs{std::vector<std::uint32_t>(subset.ids.size())};
  std::iota(runs[0].begin(), runs[0].end(), 0u);
  std::uint32_t stride = static_cast<std::uint32_t>(grid[0] * grid[1] * grid[2]);
  for (int axis = 0; axis < 3; ++axis) {
    stride /= static_cast<std::uint32_t>(grid[axis]);
    if (grid[axis] == 1) continue;
    std::vector<std::vector<std::uint32_t>> next;
    for (auto& run : runs) {
      std::vector<std::uint32_t> before(run.size());
      for (std::size_t i = 0; i < run.size(); ++i) before[i] = label[run[i]];
      if (auto s = splitAxis(subset, key, run, axis, grid[axis], stride, label); !s) return s.error();
      // Regroup the run by its new label.
      std::vector<std::vector<std::uint32_t>> parts(static_cast<std::size_t>(grid[axis]));
      for (std::size_t i = 0; i < run.size(); ++i)
        parts[(label[run[i]] - before[i]) / stride].push_back(run[i]);
      for (auto& p : parts) next.push_back(std::move(p));
    }
    runs = std::move(next);
  }
  return label;
}

std::string gridName(std::array<int, 3> g, int dims) {
  std::string s = std::to_string(g[0]) + "x" + std::to_string(g[1]);
  if (dims == 3) s += "x" + std::to_string(g[2]);
  return s;
}

struct Candidate {
  std::array<int, 3> grid;
  std::string description;
};

}  // namespace

Result<Labels> splitGeometric(const Mesh& mesh, const Graph& graph, const Subset& subset, int parts,
                              const PartitionOptions& options) {
  const int dims = mesh.dimension == 2 ? 2 : 3;
  const AxisKey key{mesh, options.latticeLayers && mesh.lattice.has_value()};
  std::vector<Candidate> candidates;
  if (options.method == PartitionMethod::Slab) {
    if (options.axis >= dims) return Error{"slab axis " + std::to_string(options.axis) + " out of range for a " +
                                           std::to_string(dims) + "D mesh"};
    for (int a = 0; a < dims; ++a) {
      if (options.axis >= 0 && a != options.axis) continue;
      std::array<int, 3> g{1, 1, 1};
      g[a] = parts;
      candidates.push_back({g, std::string("slab ") + kAxisName[a]});
    }
  } else {
    const auto& g = options.grid;
    if (g != std::array<int, 3>{0, 0, 0}) {
      if (g[0] < 1 || g[1] < 1 || g[2] < 1 || g[0] * g[1] * g[2] != parts)
        return Error{"block grid " + gridName(g, 3) + " does not multiply to " + std::to_string(parts) + " groups"};
      if (dims == 2 && g[2] != 1) return Error{"block grid " + gridName(g, 3) + ": a 2D mesh has no z axis"};
      candidates.push_back({g, "block " + gridName(g, dims)});
    } else {
      for (int x = 1; x <= parts; ++x)
        for (int y = 1; x * y <= parts; ++y) {
          if (parts % (x * y) != 0) continue;
          const int z = parts / (x * y);
          if (dims == 2 && z != 1) continue;
          candidates.push_back({{x, y, z}, "block " + gridName({x, y, z}, dims)});
        }
    }
  }
  // Try each candidate; keep the fewest crossing edges, then the best balance.
  std::vector<std::uint32_t> byVertex(graph.offsets.size() - 1, 0);
  Result<Labels> best = Error{"no partition"};
  std::uint64_t bestCrossing = 0;
  std::uint32_t bestLargest = 0;
  for (const auto& c : candidates) {
    auto labels = gridLabels(subset, key, c.grid);
    if (!labels) {
      if (!best && candidates.size() == 1) return labels.error();
      if (!best) best = labels.error();
      continue;
    }
    for (std::size_t i = 0; i < subset.ids.size(); ++i) byVertex[subset.ids[i]] = (*labels)[i];
    const std::uint64_t crossing = crossingInSubset(graph, subset, byVertex);
    std::vector<std::uint32_t> sizes(static_cast<std::size_t>(parts), 0);
    for (std::uint32_t l : *labels) ++sizes[l];
    const std::uint32_t largest = *std::max_element(sizes.begin(), sizes.end());
    if (!best || crossing < bestCrossing || (crossing == bestCrossing && largest < bestLargest)) {
      best = Labels{std::move(*labels), c.description};
      bestCrossing = crossing;
      bestLargest = largest;
    }
  }
  return best;
}

}  // namespace rheo::partition_detail
