// rheo mesh export's writers: a Gmsh 4.1 file read back gives the same mesh
// (positions bit for bit, cells, edges); bad names and unwritable paths are
// errors naming the path. The VTU text is checked by meshio
// (check_mesh_export.py, run from tests/cli/mesh_export_checks.sh).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "rheo/mesh.hpp"

namespace rheo {
namespace {

namespace fs = std::filesystem;

std::string tempPath(const std::string& name) {
  return (fs::temp_directory_path() / ("rheo_mesh_export_" + std::to_string(::getpid()) + "_" + name)).string();
}

// Writes the mesh as .msh, reads it back and compares everything readGmsh keeps.
void expectRoundTrip(const Mesh& mesh, const std::string& name) {
  const std::string path = tempPath(name + ".msh");
  ASSERT_TRUE(writeMesh(mesh, path).ok());
  auto back = readGmsh(path);
  fs::remove(path);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->dimension, mesh.dimension);
  ASSERT_EQ(back->vertexCount(), mesh.vertexCount());
  for (std::size_t i = 0; i < mesh.vertexCount(); ++i)
    for (std::size_t c = 0; c < 3; ++c) ASSERT_EQ(back->positions[i][c], mesh.positions[i][c]) << i;
  EXPECT_EQ(back->cells, mesh.cells);
  EXPECT_EQ(back->edges, mesh.edges);
  EXPECT_FALSE(back->lattice) << "a read mesh is no generated lattice (so engines take their general path)";
}

TEST(MeshExport, LatticeRoundTripsThroughGmsh) {
  expectRoundTrip(makeLattice3D(4, 3, 5, 0.37), "lattice3d");
  expectRoundTrip(makeLattice2D(5, 4, 0.1), "lattice2d");
}

TEST(MeshExport, ImportedMeshRoundTripsThroughGmsh) {
  auto mesh = readGmsh(std::string(RHEO_TEST_DATA_DIR) + "/meshes/ellipsoid_41.msh");
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  expectRoundTrip(*mesh, "ellipsoid");
}

TEST(MeshExport, VtuListsEveryCell) {
  const Mesh mesh = makeLattice3D(3, 3, 3, 1.0);
  const std::string text = vtuMeshText(mesh);
  EXPECT_NE(text.find("NumberOfPoints=\"27\" NumberOfCells=\"" + std::to_string(mesh.cells.size()) + "\""),
            std::string::npos);
  std::size_t tets = 0;
  for (std::size_t at = text.find("\n10\n"); at != std::string::npos; at = text.find("\n10\n", at + 3)) ++tets;
  EXPECT_EQ(tets, mesh.cells.size());
}

TEST(MeshExport, BadNamesAndPathsAreErrorsNamingThePath) {
  const Mesh mesh = makeLattice3D(2, 2, 2, 1.0);
  auto st = writeMesh(mesh, tempPath("mesh.obj"));
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("mesh.obj"), std::string::npos) << st.error().message;
  st = writeMesh(mesh, "/nonexistent-dir/mesh.msh");
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("/nonexistent-dir/mesh.msh"), std::string::npos) << st.error().message;
}

}  // namespace
}  // namespace rheo
