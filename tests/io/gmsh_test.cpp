// Tests of the Gmsh reader (rheo::readGmsh).
// Real meshes: tests/data/meshes, made by the gmsh program with
// scripts/make-test-meshes.sh, which also records gmsh's own counts in
// counts.txt. Small hand-written files (ASCII and binary, both byte orders)
// check tag mapping, skipping and every error message.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "rheo/mesh.hpp"

namespace fs = std::filesystem;
using rheo::Cell;
using rheo::Mesh;
using rheo::Vec3;

namespace {

// --- helpers ----------------------------------------------------------------

std::string meshPath(const std::string& name) { return std::string(RHEO_TEST_DATA_DIR) + "/meshes/" + name; }

/// Counts that gmsh itself reported for a committed mesh (counts.txt).
struct GmshCounts {
  std::size_t nodes = 0, tetrahedra = 0, triangles = 0;
};

GmshCounts gmshCounts(const std::string& name) {
  std::ifstream in(meshPath("counts.txt"));
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string key;
    GmshCounts c;
    if (s >> key >> c.nodes >> c.tetrahedra >> c.triangles && key == name) return c;
  }
  ADD_FAILURE() << "no counts for " << name << " in " << meshPath("counts.txt");
  return {};
}

Mesh load(const std::string& path) {
  auto r = rheo::readGmsh(path);
  if (!r) {
    ADD_FAILURE() << r.error().message;
    return {};
  }
  return std::move(r).value();
}

/// Same dimension, cells and edges, and bitwise the same positions.
void expectIdentical(const Mesh& a, const Mesh& b, const std::string& what) {
  EXPECT_EQ(a.dimension, b.dimension) << what;
  ASSERT_EQ(a.positions.size(), b.positions.size()) << what;
  for (std::size_t i = 0; i < a.positions.size(); ++i) {
    for (std::size_t k = 0; k < 3; ++k) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(a.positions[i][k]), std::bit_cast<std::uint64_t>(b.positions[i][k]))
          << what << ": vertex " << i << " component " << k;
    }
  }
  EXPECT_EQ(a.cells, b.cells) << what;
  EXPECT_EQ(a.edges, b.edges) << what;
}

/// Faces of the cells: total unique, and those used by one cell only (boundary).
struct FaceCount {
  std::size_t unique = 0, boundary = 0;
};

FaceCount countFaces(const std::vector<Cell>& cells) {
  std::map<std::array<std::uint32_t, 3>, int> uses;
  for (const Cell& c : cells) {
    for (int skip = 0; skip < 4; ++skip) {
      std::array<std::uint32_t, 3> f{};
      int n = 0;
      for (int k = 0; k < 4; ++k) {
        if (k != skip) f[static_cast<std::size_t>(n++)] = c[static_cast<std::size_t>(k)];
      }
      std::sort(f.begin(), f.end());
      ++uses[f];
    }
  }
  FaceCount r;
  r.unique = uses.size();
  for (const auto& [face, n] : uses) r.boundary += n == 1 ? 1 : 0;
  return r;
}

/// A fresh directory for hand-written files, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    static int counter = 0;
    path_ = fs::temp_directory_path() / ("rheo_gmsh_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string write(const std::string& name, const std::string& bytes) const {
    const std::string p = (path_ / name).string();
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }

 private:
  fs::path path_;
};

/// The error message of reading `path`; fails the test when reading succeeds.
std::string errorOf(const std::string& path) {
  auto r = rheo::readGmsh(path);
  if (r) {
    ADD_FAILURE() << path << " was read without error";
    return {};
  }
  EXPECT_EQ(r.error().message.find('\n'), std::string::npos) << "not one line: " << r.error().message;
  return r.error().message;
}

void expectContains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in: " << text;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// --- two tetrahedra, hand-written ----------------------------------------------
// Node tags are not contiguous and not in file order; node 99 is used only by
// a point element, so it is dropped. In file order the kept nodes are
// 30 10 50 20 40, which become vertices 0-4.

