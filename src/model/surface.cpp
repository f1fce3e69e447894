// The boundary surface of an object: the faces that belong to one tetrahedron
// only (3D), or every triangle (2D), wound outward.
#include <algorithm>
#include <unordered_map>

#include "rheo/mesh.hpp"

namespace rheo {
namespace {

using Face = std::array<std::uint32_t, 3>;

/// A face by its sorted vertex ids, so both tetrahedra sharing it find it.
struct FaceKey {
  std::uint32_t a, b, c;
  friend bool operator==(const FaceKey&, const FaceKey&) = default;
};
struct FaceKeyHash {
  std::size_t operator()(const FaceKey& k) const {
    std::uint64_t h = k.a;
    h = h * 0x9E3779B97F4A7C15ull + k.b;
    h = h * 0x9E3779B97F4A7C15ull + k.c;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

FaceKey keyOf(Face f) {
  std::sort(f.begin(), f.end());
  return {f[0], f[1], f[2]};
}

/// The four faces of a tetrahedron of positive volume, normals outward.
std::array<Face, 4> outwardFaces(const Cell& t) {
  return {{{t[0], t[2], t[1]}, {t[0], t[1], t[3]}, {t[0], t[3], t[2]}, {t[1], t[2], t[3]}}};
}

Surface surface3D(const Mesh& mesh) {
  struct Seen {
    Face face;
    int count = 0;
  };
  std::unordered_map<FaceKey, Seen, FaceKeyHash> faces;
  faces.reserve(mesh.cells.size() * 2);
  for (Cell cell : mesh.cells) {
    if (tetVolume(mesh, cell) < 0) std::swap(cell[2], cell[3]);  // orient positively
    for (const Face& f : outwardFaces(cell)) {
      Seen& s = faces[keyOf(f)];
      s.face = f;
      ++s.count;
    }
  }
  Surface out;
  for (const auto& [key, seen] : faces)
    if (seen.count == 1) out.triangles.push_back(seen.face);
  std::sort(out.triangles.begin(), out.triangles.end());  // independent of hashing order
  return out;
}

Surface surface2D(const Mesh& mesh) {
  Surface out;
  out.triangles.reserve(mesh.cells.size());
  for (const Cell& c : mesh.cells) {
    const Vec3 u = mesh.positions[c[1]] - mesh.positions[c[0]];
    const Vec3 w = mesh.positions[c[2]] - mesh.positions[c[0]];
    const bool ccw = u.x * w.y - u.y * w.x >= 0;
    out.triangles.push_back(ccw ? Face{c[0], c[1], c[2]} : Face{c[0], c[2], c[1]});
  }
  return out;
}

}  // namespace

Surface boundarySurface(const Mesh& mesh) {
  Surface out = mesh.dimension == 3 ? surface3D(mesh) : surface2D(mesh);
  for (const Face& f : out.triangles) out.vertices.insert(out.vertices.end(), f.begin(), f.end());
  std::sort(out.vertices.begin(), out.vertices.end());
  out.vertices.erase(std::unique(out.vertices.begin(), out.vertices.end()), out.vertices.end());
  return out;
}

}  // namespace rheo
