// Tests of the run outputs: base64, atomic writes, metrics, VTU/PVD, CSVs.
// The series written by OutputPythonCheck.WritesSeries is read back by an
// independent reader (tests/io/check_vtu.py, meshio) in a CTest fixture.

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

#include <gtest/gtest.h>

#include "rheo/output.hpp"

#include <zlib.h>

namespace fs = std::filesystem;
using rheo::Edge;
using rheo::Model;
using rheo::State;
using rheo::Vec3;

namespace {

// --- helpers ----------------------------------------------------------------

/// A fresh empty directory under the system temp dir, removed on destruction.
class TempDir {
 public:
  TempDir() {
    static int counter = 0;
    path_ = fs::temp_directory_path() /
            ("rheo_output_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  std::string str(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> listDir(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) parts.push_back(cur);
  return parts;
}

/// strtod of a whole field; fails the test when anything is left over.
double parseDouble(const std::string& field) {
  char* end = nullptr;
  const double v = std::strtod(field.c_str(), &end);
  EXPECT_EQ(*end, '\0') << "field '" << field << "'";
  return v;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::uint64_t littleU64(const std::string& bytes, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(i)]);
  return v;
}

/// The payload of the DataArray called `name` in a file with raw appended
/// data (its UInt64 byte count checked and stripped), or with zlib blocks
/// (vtkZLibDataCompressor: header [blocks, block size, last size, sizes...]).
std::string dataArrayBytes(const std::string& vtu, const std::string& name) {
  const std::size_t at = vtu.find("Name=\"" + name + "\"");
  EXPECT_NE(at, std::string::npos) << name;
  if (at == std::string::npos) return {};
  const std::size_t tagEnd = vtu.find('>', at);
  const std::size_t off = vtu.find("offset=\"", at);
  EXPECT_LT(off, tagEnd) << name << ": not appended";
  EXPECT_NE(vtu.substr(at, tagEnd - at).find("format=\"appended\""), std::string::npos) << name;
  const std::size_t offset = std::stoull(vtu.substr(off + 8));
  const std::size_t data = vtu.find("<AppendedData encoding=\"raw\">");
  EXPECT_NE(data, std::string::npos);
  const std::size_t base = vtu.find('_', data) + 1 + offset;
  if (vtu.find("compressor=\"vtkZLibDataCompressor\"") == std::string::npos) {
    const std::uint64_t count = littleU64(vtu, base);
    EXPECT_LE(base + 8 + count, vtu.size()) << name;
    return vtu.substr(base + 8, count);
  }
  const std::uint64_t blocks = littleU64(vtu, base), blockSize = littleU64(vtu, base + 8);
  const std::uint64_t last = littleU64(vtu, base + 16);
  std::string out;
  std::size_t at2 = base + 8 * (3 + blocks);
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::uint64_t csize = littleU64(vtu, base + 8 * (3 + b));
    uLongf len = static_cast<uLongf>(blockSize);
    std::string buf(blockSize, '\0');
    EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(buf.data()), &len,
                         reinterpret_cast<const Bytef*>(vtu.data() + at2), static_cast<uLong>(csize)),
              Z_OK)
        << name;
    EXPECT_EQ(len, b + 1 == blocks && last != 0 ? last : blockSize) << name;
    out.append(buf.data(), len);
    at2 += csize;
  }
  return out;
}

template <class T>
std::vector<T> decodeArray(const std::string& vtu, const std::string& name) {
  const std::string bytes = dataArrayBytes(vtu, name);
  std::vector<T> values(bytes.size() / sizeof(T));
  if (!values.empty()) std::memcpy(values.data(), bytes.data(), values.size() * sizeof(T));  // host is little-endian
  return values;
}

/// Three vertices, three edges; rest lengths deliberately differ from the
/// rest geometry on two edges so the metrics must use Model::restLength.
Model triangleModel() {
  Model m;
  m.mesh.dimension = 2;
  m.mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.mesh.cells = {{0, 1, 2, rheo::kNoVertex}};
  m.mesh.edges = {{0, 1}, {0, 2}, {1, 2}};
  m.mass = {1.0, 2.0, 3.0};
  m.material.assign(3, rheo::Material{});
  m.restLength = {4.0, 1.0, 1.2};
  m.fixed = {0, 1, 0};
  m.step = 0.002;
  return m;
}