const char* const kTwoTets41 =
    "$MeshFormat\n"            // 1
    "4.1 0 8\n"                // 2
    "$EndMeshFormat\n"         // 3
    "$Comments\n"              // 4
    "an unknown section\n"     // 5
    "$EndComments\n"           // 6
    "$Nodes\n"                 // 7
    "2 6 10 99\n"              // 8
    "0 7 0 1\n"                // 9
    "99\n"                     // 10
    "5 5 5\n"                  // 11
    "3 1 0 5\n"                // 12
    "30\n"                     // 13
    "10\n"                     // 14
    "50\n"                     // 15
    "20\n"                     // 16
    "40\n"                     // 17
    "0 1 0\n"                  // 18  node 30
    "0 0 0\n"                  // 19  node 10
    "1 1 1\n"                  // 20  node 50
    "1 0 0\n"                  // 21  node 20
    "0 0 1\n"                  // 22  node 40
    "$EndNodes\n"              // 23
    "$Elements\n"              // 24
    "3 4 1 9\n"                // 25
    "0 7 15 1\n"               // 26
    "1 99\n"                   // 27
    "3 1 4 2\n"                // 28
    "1 10 20 30 40\n"          // 29
    "2 20 30 40 50\n"          // 30
    "3 1 200 1\n"              // 31  a type this reader does not know: skipped
    "9 10 20 30 40 50 99\n"    // 32
    "$EndElements\n";          // 33

const char* const kTwoTets22 =
    "$MeshFormat\n"
    "2.2 0 8\n"
    "$EndMeshFormat\n"
    "$PhysicalNames\n"
    "1\n"
    "3 1 \"two tets\"\n"
    "$EndPhysicalNames\n"
    "$Nodes\n"
    "6\n"
    "99 5 5 5\n"
    "30 0 1 0\n"
    "10 0 0 0\n"
    "50 1 1 1\n"
    "20 1 0 0\n"
    "40 0 0 1\n"
    "$EndNodes\n"
    "$Elements\n"
    "5\n"
    "1 15 2 0 7 99\n"
    "5 1 2 0 1 10 20\n"
    "6 200 2 0 1 10 20 30 40 50 99\n"  // a type this reader does not know: skipped
    "7 4 2 1 1 10 20 30 40\n"
    "8 4 2 1 1 20 30 40 50\n"
    "$EndElements\n";

Mesh expectedTwoTets() {
  Mesh m;
  m.dimension = 3;
  m.positions = {{0, 1, 0}, {0, 0, 0}, {1, 1, 1}, {1, 0, 0}, {0, 0, 1}};
  m.cells = {Cell{1, 3, 0, 4}, Cell{3, 0, 4, 2}};
  m.edges = rheo::edgesFromCells(m.cells);
  return m;
}

/// Little writer of binary MSH files in either byte order.
class BinaryWriter {
 public:
  explicit BinaryWriter(bool bigEndian, int sizeT = 8) : big_(bigEndian), sizeT_(sizeT) {}
  BinaryWriter& text(const std::string& s) { out_ += s; return *this; }
  BinaryWriter& i32(std::int32_t v) { return put(v); }
  /// A size_t of the file's data size.
  BinaryWriter& u64(std::uint64_t v) { return sizeT_ == 4 ? put(static_cast<std::uint32_t>(v)) : put(v); }
  BinaryWriter& f64(double v) { return put(v); }
  BinaryWriter& xyz(const Vec3& p) { return f64(p.x).f64(p.y).f64(p.z); }
  const std::string& bytes() const { return out_; }

 private:
  template <class T>
  BinaryWriter& put(T v) {
    std::array<char, sizeof(T)> b{};
    std::memcpy(b.data(), &v, sizeof(T));
    if (big_ == (std::endian::native == std::endian::little)) std::reverse(b.begin(), b.end());
    out_.append(b.data(), b.size());
    return *this;
  }
  bool big_;
  int sizeT_;
  std::string out_;
};

const std::array<std::uint64_t, 5> kTags = {30, 10, 50, 20, 40};
const std::array<Vec3, 5> kCoords = {Vec3{0, 1, 0}, Vec3{0, 0, 0}, Vec3{1, 1, 1}, Vec3{1, 0, 0}, Vec3{0, 0, 1}};

