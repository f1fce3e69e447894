// Mesh validation: every defect named.
#include <gtest/gtest.h>

#include "rheo/mesh.hpp"

namespace rheo {
namespace {

Mesh oneTet() {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.cells = {{0, 1, 2, 3}};
  m.edges = edgesFromCells(m.cells);
  return m;
}

std::string errorOf(const Mesh& m) {
  auto s = validateMesh(m, "part.msh");
  return s ? "" : s.error().message;
}

TEST(MeshValidation, AcceptsGoodTet) {
  EXPECT_EQ(errorOf(oneTet()), "");
  EXPECT_EQ(oneTet().edgeCount(), 6u);
}

TEST(MeshValidation, Inverted) {
  Mesh m = oneTet();
  std::swap(m.cells[0][2], m.cells[0][3]);
  EXPECT_NE(errorOf(m).find("part.msh: tetrahedron 0 (vertices 0 1 3 2) is inverted"), std::string::npos) << errorOf(m);
}

TEST(MeshValidation, Degenerate) {
  Mesh m = oneTet();
  m.positions[3] = {1, 1, 0};
  EXPECT_NE(errorOf(m).find("degenerate"), std::string::npos);
}

TEST(MeshValidation, Duplicate) {
  Mesh m = oneTet();
  m.cells.push_back({1, 0, 3, 2});
  EXPECT_NE(errorOf(m).find("tetrahedron 1 (vertices 1 0 3 2) duplicates tetrahedron 0"), std::string::npos) << errorOf(m);
}

TEST(MeshValidation, UnusedVertex) {
  Mesh m = oneTet();
  m.positions.push_back({5, 5, 5});
  EXPECT_NE(errorOf(m).find("vertex 4 is used by no cell"), std::string::npos);
}

TEST(MeshValidation, OutOfRange) {
  Mesh m = oneTet();
  m.cells[0][3] = 9;
  EXPECT_NE(errorOf(m).find("names vertex 9"), std::string::npos);
}

TEST(MeshValidation, ZeroLengthEdge) {
  // Two triangles sharing no edge geometrically but with coincident vertices.
  Mesh m;
  m.dimension = 2;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}};
  m.cells = {{0, 1, 2, kNoVertex}, {1, 3, 4, kNoVertex}};
  m.edges = edgesFromCells(m.cells);
  const std::string e = errorOf(m);
  EXPECT_TRUE(e.find("zero length") != std::string::npos || e.find("degenerate") != std::string::npos) << e;
}

TEST(MeshValidation, NonFiniteCoordinate) {
  Mesh m = oneTet();
  m.positions[2].y = std::nan("");
  EXPECT_NE(errorOf(m).find("vertex 2 has a non-finite coordinate"), std::string::npos);
}

}  // namespace
}  // namespace rheo