/// Displacements (0.3,0.4,0), 0, (0,0.6,0.8): |d| = 0.5, 0, 1.
State triangleState() {
  State s;
  s.x = {{0.3, 0.4, 0.0}, {1.0, 0.0, 0.0}, {0.0, 1.6, 0.8}};
  s.v = {{1.0, 0.0, 0.0}, {0.0, 2.0, 0.0}, {0.0, 0.0, -1.0}};
  s.lv = {3.5, 1.25, 1.0};
  s.stepIndex = 250;
  return s;
}

}  // namespace

// --- writeFileAtomic --------------------------------------------------------

TEST(WriteFileAtomic, WritesAndReplacesLeavingNoTemporary) {
  TempDir dir;
  const std::string path = dir.str("out.txt");
  ASSERT_TRUE(rheo::writeFileAtomic(path, "first\n").ok());
  EXPECT_EQ(readFile(path), "first\n");
  const std::string big(1 << 20, 'x');
  ASSERT_TRUE(rheo::writeFileAtomic(path, big).ok());
  EXPECT_EQ(readFile(path), big);
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"out.txt"});
}

TEST(WriteFileAtomic, MissingDirectoryNamesPathAndReason) {
  TempDir dir;
  const std::string path = dir.str("no/such/dir/out.txt");
  const rheo::Status s = rheo::writeFileAtomic(path, "x");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find(path), std::string::npos) << s.error().message;
  EXPECT_NE(s.error().message.find(std::strerror(ENOENT)), std::string::npos) << s.error().message;
  EXPECT_TRUE(listDir(dir.path()).empty());
}

TEST(WriteFileAtomic, ParentIsAFile) {
  TempDir dir;
  ASSERT_TRUE(rheo::writeFileAtomic(dir.str("plain"), "x").ok());
  const std::string path = dir.str("plain/out.txt");
  const rheo::Status s = rheo::writeFileAtomic(path, "y");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find(path), std::string::npos);
  EXPECT_NE(s.error().message.find(std::strerror(ENOTDIR)), std::string::npos) << s.error().message;
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"plain"});
}

TEST(WriteFileAtomic, FailedRenameRemovesTemporary) {
  // The temporary file is written, then rename onto a non-empty directory fails.
  TempDir dir;
  fs::create_directories(dir.path() / "target" / "inside");
  const std::string path = dir.str("target");
  const rheo::Status s = rheo::writeFileAtomic(path, "content");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find(path), std::string::npos) << s.error().message;
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"target"});
  EXPECT_TRUE(fs::is_directory(dir.path() / "target" / "inside"));
}

TEST(WriteFileAtomic, UnwritableDirectory) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores directory permissions";
  TempDir dir;
  fs::create_directories(dir.path() / "ro");
  ASSERT_TRUE(rheo::writeFileAtomic(dir.str("ro/out.txt"), "old").ok());
  fs::permissions(dir.path() / "ro", fs::perms::owner_read | fs::perms::owner_exec);
  const std::string path = dir.str("ro/out.txt");
  const rheo::Status s = rheo::writeFileAtomic(path, "new");
  fs::permissions(dir.path() / "ro", fs::perms::owner_all);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find(path), std::string::npos);
  EXPECT_NE(s.error().message.find(std::strerror(EACCES)), std::string::npos) << s.error().message;
  EXPECT_EQ(readFile(path), "old");
  EXPECT_EQ(listDir(dir.path() / "ro"), std::vector<std::string>{"out.txt"});
}

// --- metrics ----------------------------------------------------------------

TEST(Metrics, MatchHandComputedValues) {
  const Model model = triangleModel();
  const State state = triangleState();
  const rheo::FrameMetrics m = rheo::computeMetrics(model, state);
  EXPECT_DOUBLE_EQ(m.time, 0.5);                       // 250 * 0.002
  EXPECT_DOUBLE_EQ(m.meanDisplacement, 0.5);           // (0.5 + 0 + 1) / 3
  EXPECT_DOUBLE_EQ(m.maxDisplacement, 1.0);
  EXPECT_DOUBLE_EQ(m.kineticEnergy, 6.0);              // 0.5*1*1 + 0.5*2*4 + 0.5*3*1
  // Edge lengths sqrt(0.65), sqrt(2.17), sqrt(4.2) against L = 4, 1, 1.2:
  // strains 0.798, 0.473, 0.708; the largest is the compressed edge 0-1.
  EXPECT_DOUBLE_EQ(m.maxEdgeStrain, (4.0 - std::sqrt(0.65)) / 4.0);
}