/// kTwoTets41 as MSH 4.1 binary, with $Entities and parametric coordinates;
/// size_t values take `sizeT` bytes (the data-size field).
std::string twoTets41Binary(bool bigEndian, int sizeT = 8) {
  BinaryWriter w(bigEndian, sizeT);
  w.text("$MeshFormat\n4.1 1 " + std::to_string(sizeT) + "\n").i32(1).text("\n$EndMeshFormat\n");
  w.text("$PhysicalNames\n1\n3 1 \"two tets\"\n$EndPhysicalNames\n");
  w.text("$Entities\n").u64(1).u64(0).u64(0).u64(1);
  w.i32(7).xyz({5, 5, 5}).u64(0);                                                // point 7
  w.i32(1).xyz({0, 0, 0}).xyz({1, 1, 1}).u64(1).i32(1).u64(0);                   // volume 1
  w.text("\n$EndEntities\n$Nodes\n").u64(2).u64(6).u64(10).u64(99);
  w.i32(0).i32(7).i32(0).u64(1).u64(99).xyz({5, 5, 5});
  w.i32(3).i32(1).i32(1).u64(5);  // parametric: u v w after each x y z
  for (const auto t : kTags) w.u64(t);
  for (const auto& p : kCoords) w.xyz(p).f64(0.25).f64(0.5).f64(0.75);
  w.text("\n$EndNodes\n$Elements\n").u64(2).u64(3).u64(1).u64(3);
  w.i32(0).i32(7).i32(15).u64(1).u64(1).u64(99);
  w.i32(3).i32(1).i32(4).u64(2);
  w.u64(1).u64(10).u64(20).u64(30).u64(40);
  w.u64(2).u64(20).u64(30).u64(40).u64(50);
  w.text("\n$EndElements\n");
  return w.bytes();
}

/// kTwoTets22 as MSH 2.2 binary (element blocks of type, count, tag count).
std::string twoTets22Binary(bool bigEndian) {
  BinaryWriter w(bigEndian);
  w.text("$MeshFormat\n2.2 1 8\n").i32(1).text("\n$EndMeshFormat\n$Nodes\n6\n");
  w.i32(99).xyz({5, 5, 5});
  for (std::size_t i = 0; i < kTags.size(); ++i) w.i32(static_cast<std::int32_t>(kTags[i])).xyz(kCoords[i]);
  w.text("\n$EndNodes\n$Elements\n4\n");
  w.i32(15).i32(1).i32(2).i32(1).i32(0).i32(7).i32(99);
  w.i32(1).i32(1).i32(2).i32(5).i32(0).i32(1).i32(10).i32(20);
  w.i32(4).i32(2).i32(2);
  w.i32(7).i32(1).i32(1).i32(10).i32(20).i32(30).i32(40);
  w.i32(8).i32(1).i32(1).i32(20).i32(30).i32(40).i32(50);
  w.text("\n$EndElements\n");
  return w.bytes();
}

// --- meshes made by gmsh --------------------------------------------------------

TEST(GmshFiles, EllipsoidEncodingsGiveIdenticalMeshes) {
  const Mesh ref = load(meshPath("ellipsoid_41.msh"));
  ASSERT_FALSE(ref.positions.empty());
  for (const char* name : {"ellipsoid_41b.msh", "ellipsoid_22.msh", "ellipsoid_22b.msh", "ellipsoid_41p.msh"}) {
    expectIdentical(ref, load(meshPath(name)), name);
  }
}

TEST(GmshFiles, EllipsoidMatchesGmshCountsAndEuler) {
  const Mesh m = load(meshPath("ellipsoid_41.msh"));
  const GmshCounts g = gmshCounts("ellipsoid");
  EXPECT_EQ(m.dimension, 3);
  EXPECT_EQ(m.vertexCount(), g.nodes);
  EXPECT_EQ(m.cells.size(), g.tetrahedra);
  const FaceCount f = countFaces(m.cells);
  // The boundary faces are the surface triangles gmsh saved (and skipped here).
  EXPECT_EQ(f.boundary, g.triangles);
  // A solid ball: V - E + F - T = 1.
  EXPECT_EQ(static_cast<long>(m.vertexCount() + f.unique) - static_cast<long>(m.edgeCount() + m.cells.size()), 1);
}

