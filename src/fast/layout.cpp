// Lattice edge classes and the locality order of general meshes.
#include "fast/layout.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <numeric>
#include <tuple>

#include "rheo/mesh.hpp"

namespace rheo::fast {

std::optional<LatticeClasses> latticeClasses(const Mesh& mesh) {
  if (!mesh.lattice) return std::nullopt;
  const LatticeShape& s = *mesh.lattice;
  const std::int64_t nx = s.nx, ny = s.ny, nz = std::max(1, s.nz);
  const std::int64_t n = static_cast<std::int64_t>(mesh.vertexCount());
  if (nx < 2 || ny < 2 || nx * ny * nz != n) return std::nullopt;
  LatticeClasses out;
  std::vector<std::array<int, 3>> dirs;
  out.mask.assign(static_cast<std::size_t>(n), 0);
  out.edgeClass.resize(mesh.edgeCount());
  for (std::size_t k = 0; k < mesh.edgeCount(); ++k) {
    const Edge& e = mesh.edges[k];
    const std::int64_t a = e.a, b = e.b;
    const std::array<int, 3> d = {static_cast<int>(b % nx - a % nx), static_cast<int>((b / nx) % ny - (a / nx) % ny),
                                  static_cast<int>(b / (nx * ny) - a / (nx * ny))};
    if (std::abs(d[0]) > 1 || std::abs(d[1]) > 1 || std::abs(d[2]) > 1) return std::nullopt;
    auto it = std::find(dirs.begin(), dirs.end(), d);
    if (it == dirs.end()) {
      if (static_cast<int>(dirs.size()) == kMaxClasses) return std::nullopt;
      dirs.push_back(d);
      it = dirs.end() - 1;
    }
    const int c = static_cast<int>(it - dirs.begin());
    std::uint32_t& m = out.mask[static_cast<std::size_t>(a)];
    if (m & (1u << c)) return std::nullopt;  // two edges in one slot
    m |= 1u << c;
    out.edgeClass[k] = static_cast<std::uint8_t>(c);
  }
  out.classes = static_cast<int>(dirs.size());
  for (int c = 0; c < out.classes; ++c) {
    const auto& d = dirs[static_cast<std::size_t>(c)];
    out.offset[c] = d[0] + nx * (d[1] + ny * d[2]);
    if (out.offset[c] <= 0) return std::nullopt;  // edges run from smaller to larger id
    out.maxOffset = std::max(out.maxOffset, out.offset[c]);
  }
  return out;
}

namespace {

// Vertex adjacency as CSR (neighbour lists sorted by id).
void adjacency(const Mesh& mesh, std::vector<std::uint32_t>& begin, std::vector<std::uint32_t>& nbr) {
  const std::size_t n = mesh.vertexCount();
  begin.assign(n + 1, 0);
  for (const Edge& e : mesh.edges) {
    ++begin[e.a + 1];
    ++begin[e.b + 1];
  }
  std::partial_sum(begin.begin(), begin.end(), begin.begin());
  nbr.resize(begin[n]);
  std::vector<std::uint32_t> fill(begin.begin(), begin.end() - 1);
  for (const Edge& e : mesh.edges) {
    nbr[fill[e.a]++] = e.b;
    nbr[fill[e.b]++] = e.a;
  }
  for (std::size_t i = 0; i < n; ++i) std::sort(nbr.begin() + begin[i], nbr.begin() + begin[i + 1]);
}

// Reverse Cuthill-McKee: vertex ids in visiting order.
std::vector<std::uint32_t> reverseCuthillMcKee(const Mesh& mesh) {
  const std::size_t n = mesh.vertexCount();
  std::vector<std::uint32_t> begin, nbr;
  adjacency(mesh, begin, nbr);
  auto degree = [&](std::uint32_t v) { return begin[v + 1] - begin[v]; };
  // Cuthill-McKee: breadth first from a lowest-degree vertex of each
  // component, neighbours by increasing degree (ties by id); then reversed.
  std::vector<std::uint32_t> byDegree(n);
  std::iota(byDegree.begin(), byDegree.end(), 0u);
  std::stable_sort(byDegree.begin(), byDegree.end(), [&](auto x, auto y) { return degree(x) < degree(y); });
  std::vector<std::uint8_t> seen(n, 0);
  std::vector<std::uint32_t> order;
  order.reserve(n);
  std::vector<std::uint32_t> next;
  for (std::uint32_t root : byDegree) {
    if (seen[root]) continue;
    seen[root] = 1;
    std::size_t head = order.size();
    order.push_back(root);
    while (head < order.size()) {
      const std::uint32_t v = order[head++];
      next.clear();
      for (std::uint32_t k = begin[v]; k < begin[v + 1]; ++k)
        if (!seen[nbr[k]]) next.push_back(nbr[k]);
      std::stable_sort(next.begin(), next.end(), [&](auto x, auto y) { return degree(x) < degree(y); });
      for (std::uint32_t w : next) {
        seen[w] = 1;
        order.push_back(w);
      }
    }
  }
  std::reverse(order.begin(), order.end());
  return order;
}

// Vertices sorted by their rest position along the longest axis of the
// bounding box, then the middle one, then the shortest (a box lattice keeps
// its own numbering when its longest axis is z).
std::vector<std::uint32_t> slabOrder(const Mesh& mesh) {
  const Bounds b = bounds(mesh);
  std::array<std::size_t, 3> axis = {0, 1, 2};
  std::stable_sort(axis.begin(), axis.end(), [&](std::size_t p, std::size_t q) { return b.hi[p] - b.lo[p] > b.hi[q] - b.lo[q]; });
  std::vector<std::uint32_t> order(mesh.vertexCount());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t p, std::uint32_t q) {
    const Vec3 &u = mesh.positions[p], &v = mesh.positions[q];
    return std::tuple(u[axis[0]], u[axis[1]], u[axis[2]]) < std::tuple(v[axis[0]], v[axis[1]], v[axis[2]]);
  });
  return order;
}