TEST(Metrics, RestStateIsZero) {
  const Model model = triangleModel();
  State rest;
  rest.x = model.mesh.positions;
  rest.v.assign(3, Vec3{});
  rest.lv = model.restLength;
  const rheo::FrameMetrics m = rheo::computeMetrics(model, rest);
  EXPECT_EQ(m.time, 0.0);
  EXPECT_EQ(m.meanDisplacement, 0.0);
  EXPECT_EQ(m.maxDisplacement, 0.0);
  EXPECT_EQ(m.kineticEnergy, 0.0);
  // Edge 0-1 has length 1 but L = 4: strain 3/4 even at the rest positions.
  EXPECT_DOUBLE_EQ(m.maxEdgeStrain, 0.75);
}

// --- CSV --------------------------------------------------------------------

TEST(MetricsRow, FormatAndBitExactRoundTrip) {
  EXPECT_EQ(rheo::metricsRow({0.5, 0.25, 1.0, 6.0, 0.125}), "0.5,0.25,1,6,0.125");
  const rheo::FrameMetrics m{0.1 * 3, 1.0 / 3.0, 4.9e-324, 1e300, -0.0};
  const std::vector<std::string> f = split(rheo::metricsRow(m), ',');
  ASSERT_EQ(f.size(), 5u);
  EXPECT_EQ(split(rheo::kMetricsHeader, ',').size(), 5u);
  EXPECT_TRUE(sameBits(parseDouble(f[0]), m.time));
  EXPECT_TRUE(sameBits(parseDouble(f[1]), m.meanDisplacement));
  EXPECT_TRUE(sameBits(parseDouble(f[2]), m.maxDisplacement));
  EXPECT_TRUE(sameBits(parseDouble(f[3]), m.kineticEnergy));
  EXPECT_TRUE(sameBits(parseDouble(f[4]), m.maxEdgeStrain));
}

TEST(FinalStateCsv, HeaderAndBitExactRoundTrip) {
  State s;
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int i = 0; i < 50; ++i) {
    s.x.push_back({u(rng), u(rng), u(rng) * 1e-12});
    s.v.push_back({u(rng) * 1e200, 1.0 / 3.0, -u(rng)});
  }
  s.x.push_back({4.9e-324, -0.0, 3.141592653589793});
  s.v.push_back({0.1 + 0.2, 1e-310, -1.7976931348623157e308});

  const std::string csv = rheo::finalStateCsv(s);
  const std::vector<std::string> lines = split(csv, '\n');
  ASSERT_EQ(lines.size(), s.x.size() + 1);
  EXPECT_EQ(lines[0], "id,x,y,z,vx,vy,vz");
  EXPECT_EQ(csv.back(), '\n');
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    const std::vector<std::string> f = split(lines[i + 1], ',');
    ASSERT_EQ(f.size(), 7u) << lines[i + 1];
    EXPECT_EQ(f[0], std::to_string(i));
    const double expected[6] = {s.x[i].x, s.x[i].y, s.x[i].z, s.v[i].x, s.v[i].y, s.v[i].z};
    for (int c = 0; c < 6; ++c) {
      EXPECT_TRUE(sameBits(parseDouble(f[static_cast<std::size_t>(c + 1)]), expected[c]))
          << "row " << i << " column " << c + 1 << ": " << f[static_cast<std::size_t>(c + 1)];
    }
  }
}

// --- VTU / PVD --------------------------------------------------------------

using rheo::VtuCompression;
using rheo::VtuOptions;

/// The values of a real array (Float32 or Float64, as the file says) as doubles.
std::vector<double> decodeReal(const std::string& vtu, const std::string& name, bool float64) {
  const std::string tag = std::string("type=\"") + (float64 ? "Float64" : "Float32") + "\" Name=\"" + name + "\"";
  EXPECT_NE(vtu.find(tag), std::string::npos) << tag;
  if (float64) return decodeArray<double>(vtu, name);
  const auto f = decodeArray<float>(vtu, name);
  return {f.begin(), f.end()};
}

class Vtu : public ::testing::TestWithParam<std::tuple<VtuCompression, bool>> {};  // compressor, float64