TEST(GmshFiles, EllipsoidTetrahedraArePositiveAndFillTheEllipsoid) {
  const Mesh m = load(meshPath("ellipsoid_41b.msh"));
  double volume = 0.0;
  for (const Cell& c : m.cells) {
    const double v = rheo::tetVolume(m, c);
    EXPECT_GT(v, 0.0);
    volume += v;
  }
  // Semi-axes 0.10 x 0.065 x 0.04 m; the inscribed polyhedron is a little smaller.
  const double exact = 4.0 / 3.0 * std::numbers::pi * 0.10 * 0.065 * 0.04;
  EXPECT_LT(volume, exact);
  EXPECT_GT(volume, 0.95 * exact);
  // Every node inside the ellipsoid; report the range of (x/a)^2 + (y/b)^2 + (z/c)^2.
  double lo = 2.0, hi = 0.0;
  for (const Vec3& p : m.positions) {
    const double r = p.x * p.x / 0.01 + p.y * p.y / (0.065 * 0.065) + p.z * p.z / (0.04 * 0.04);
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  EXPECT_LE(hi, 1.0 + 1e-9);
  EXPECT_LT(lo, 0.5);
  // ... and the corners of boundary faces on its surface.
  std::map<std::array<std::uint32_t, 3>, int> uses;
  for (const Cell& c : m.cells) {
    for (const auto& f : {std::array{c[0], c[1], c[2]}, std::array{c[0], c[1], c[3]},
                          std::array{c[0], c[2], c[3]}, std::array{c[1], c[2], c[3]}}) {
      auto key = f;
      std::sort(key.begin(), key.end());
      ++uses[key];
    }
  }
  for (const auto& [face, n] : uses) {
    if (n != 1) continue;
    for (const std::uint32_t v : face) {
      const Vec3& p = m.positions[v];
      EXPECT_NEAR(p.x * p.x / 0.01 + p.y * p.y / (0.065 * 0.065) + p.z * p.z / (0.04 * 0.04), 1.0, 1e-9);
    }
  }
}

TEST(GmshFiles, DiscIsTwoDimensional) {
  const Mesh m = load(meshPath("disc_41.msh"));
  for (const char* name : {"disc_41b.msh", "disc_22.msh", "disc_22b.msh"}) expectIdentical(m, load(meshPath(name)), name);
  const GmshCounts g = gmshCounts("disc");
  EXPECT_EQ(m.dimension, 2);
  EXPECT_EQ(m.vertexCount(), g.nodes);
  EXPECT_EQ(m.cells.size(), g.triangles);
  double area = 0.0;
  for (const Cell& c : m.cells) {
    EXPECT_EQ(c[3], rheo::kNoVertex);
    const Vec3 n = cross(m.positions[c[1]] - m.positions[c[0]], m.positions[c[2]] - m.positions[c[0]]);
    area += 0.5 * std::abs(n.z);
  }
  for (const Vec3& p : m.positions) EXPECT_EQ(p.z, 0.0);
  // A disc: V - E + F = 1.
  EXPECT_EQ(static_cast<long>(m.vertexCount() + m.cells.size()) - static_cast<long>(m.edgeCount()), 1);
  const double exact = std::numbers::pi * 0.05 * 0.05;
  EXPECT_LT(area, exact);
  EXPECT_GT(area, 0.98 * exact);
}

TEST(GmshFiles, FineEllipsoidForPartitionerAndEngineTests) {
  const Mesh m = load(meshPath("ellipsoid_fine.msh"));
  const GmshCounts g = gmshCounts("ellipsoid_fine");
  EXPECT_EQ(m.vertexCount(), g.nodes);
  EXPECT_EQ(m.cells.size(), g.tetrahedra);
  EXPECT_GE(m.edgeCount(), 20000u);
  EXPECT_LE(m.edgeCount(), 50000u);
  const FaceCount f = countFaces(m.cells);
  EXPECT_EQ(static_cast<long>(m.vertexCount() + f.unique) - static_cast<long>(m.edgeCount() + m.cells.size()), 1);
  for (const Cell& c : m.cells) ASSERT_GT(rheo::tetVolume(m, c), 0.0);
}

// --- hand-written files: tags, skipping, encodings ------------------------------

TEST(GmshHandWritten, MapsTagsAndDropsUnusedNodesInAllEncodings) {
  TempDir dir;
  const Mesh want = expectedTwoTets();
  expectIdentical(want, load(dir.write("a41.msh", kTwoTets41)), "4.1 ASCII");
  expectIdentical(want, load(dir.write("a22.msh", kTwoTets22)), "2.2 ASCII");
  for (const bool big : {false, true}) {
    const std::string order = big ? "big-endian" : "little-endian";
    expectIdentical(want, load(dir.write("b41.msh", twoTets41Binary(big))), "4.1 binary " + order);
    expectIdentical(want, load(dir.write("b22.msh", twoTets22Binary(big))), "2.2 binary " + order);
    expectIdentical(want, load(dir.write("b41s4.msh", twoTets41Binary(big, 4))), "4.1 binary 4-byte size_t " + order);
  }
  EXPECT_EQ(want.edgeCount(), 9u);
}

TEST(GmshHandWritten, WindowsLineEndingsAndPlanarTrianglesAtAnyZ) {
  TempDir dir;
  std::string crlf;
  for (const char ch : std::string(kTwoTets41)) crlf += ch == '\n' ? std::string("\r\n") : std::string(1, ch);
  expectIdentical(expectedTwoTets(), load(dir.write("crlf.msh", crlf)), "CRLF");

  const Mesh m = load(dir.write("tri.msh",
                                "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 4 1 4\n2 1 0 4\n1\n2\n3\n4\n"
                                "0 0 0.5\n1 0 0.5\n0 1 0.5\n1 1 0.5\n$EndNodes\n$Elements\n2 3 1 3\n"
                                "1 1 1 1\n3 1 2\n2 1 2 2\n1 1 2 3\n2 2 4 3\n$EndElements\n"));
  EXPECT_EQ(m.dimension, 2);
  EXPECT_EQ(m.cells, (std::vector<Cell>{{0, 1, 2, rheo::kNoVertex}, {1, 3, 2, rheo::kNoVertex}}));
  for (const Vec3& p : m.positions) EXPECT_EQ(p.z, 0.0);
  EXPECT_EQ(m.edgeCount(), 5u);
}

// --- error messages name the file and the line or byte ---------------------------

TEST(GmshErrors, MissingFile) {
  const std::string path = "/nonexistent/dir/mesh.msh";
  const std::string e = errorOf(path);
  expectContains(e, path + ": cannot open mesh file");
}

TEST(GmshErrors, TruncatedAscii) {
  TempDir dir;
  const std::string text(kTwoTets41);
  const std::string p = dir.write("t.msh", text.substr(0, text.find("1 0 0\n") + 3));  // ends "1 0" on line 21
  const std::string e = errorOf(p);
  expectContains(e, p + ":21: in $Nodes: file ends where a z coordinate was expected");
  const std::string p2 = dir.write("t2.msh", text.substr(0, text.find("$EndElements")));
  expectContains(errorOf(p2), p2 + ":33: in $Elements: file ends where $EndElements was expected");
}

TEST(GmshErrors, TruncatedBinaryNamesByteOffset) {
  TempDir dir;
  const std::string full = twoTets41Binary(false);
  const std::string cut = full.substr(0, full.find("$EndNodes") - 20);
  const std::string e = errorOf(dir.write("b.msh", cut));
  // The last node's u starts 5 bytes before the cut.
  expectContains(e, "b.msh: byte " + std::to_string(cut.size() - 5) + ": in $Nodes: file ends where a parametric coordinate");
  // A real gmsh file cut in half.
  std::ifstream in(meshPath("ellipsoid_41b.msh"), std::ios::binary);
  const std::string real((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string p = dir.write("half.msh", real.substr(0, real.size() / 2));
  expectContains(errorOf(p), p + ": byte ");
  expectContains(errorOf(p), "truncated");
}

TEST(GmshErrors, UnsupportedVersions) {
  TempDir dir;
  for (const char* v : {"3.0", "4.0", "2.1", "4"}) {
    const std::string p = dir.write("v.msh", replaced(kTwoTets41, "4.1 0 8", std::string(v) + " 0 8"));
    const std::string e = errorOf(p);
    expectContains(e, p + ":2: in $MeshFormat: MSH version " + v + " is not supported");
    expectContains(e, "4.1 and 2.2");
  }
  const std::string p = dir.write("x.msh", "solid cube\nendsolid\n");
  expectContains(errorOf(p), p + ":1: not a Gmsh MSH file");
}

TEST(GmshErrors, BadNumberAndCounts) {
  TempDir dir;
  const std::string p = dir.write("n.msh", replaced(kTwoTets41, "1 0 0\n", "1 O 0\n"));
  expectContains(errorOf(p), p + ":21: in $Nodes: expected a y coordinate, found 'O'");
  const std::string q = dir.write("c.msh", replaced(kTwoTets41, "2 6 10 99", "2 7 10 99"));
  expectContains(errorOf(q), q + ":8: in $Nodes: header declares 7 nodes but its blocks hold 6");
  const std::string r = dir.write("e.msh", replaced(kTwoTets22, "5\n1 15", "4\n1 15"));
  expectContains(errorOf(r), r + ":23: in $Elements: expected $EndElements, found '8'");
}

TEST(GmshErrors, BadEndiannessMarker) {
  TempDir dir;
  std::string bytes = twoTets41Binary(false);
  bytes[20] = 2;  // the int 1 after "$MeshFormat\n4.1 1 8\n"
  expectContains(errorOf(dir.write("m.msh", bytes)), "m.msh: byte 20: in $MeshFormat: endianness marker is 0x00000002");
}

TEST(GmshErrors, UndefinedNodeTag) {
  TempDir dir;
  const std::string p = dir.write("u.msh", replaced(kTwoTets41, "2 20 30 40 50", "2 20 30 40 51"));
  expectContains(errorOf(p), p + ":30: element 2 uses node tag 51, which $Nodes does not define");
  std::string bin = twoTets22Binary(false);
  const std::string fifty = BinaryWriter(false).i32(50).bytes();
  bin.replace(bin.rfind(fifty), 4, BinaryWriter(false).i32(51).bytes());
  const std::string b = dir.write("u22.msh", bin);
  const std::size_t elementAt = bin.rfind(BinaryWriter(false).i32(8).i32(1).i32(1).bytes());
  expectContains(errorOf(b), b + ": byte " + std::to_string(elementAt) + ": element 8 uses node tag 51");
}

TEST(GmshErrors, DuplicateNodeTag) {
  TempDir dir;
  const std::string p = dir.write("d.msh", replaced(kTwoTets22, "50 1 1 1", "30 1 1 1"));
  expectContains(errorOf(p), p + ":13: in $Nodes: node tag 30 defined twice");
}

TEST(GmshErrors, InvertedTetrahedron) {
  TempDir dir;
  const std::string p = dir.write("i.msh", replaced(kTwoTets41, "1 10 20 30 40", "1 20 10 30 40"));
  const std::string e = errorOf(p);
  expectContains(e, p + ":29: element 1: tetrahedron 0");
  expectContains(e, "inverted");
}

TEST(GmshErrors, DuplicateTetrahedron) {
  TempDir dir;
  // An even permutation of element 1's corners: same tetrahedron, positive volume.
  const std::string p = dir.write("dup.msh", replaced(kTwoTets41, "2 20 30 40 50", "2 20 10 40 30"));
  const std::string e = errorOf(p);
  expectContains(e, p + ":30: element 2: tetrahedron 1");
  expectContains(e, "duplicates tetrahedron 0");
}

TEST(GmshErrors, CoincidentNodes) {
  TempDir dir;
  // Node 50 moved onto node 20: tetrahedron 2 collapses (a zero-length edge).
  const std::string p = dir.write("z.msh", replaced(kTwoTets41, "1 1 1\n", "1 0 0\n"));
  const std::string e = errorOf(p);
  expectContains(e, p + ":30: element 2: tetrahedron 1");
  expectContains(e, "degenerate");
  // Two nodes at one place that share no cell: the mesh would fall apart there.
  std::string split = replaced(kTwoTets22, "6\n99", "7\n60 1 0 0\n99");
  split = replaced(split, "8 4 2 1 1 20 30 40 50", "8 4 2 1 1 60 30 40 50");
  const std::string q = dir.write("s.msh", split);
  expectContains(errorOf(q), q + ":15: node 20 and node 60 share the position (1, 0, 0)");
}

TEST(GmshErrors, NonPlanarTrianglesOnly) {
  TempDir dir;
  const std::string p = dir.write("np.msh",
                                  "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 4 1 4\n2 1 0 4\n1\n2\n3\n4\n"
                                  "0 0 0\n1 0 0\n0 1 0\n1 1 0.5\n$EndNodes\n$Elements\n1 2 1 2\n"
                                  "2 1 2 2\n1 1 2 3\n2 2 4 3\n$EndElements\n");
  const std::string e = errorOf(p);
  expectContains(e, p + ":14: node 4 has z = 0.5 but node 1 has z = 0");
  expectContains(e, "tetrahedra");
}

TEST(GmshErrors, NoTetrahedraOrTriangles) {
  TempDir dir;
  const std::string p = dir.write("l.msh",
                                  "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n2\n1 0 0 0\n2 1 0 0\n$EndNodes\n"
                                  "$Elements\n2\n1 15 0 1\n2 1 0 1 2\n$EndElements\n");
  expectContains(errorOf(p), p + ": no 4-node tetrahedra (type 4) or 3-node triangles (type 2); element types found: 1, 15");
  const std::string q = dir.write("e.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n0 0 0 0\n$EndNodes\n");
  expectContains(errorOf(q), q + ": the file has no $Elements section");
  const std::string r = dir.write("s.msh", replaced(kTwoTets41, "$EndComments", "$EndComment"));
  expectContains(errorOf(r), r + ":4: section $Comments has no $EndComments");
}

}  // namespace
