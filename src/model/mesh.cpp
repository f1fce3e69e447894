// Edges from cells, volumes and the validation of imported meshes.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "rheo/mesh.hpp"

namespace rheo {
namespace {

bool isTet(const Cell& c) { return c[3] != kNoVertex; }

std::string cellName(const Mesh& mesh, std::size_t index) {
  const Cell& c = mesh.cells[index];
  std::ostringstream s;
  s << (isTet(c) ? "tetrahedron " : "triangle ") << index << " (vertices " << c[0] << ' ' << c[1] << ' ' << c[2];
  if (isTet(c)) s << ' ' << c[3];
  s << ')';
  return s.str();
}

std::string shortNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

double triangleArea(const Mesh& mesh, const Cell& c) {
  const Vec3 e1 = mesh.positions[c[1]] - mesh.positions[c[0]];
  const Vec3 e2 = mesh.positions[c[2]] - mesh.positions[c[0]];
  return 0.5 * norm(cross(e1, e2));
}

}  // namespace

std::vector<Edge> edgesFromCells(std::span<const Cell> cells) {
  std::vector<Edge> edges;
  edges.reserve(cells.size() * 6);
  for (const Cell& c : cells) {
    const int n = isTet(c) ? 4 : 3;
    for (int p = 0; p < n; ++p)
      for (int q = p + 1; q < n; ++q) edges.push_back({std::min(c[p], c[q]), std::max(c[p], c[q])});
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

double tetVolume(const Mesh& mesh, const Cell& c) {
  const Vec3 e1 = mesh.positions[c[1]] - mesh.positions[c[0]];
  const Vec3 e2 = mesh.positions[c[2]] - mesh.positions[c[0]];
  const Vec3 e3 = mesh.positions[c[3]] - mesh.positions[c[0]];
  return dot(cross(e1, e2), e3) / 6.0;
}

Bounds bounds(const Mesh& mesh) {
  Bounds b;
  if (mesh.positions.empty()) return b;
  b.lo = b.hi = mesh.positions.front();
  for (const Vec3& p : mesh.positions) {
    for (std::size_t i = 0; i < 3; ++i) {
      b.lo[i] = std::min(b.lo[i], p[i]);
      b.hi[i] = std::max(b.hi[i], p[i]);
    }
  }
  return b;
}

Status validateMesh(const Mesh& mesh, const std::string& origin) {
  const std::size_t n = mesh.positions.size();
  if (n == 0) return Error{origin + ": mesh has no vertices"};
  if (mesh.cells.empty()) return Error{origin + ": mesh has no cells"};
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = mesh.positions[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return Error{origin + ": vertex " + std::to_string(i) + " has a non-finite coordinate"};
  }
  const Bounds box = bounds(mesh);
  const double size = std::max(norm(box.hi - box.lo), 1e-300);
  std::vector<char> used(n, 0);
  std::vector<Cell> sorted;
  sorted.reserve(mesh.cells.size());
  for (std::size_t ci = 0; ci < mesh.cells.size(); ++ci) {
    const Cell& c = mesh.cells[ci];
    const int corners = isTet(c) ? 4 : 3;
    for (int k = 0; k < corners; ++k) {
      if (c[k] >= n) return Error{origin + ": " + cellName(mesh, ci) + " names vertex " + std::to_string(c[k]) + ", but the mesh has " + std::to_string(n)};
      used[c[k]] = 1;
    }
    if (isTet(c)) {
      const double v = tetVolume(mesh, c);
      if (std::abs(v) <= 1e-12 * size * size * size) return Error{origin + ": " + cellName(mesh, ci) + " is degenerate (zero volume)"};
      if (v < 0) return Error{origin + ": " + cellName(mesh, ci) + " is inverted (negative volume " + shortNumber(v) + " m^3)"};
    } else if (triangleArea(mesh, c) <= 1e-12 * size * size) {
      return Error{origin + ": " + cellName(mesh, ci) + " is degenerate (zero area)"};
    }
    Cell key = c;
    std::sort(key.begin(), key.begin() + corners);
    sorted.push_back(key);
  }
  std::vector<std::size_t> order(sorted.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return sorted[a] < sorted[b]; });
  for (std::size_t i = 1; i < order.size(); ++i)
    if (sorted[order[i]] == sorted[order[i - 1]])
      return Error{origin + ": " + cellName(mesh, order[i]) + " duplicates " + cellName(mesh, order[i - 1])};
  for (std::size_t i = 0; i < n; ++i)
    if (!used[i]) return Error{origin + ": vertex " + std::to_string(i) + " is used by no cell"};
  for (const Edge& e : mesh.edges) {
    if (norm(mesh.positions[e.b] - mesh.positions[e.a]) <= 1e-12 * size)
      return Error{origin + ": edge " + std::to_string(e.a) + "-" + std::to_string(e.b) + " has zero length (coincident vertices)"};
  }
  return okStatus();
}

}  // namespace rheo