TEST_P(Vtu, HeaderAndArraysDecodeToState) {
  const auto [compress, float64] = GetParam();
  const VtuOptions options{compress, float64};
  // A value cast to the file's type, as the encoder stores it.
  const auto stored = [float64 = float64](double v) { return float64 ? v : double{static_cast<float>(v)}; };
  const Model model = triangleModel();
  const State state = triangleState();
  rheo::VtuEncoder encoder(model, options);
  const std::string first = encoder.encode(triangleState());
  const std::string vtu = encoder.encode(state);  // the second frame reuses the constant arrays
  EXPECT_EQ(vtu, first);
  EXPECT_EQ(vtu, rheo::vtuText(model, state, options));
  EXPECT_NE(vtu.find("<VTKFile type=\"UnstructuredGrid\""), std::string::npos);
  EXPECT_NE(vtu.find("byte_order=\"LittleEndian\""), std::string::npos);
  EXPECT_NE(vtu.find("header_type=\"UInt64\""), std::string::npos);
  EXPECT_NE(vtu.find("NumberOfPoints=\"3\" NumberOfCells=\"3\""), std::string::npos);
  EXPECT_EQ(vtu.find("vtkZLibDataCompressor") != std::string::npos, compress != VtuCompression::None);
  EXPECT_EQ(vtu.find("format=\"binary\""), std::string::npos);
  EXPECT_EQ(vtu.find(float64 ? "Float32" : "Float64"), std::string::npos);
  // A newline right after the data: meshio cuts the section at its last '\n'.
  const std::string tail = "\n  </AppendedData>\n</VTKFile>\n";
  EXPECT_EQ(vtu.substr(vtu.size() - tail.size()), tail);

  const auto points = decodeReal(vtu, "Points", float64);
  const auto disp = decodeReal(vtu, "displacement", float64);
  const auto vel = decodeReal(vtu, "velocity", float64);
  ASSERT_EQ(points.size(), 9u);
  ASSERT_EQ(disp.size(), 9u);
  ASSERT_EQ(vel.size(), 9u);
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t c = 0; c < 3; ++c) {
      EXPECT_EQ(points[3 * i + c], stored(state.x[i][c]));
      EXPECT_EQ(disp[3 * i + c], stored(state.x[i][c] - model.mesh.positions[i][c]));
      EXPECT_EQ(vel[3 * i + c], stored(state.v[i][c]));
    }
  }
  EXPECT_EQ(decodeArray<std::uint8_t>(vtu, "fixed"), (std::vector<std::uint8_t>{0, 1, 0}));
  EXPECT_NE(vtu.find("type=\"Int32\" Name=\"connectivity\""), std::string::npos);
  EXPECT_EQ(decodeArray<std::int32_t>(vtu, "connectivity"), (std::vector<std::int32_t>{0, 1, 0, 2, 1, 2}));
  EXPECT_EQ(decodeArray<std::int32_t>(vtu, "offsets"), (std::vector<std::int32_t>{2, 4, 6}));
  EXPECT_EQ(decodeArray<std::uint8_t>(vtu, "types"), (std::vector<std::uint8_t>{3, 3, 3}));
  // l_v - L and l - l_v with l = sqrt(0.65), sqrt(2.17), sqrt(4.2).
  // Positions like 1.6 - 0.4 carry rounding of a few 1e-16 into l; Float32 7 digits.
  const double tol = float64 ? 1e-15 : 2e-7;
  const auto voigt = decodeReal(vtu, "voigt_extension", float64);
  const auto damper = decodeReal(vtu, "damper_extension", float64);
  ASSERT_EQ(voigt.size(), 3u);
  ASSERT_EQ(damper.size(), 3u);
  for (std::size_t e = 0; e < 3; ++e) EXPECT_EQ(voigt[e], stored(state.lv[e] - model.restLength[e]));
  EXPECT_NEAR(voigt[0], -0.5, tol);
  EXPECT_NEAR(voigt[1], 0.25, tol);
  EXPECT_NEAR(voigt[2], -0.2, tol);
  EXPECT_NEAR(damper[0], std::sqrt(0.65) - 3.5, tol);
  EXPECT_NEAR(damper[1], std::sqrt(2.17) - 1.25, tol);
  EXPECT_NEAR(damper[2], std::sqrt(4.2) - 1.0, tol);
}

INSTANTIATE_TEST_SUITE_P(CompressorsAndPrecisions, Vtu,
                         ::testing::Combine(::testing::Values(VtuCompression::None, VtuCompression::Constant,
                                                              VtuCompression::All),
                                            ::testing::Bool()));