// Largest |id(a) - id(b)| over the edges when vertex order[i] gets id i.
std::int64_t bandwidth(const Mesh& mesh, const std::vector<std::uint32_t>& order) {
  std::vector<std::int64_t> id(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) id[order[i]] = static_cast<std::int64_t>(i);
  std::int64_t most = 0;
  for (const Edge& e : mesh.edges) most = std::max(most, std::abs(id[e.a] - id[e.b]));
  return most;
}

}  // namespace

GeneralOrder generalOrder(const Mesh& mesh) {
  const std::size_t n = mesh.vertexCount();
  // The narrower band of two orders: a thread's halo and its ring of vertex
  // sums are as long as the band, and the band's vertices stay in cache.
  std::vector<std::uint32_t> order = reverseCuthillMcKee(mesh);
  std::vector<std::uint32_t> slabs = slabOrder(mesh);
  const bool useSlabs = bandwidth(mesh, slabs) < bandwidth(mesh, order);
  if (useSlabs) order = std::move(slabs);

  GeneralOrder g;
  g.orderName = useSlabs ? "slab order" : "RCM order";
  g.oldId = order;
  g.newId.resize(n);
  for (std::size_t i = 0; i < n; ++i) g.newId[order[i]] = static_cast<std::uint32_t>(i);
  const std::size_t ne = mesh.edgeCount();
  std::vector<std::uint32_t> perm(ne);
  std::iota(perm.begin(), perm.end(), 0u);
  auto ends = [&](std::uint32_t k) {
    const std::uint32_t a = g.newId[mesh.edges[k].a], b = g.newId[mesh.edges[k].b];
    return std::pair(std::min(a, b), std::max(a, b));
  };
  std::sort(perm.begin(), perm.end(), [&](auto x, auto y) { return ends(x) < ends(y); });
  g.modelEdge = perm;
  g.ea.resize(ne);
  g.eb.resize(ne);
  g.startBegin.assign(n + 1, 0);
  for (std::size_t k = 0; k < ne; ++k) {
    const auto [a, b] = ends(perm[k]);
    g.ea[k] = static_cast<std::int32_t>(a);
    g.eb[k] = static_cast<std::int32_t>(b);
    ++g.startBegin[a + 1];
    g.maxOffset = std::max<std::int64_t>(g.maxOffset, b - a);
  }
  for (std::size_t v = 0; v < n; ++v) g.maxOutDegree = std::max<std::int64_t>(g.maxOutDegree, g.startBegin[v + 1]);
  std::partial_sum(g.startBegin.begin(), g.startBegin.end(), g.startBegin.begin());
  return g;
}

}  // namespace rheo::fast
