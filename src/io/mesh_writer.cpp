/// \file
/// Writing a mesh for other tools and for reading back: Gmsh 4.1 ASCII (one
/// entity of the mesh's dimension, nodes tagged 1..n in vertex order) and VTK
/// XML UnstructuredGrid with inline ASCII data (tetrahedra or triangles as
/// cells). Coordinates are written as the shortest decimal text that reads
/// back as the same double, so export then import gives the same mesh.

#include <fmt/format.h>

#include "rheo/mesh.hpp"
#include "rheo/output.hpp"

namespace rheo {
namespace {

int corners(const Mesh& mesh) { return mesh.dimension == 3 ? 4 : 3; }

}  // namespace

std::string gmshText(const Mesh& mesh) {
  const std::size_t n = mesh.vertexCount(), nc = mesh.cells.size();
  const Bounds b = bounds(mesh);
  std::string out = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Entities\n";
  // One entity of the mesh's dimension: no physical tags, no bounding entities.
  out += mesh.dimension == 3 ? "0 0 0 1\n" : "0 0 1 0\n";
  out += fmt::format("1 {} {} {} {} {} {} 0 0\n$EndEntities\n", b.lo.x, b.lo.y, b.lo.z, b.hi.x, b.hi.y, b.hi.z);
  out += fmt::format("$Nodes\n1 {} 1 {}\n{} 1 0 {}\n", n, n, mesh.dimension, n);
  for (std::size_t i = 0; i < n; ++i) out += fmt::format("{}\n", i + 1);
  for (const Vec3& p : mesh.positions) out += fmt::format("{} {} {}\n", p.x, p.y, p.z);
  out += "$EndNodes\n";
  // Element type 4: 4-node tetrahedron; 2: 3-node triangle.
  out += fmt::format("$Elements\n1 {} 1 {}\n{} 1 {} {}\n", nc, nc, mesh.dimension, mesh.dimension == 3 ? 4 : 2, nc);
  for (std::size_t c = 0; c < nc; ++c) {
    out += fmt::format("{}", c + 1);
    for (int k = 0; k < corners(mesh); ++k) out += fmt::format(" {}", mesh.cells[c][static_cast<std::size_t>(k)] + 1);
    out += '\n';
  }
  out += "$EndElements\n";
  return out;
}

std::string vtuMeshText(const Mesh& mesh) {
  const int k = corners(mesh);
  std::string out = fmt::format(
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n"
      "      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n",
      mesh.vertexCount(), mesh.cells.size());
  for (const Vec3& p : mesh.positions) out += fmt::format("{} {} {}\n", p.x, p.y, p.z);
  out += "        </DataArray>\n      </Points>\n      <Cells>\n"
         "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const Cell& c : mesh.cells) {
    for (int i = 0; i < k; ++i) out += fmt::format("{}{}", i ? " " : "", c[static_cast<std::size_t>(i)]);
    out += '\n';
  }
  out += "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < mesh.cells.size(); ++c) out += fmt::format("{}\n", (c + 1) * static_cast<std::size_t>(k));
  // VTK cell types: 10 = tetrahedron, 5 = triangle.
  out += "        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  const char* type = mesh.dimension == 3 ? "10\n" : "5\n";
  for (std::size_t c = 0; c < mesh.cells.size(); ++c) out += type;
  out += "        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  return out;
}

Status writeMesh(const Mesh& mesh, const std::string& path) {
  if (path.ends_with(".msh")) return writeFileAtomic(path, gmshText(mesh));
  if (path.ends_with(".vtu")) return writeFileAtomic(path, vtuMeshText(mesh));
  return Error{"'" + path + "': the mesh file name must end in .msh (Gmsh 4.1) or .vtu (VTK XML)"};
}

}  // namespace rheo