/// A regular chain of `n` masses at rest.
Model chainModel(int n) {
  Model m;
  for (int i = 0; i < n; ++i) m.mesh.positions.push_back({static_cast<double>(i), 0, 0});
  for (std::uint32_t i = 0; i + 1 < static_cast<std::uint32_t>(n); ++i) m.mesh.edges.push_back({i, i + 1});
  m.restLength.assign(m.mesh.edges.size(), 1.0);
  m.fixed.assign(static_cast<std::size_t>(n), 0);
  return m;
}

TEST(Vtu, CompressionShrinksARegularLattice) {
  const Model m = chainModel(4000);
  const State s = rheo::restState(m);
  const std::size_t raw = rheo::vtuText(m, s, VtuOptions{VtuCompression::None}).size();
  const std::size_t all = rheo::vtuText(m, s, VtuOptions{VtuCompression::All}).size();
  EXPECT_LT(all * 4, raw) << raw << " raw bytes, " << all << " compressed";
}

TEST(Vtu, ConstantCompressionStoresFrameDataAndShrinksTopology) {
  // 4000 masses, 3999 edges: per frame 36 bytes per mass and 8 per edge of
  // Float32 data (stored), 13 per edge of topology (compressed).
  const Model m = chainModel(4000);
  const State s = rheo::restState(m);
  const std::size_t raw = rheo::vtuText(m, s, VtuOptions{VtuCompression::None}).size();
  const std::size_t constant = rheo::vtuText(m, s).size();
  const std::size_t frameData = 36 * 4000 + 8 * 3999;
  EXPECT_GT(constant, frameData);  // the floats are all there, not compressed
  EXPECT_LT(constant, frameData + 4 * 3999) << constant << " bytes";  // topology (and XML) below 4 of 13 bytes per edge
  EXPECT_LT(constant + 10 * 3999, raw);
  // Float64 doubles the frame data only.
  const std::size_t wide = rheo::vtuText(m, s, VtuOptions{VtuCompression::Constant, true}).size();
  EXPECT_GT(wide, constant + frameData - 100);
  EXPECT_LT(wide, constant + frameData + 100);
}

TEST(Vtu, StoredBlocksOfEverySizeInflateToTheFrame) {
  // A stored deflate block holds at most 65,535 bytes, a zlib block 1 MiB: the Float32 point
  // arrays of 21,845 masses are exactly 4 stored blocks (262,140 bytes), the edge arrays of
  // 16,385 masses one byte past one block, 100,000 masses more than one zlib block. zlib's
  // own inflate (uncompress, in dataArrayBytes) checks every stream and its Adler-32. The same
  // states raw and all compressed; one mass has no edges (empty arrays).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (const auto& [n, compress] : {std::pair{1, VtuCompression::Constant}, {1, VtuCompression::None},
                                   {1, VtuCompression::All}, {2, VtuCompression::Constant},
                                   {5462, VtuCompression::Constant}, {16385, VtuCompression::Constant},
                                   {21845, VtuCompression::Constant}, {21845, VtuCompression::All},
                                   {21846, VtuCompression::Constant}, {100000, VtuCompression::Constant},
                                   {100000, VtuCompression::None}}) {
    const Model m = chainModel(n);
    State s = rheo::restState(m);
    for (Vec3& v : s.v) v = Vec3{u(rng), u(rng), u(rng)};
    for (double& lv : s.lv) lv += u(rng);
    const std::string vtu = rheo::vtuText(m, s, VtuOptions{compress});
    const auto vel = decodeArray<float>(vtu, "velocity");
    const auto voigt = decodeArray<float>(vtu, "voigt_extension");
    ASSERT_EQ(vel.size(), 3 * s.v.size()) << n;
    ASSERT_EQ(voigt.size(), s.lv.size()) << n;
    std::size_t wrong = 0;
    for (std::size_t i = 0; i < s.v.size(); ++i) {
      for (std::size_t c = 0; c < 3; ++c) wrong += vel[3 * i + c] != static_cast<float>(s.v[i][c]);
    }
    for (std::size_t e = 0; e < s.lv.size(); ++e) {
      wrong += voigt[e] != static_cast<float>(s.lv[e] - m.restLength[e]);
    }
    EXPECT_EQ(wrong, 0u) << n << " masses, compressor " << static_cast<int>(compress);
  }
}

TEST(Pvtu, DeclaresTheArraysAndTypesOfThePieces) {
  for (const bool float64 : {false, true}) {
    const std::string pvtu = rheo::pvtuText({"a_0.vtu", "a_1.vtu"}, VtuOptions{VtuCompression::Constant, float64});
    const std::string real = float64 ? "Float64" : "Float32";
    for (const char* name : {"displacement", "velocity", "voigt_extension", "damper_extension", "Points"})
      EXPECT_NE(pvtu.find("type=\"" + real + "\" Name=\"" + name + "\""), std::string::npos) << name;
    EXPECT_NE(pvtu.find("type=\"UInt8\" Name=\"fixed\""), std::string::npos);
    EXPECT_NE(pvtu.find("<Piece Source=\"a_1.vtu\"/>"), std::string::npos);
  }
}

TEST(PvdSeries, IndexListsExactlyTheWrittenFrames) {
  TempDir dir;
  const Model model = triangleModel();
  State state = triangleState();
  rheo::PvdSeries series(dir.str("series"), "run");
  EXPECT_EQ(series.indexPath(), dir.str("series/run.pvd"));
  const double times[3] = {0.0, 0.1, 0.1 * 3};
  for (int f = 0; f < 3; ++f) {
    state.x[0].x += 0.01;
    ASSERT_TRUE(series.addFrame(times[f], model, state).ok());
    EXPECT_EQ(series.frameCount(), static_cast<std::size_t>(f + 1));
    const std::string pvd = readFile(series.indexPath());
    EXPECT_NE(pvd.find("<VTKFile type=\"Collection\""), std::string::npos);
    for (int g = 0; g < 3; ++g) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%06d.vtu", g);
      EXPECT_EQ(pvd.find(std::string("file=\"") + name + "\"") != std::string::npos, g <= f) << pvd;
    }
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.vtu", f);
    EXPECT_EQ(readFile(dir.path() / "series" / name), rheo::vtuText(model, state));
  }
  EXPECT_EQ(listDir(dir.path() / "series"),
            (std::vector<std::string>{"frame_000000.vtu", "frame_000001.vtu", "frame_000002.vtu", "run.pvd"}));
  // Timesteps read back bit-exactly (0.30000000000000004 needs 17 digits).
  const std::string pvd = readFile(series.indexPath());
  std::size_t at = 0;
  for (double t : times) {
    at = pvd.find("timestep=\"", at);
    ASSERT_NE(at, std::string::npos);
    at += 10;
    EXPECT_TRUE(sameBits(parseDouble(pvd.substr(at, pvd.find('"', at) - at)), t));
  }
}

namespace {

/// An index as a kill may leave it: the head, then only whole <DataSet .../>
/// lines, blanks and text without '<' (what a cut write leaves), then the
/// closing tags. Counts the lines.
testing::AssertionResult validIndex(const std::string& pvd, std::size_t frames) {
  const std::string head =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  const std::string tail = "  </Collection>\n</VTKFile>\n";
  if (pvd.size() < head.size() + tail.size() || pvd.compare(0, head.size(), head) != 0 ||
      pvd.compare(pvd.size() - tail.size(), tail.size(), tail) != 0)
    return testing::AssertionFailure() << "head or closing tags broken:\n" << pvd;
  std::size_t lines = 0;
  for (std::size_t at = pvd.find('<', head.size()); at < pvd.size() - tail.size(); at = pvd.find('<', at + 1)) {
    const std::size_t end = pvd.find("/>\n", at);
    if (pvd.compare(at, 19, "<DataSet timestep=\"") != 0 || end == std::string::npos || pvd.find('<', at + 1) < end)
      return testing::AssertionFailure() << "broken tag at byte " << at << ":\n" << pvd;
    ++lines;
  }
  if (lines != frames) return testing::AssertionFailure() << lines << " lines for " << frames << " frames";
  return testing::AssertionSuccess();
}

}  // namespace

TEST(PvdSeries, EveryCutOfAnIndexWriteLeavesAValidIndex) {
  TempDir dir;
  rheo::PvdSeries series(dir.str("s"), "run");
  ASSERT_TRUE(series.open().ok());
  std::string before = readFile(series.indexPath());
  ASSERT_TRUE(validIndex(before, 0));
  std::size_t inPlace = 0, regrown = 0;
  for (std::size_t f = 0; f < 200; ++f) {  // 4 KiB of space: about 60 lines, then the index is rewritten
    ASSERT_TRUE(series.indexFrame(0.001 * static_cast<double>(f)).ok());
    const std::string after = readFile(series.indexPath());
    ASSERT_TRUE(validIndex(after, f + 1));
    if (after.size() == before.size()) {  // written in place: every cut of the write leaves the frames before
      ++inPlace;
      const std::size_t lt = after.find('<', before.find_last_of('>', before.size() - 28) + 1);
      for (std::size_t j = lt + 1; j <= after.find('\n', lt) + 1; ++j) {
        std::string cut = before;
        cut.replace(lt + 1, j - lt - 1, after, lt + 1, j - lt - 1);
        ASSERT_TRUE(validIndex(cut, f)) << "cut after " << j - lt - 1 << " bytes of frame " << f;
      }
    } else {
      ++regrown;
    }
    before = after;
  }
  EXPECT_GT(inPlace, 150u);
  EXPECT_GE(regrown, 2u);
  const rheo::PvdSeries::Mark mark = series.mark();
  ASSERT_TRUE(series.finish().ok());  // compact: head, lines, tags
  const std::string whole = readFile(series.indexPath());
  EXPECT_TRUE(validIndex(whole, 200));
  EXPECT_EQ(whole.size(), mark.indexBytes);
  EXPECT_EQ(whole.find("  \n"), std::string::npos);

  // Resumed at frame 120 from the index it left (free space and all), it ends
  // with the same bytes.
  TempDir again;
  rheo::PvdSeries first(again.str("s"), "run");
  rheo::PvdSeries::Mark at120;
  for (std::size_t f = 0; f < 150; ++f) {
    ASSERT_TRUE(first.indexFrame(0.001 * static_cast<double>(f)).ok());
    if (f == 119) at120 = first.mark();
  }
  rheo::PvdSeries resumed(again.str("s"), "run", at120);
  ASSERT_TRUE(resumed.open().ok());
  EXPECT_TRUE(validIndex(readFile(resumed.indexPath()), 120));
  for (std::size_t f = 120; f < 200; ++f) ASSERT_TRUE(resumed.indexFrame(0.001 * static_cast<double>(f)).ok());
  ASSERT_TRUE(resumed.finish().ok());
  EXPECT_EQ(readFile(resumed.indexPath()), whole);
}

TEST(PvdSeries, UnwritableDirectoryIsAnError) {
  TempDir dir;
  ASSERT_TRUE(rheo::writeFileAtomic(dir.str("plain"), "x").ok());
  rheo::PvdSeries series(dir.str("plain/sub"), "run");
  const rheo::Status s = series.addFrame(0.0, triangleModel(), triangleState());
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find(dir.str("plain/sub")), std::string::npos) << s.error().message;
  EXPECT_EQ(series.frameCount(), 0u);
}

// --- files for the independent reader (tests/io/check_vtu.py) ---------------

namespace {

/// Two tetrahedra sharing face 1-2-3, as a Model built by hand.
Model twoTetModel() {
  Model m;
  m.mesh.dimension = 3;
  m.mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  m.mesh.cells = {{0, 1, 2, 3}, {1, 2, 3, 4}};
  m.mesh.edges = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {1, 4}, {2, 3}, {2, 4}, {3, 4}};
  for (const Edge& e : m.mesh.edges) {
    m.restLength.push_back(rheo::norm(m.mesh.positions[e.b] - m.mesh.positions[e.a]));
  }
  m.mass.assign(5, 0.2);
  m.material.assign(9, rheo::Material{});
  m.fixed = {1, 0, 0, 1, 0};
  return m;
}

std::string csvNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// What the frame must contain, computed here from the state (not from the VTU).
void writeExpectedCsv(const fs::path& dir, const std::string& stem, const Model& m, const State& s) {
  std::ofstream pts(dir / (stem + "_points.csv"));
  pts << "id,x,y,z,rx,ry,rz,dx,dy,dz,vx,vy,vz,fixed\n";
  for (std::size_t i = 0; i < m.vertexCount(); ++i) {
    const Vec3 d = s.x[i] - m.mesh.positions[i];
    pts << i;
    for (double c : {s.x[i].x, s.x[i].y, s.x[i].z, m.mesh.positions[i].x, m.mesh.positions[i].y,
                     m.mesh.positions[i].z, d.x, d.y, d.z, s.v[i].x, s.v[i].y, s.v[i].z}) {
      pts << ',' << csvNumber(c);
    }
    pts << ',' << int{m.fixed[i]} << '\n';
  }
  std::ofstream cells(dir / (stem + "_cells.csv"));
  cells << "id,a,b,rest_length,lv,voigt_extension,damper_extension\n";
  for (std::size_t e = 0; e < m.edgeCount(); ++e) {
    const Edge& edge = m.mesh.edges[e];
    const Vec3 d = s.x[edge.b] - s.x[edge.a];
    const double l = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    cells << e << ',' << edge.a << ',' << edge.b << ',' << csvNumber(m.restLength[e]) << ','
          << csvNumber(s.lv[e]) << ',' << csvNumber(s.lv[e] - m.restLength[e]) << ','
          << csvNumber(l - s.lv[e]) << '\n';
  }
}

}  // namespace

TEST(OutputPythonCheck, WritesSeries) {
  // CTest's writer step sets RHEO_VTU_CHECK_DIR; run alone it uses a temp dir.
  TempDir scratch;
  const char* env = std::getenv("RHEO_VTU_CHECK_DIR");
  const fs::path dir = env != nullptr ? fs::path(env) : scratch.path() / "check";
  fs::remove_all(dir);
  fs::create_directories(dir);

  const Model model = twoTetModel();
  State state;
  state.x = model.mesh.positions;
  state.v.assign(model.vertexCount(), Vec3{});
  state.lv = model.restLength;
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> u(-0.05, 0.05);

  // One series per encoding, each with the expected values (CTest
  // io.output.check_vtu*): Float64 in the default compressor (bit for bit
  // with the doubles), every array zlib-compressed, the defaults (Float32),
  // raw Float32.
  struct Variant {
    std::string suffix;
    VtuOptions options;
  };
  const Variant variants[] = {{"", {VtuCompression::Constant, true}},
                              {"_zlib", {VtuCompression::All, false}},
                              {"_default", {}},
                              {"_raw", {VtuCompression::None, false}}};
  std::vector<rheo::PvdSeries> series;
  std::vector<rheo::VtuEncoder> encoders;
  for (const Variant& v : variants) {
    fs::remove_all(dir.string() + v.suffix);
    series.emplace_back(dir.string() + v.suffix, "series");
    encoders.emplace_back(model, v.options);
  }
  fs::create_directories(dir);
  State frame1;
  {
    std::ofstream frames(dir / "frames.csv");
    frames << "index,time,file\n";
    for (int f = 0; f < 3; ++f) {
      state.stepIndex = 100 * f;
      const double t = 0.1 * f;
      char stem[32];
      std::snprintf(stem, sizeof stem, "frame_%06d", f);
      for (std::size_t k = 0; k < series.size(); ++k) {
        ASSERT_TRUE(series[k].writeFrame(encoders[k].encode(state)).ok());
        ASSERT_TRUE(series[k].indexFrame(t).ok());
        writeExpectedCsv(dir.string() + variants[k].suffix, stem, model, state);
      }
      frames << f << ',' << csvNumber(t) << ',' << stem << ".vtu\n";
      if (f == 1) frame1 = state;
      // Next frame: perturb everything (positions, velocities, Voigt lengths).
      for (std::size_t i = 0; i < model.vertexCount(); ++i) {
        state.x[i] += Vec3{u(rng), u(rng), u(rng)};
        state.v[i] = Vec3{u(rng), u(rng), u(rng)} * 40.0;
      }
      for (double& lv : state.lv) lv += u(rng);
    }
  }
  EXPECT_EQ(series[0].frameCount(), 3u);
  EXPECT_TRUE(fs::exists(dir / "series.pvd"));
  for (const Variant& v : variants) {
    if (!v.suffix.empty()) fs::copy_file(dir / "frames.csv", dir.string() + v.suffix + "/frames.csv");
  }

  // A copy whose expectation is off by one ulp in one velocity component:
  // the checker must report exactly that (CTest io.output.check_vtu_rejects_tampered).
  const fs::path tampered = dir.string() + "_tampered";
  fs::remove_all(tampered);
  fs::copy(dir, tampered, fs::copy_options::recursive);
  frame1.v[2].x = std::nextafter(frame1.v[2].x, 1e300);
  writeExpectedCsv(tampered, "frame_000001", model, frame1);
}
