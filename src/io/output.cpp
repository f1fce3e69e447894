// Run outputs: atomic file writes, VTK XML frames and their .pvd index, CSVs.
//
// VTU layout: one Piece, points = current positions, cells = edges as VTK_LINE.
// Every DataArray is format="binary" inline: base64 of one stream holding a
// UInt64 byte count followed by the little-endian payload (VTK 1.0 with
// header_type="UInt64"). Raw appended data is avoided on purpose: meshio 7.0
// misreads it when its last byte is 0x0A (PLATFORM.md).

#include "rheo/output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <utility>

#include "io/base64.hpp"

namespace rheo {
namespace io {

std::string base64Encode(std::string_view bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  auto byteAt = [&](std::size_t k) { return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[k])); };
  for (; i + 3 <= bytes.size(); i += 3) {
    const std::uint32_t w = byteAt(i) << 16 | byteAt(i + 1) << 8 | byteAt(i + 2);
    out += kAlphabet[w >> 18 & 63];
    out += kAlphabet[w >> 12 & 63];
    out += kAlphabet[w >> 6 & 63];
    out += kAlphabet[w & 63];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest > 0) {
    const std::uint32_t w = byteAt(i) << 16 | (rest == 2 ? byteAt(i + 1) << 8 : 0u);
    out += kAlphabet[w >> 18 & 63];
    out += kAlphabet[w >> 12 & 63];
    out += rest == 2 ? kAlphabet[w >> 6 & 63] : '=';
    out += '=';
  }
  return out;
}

}  // namespace io

namespace {

std::string osError(const std::string& what, const std::string& path, int err) {
  return "cannot " + what + " '" + path + "': " + std::strerror(err);
}

/// Writes all of `content` to a new file; returns 0 or an errno value.
int writeNewFile(const std::string& path, const std::string& content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return errno;
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      ::close(fd);
      return err;
    }
    done += static_cast<std::size_t>(n);
  }
  // close() reports delayed write errors (NFS, quota); check it.
  if (::close(fd) != 0) return errno;
  return 0;
}

std::string formatDouble(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// --- little-endian payloads -------------------------------------------------

template <class U>
void appendLittleEndian(std::string& out, U value) {
  for (std::size_t i = 0; i < sizeof(U); ++i) {
    out += static_cast<char>(static_cast<unsigned char>(value >> (8 * i) & 0xFFu));
  }
}

/// Collects one DataArray's payload, then encodes it with its byte count.
class Payload {
 public:
  void add(double v) { appendLittleEndian(bytes_, std::bit_cast<std::uint64_t>(v)); }
  void add(const Vec3& v) { add(v.x); add(v.y); add(v.z); }
  void add(std::int64_t v) { appendLittleEndian(bytes_, static_cast<std::uint64_t>(v)); }
  void add(std::uint8_t v) { bytes_ += static_cast<char>(v); }
  std::string base64() const {
    std::string stream;
    appendLittleEndian(stream, static_cast<std::uint64_t>(bytes_.size()));
    stream += bytes_;
    return io::base64Encode(stream);
  }

 private:
  std::string bytes_;
};

void appendDataArray(std::string& xml, const char* type, const char* name, int components,
                     const Payload& payload) {
  xml += "        <DataArray type=\"";
  xml += type;
  xml += "\" Name=\"";
  xml += name;
  xml += "\"";
  if (components > 1) xml += " NumberOfComponents=\"" + std::to_string(components) + "\"";
  xml += " format=\"binary\">\n          ";
  xml += payload.base64();
  xml += "\n        </DataArray>\n";
}

double edgeLength(const State& state, const Edge& e) { return norm(state.x[e.b] - state.x[e.a]); }

}  // namespace

// The temporary name is unique per process and call, so two writers never share
// one. No fsync: the rename makes the file appear whole to every reader and
// protects against a killed run; surviving a power cut is not a goal for
// run outputs, and an fsync per frame would dominate short runs.
Status writeFileAtomic(const std::string& path, const std::string& content) {
  static std::atomic<unsigned> counter{0};
  const std::string tmp = path + ".tmp." + std::to_string(::getpid()) + "." +
                          std::to_string(counter.fetch_add(1));
  if (const int err = writeNewFile(tmp, content); err != 0) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    return Error{osError("write", path, err)};
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    return Error{osError("rename a temporary file onto", path, ec.value())};
  }
  return okStatus();
}

FrameMetrics computeMetrics(const Model& model, const State& state) {
  FrameMetrics m;
  m.time = model.timeAt(state.stepIndex);
  const std::size_t n = model.vertexCount();
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = norm(state.x[i] - model.mesh.positions[i]);
    sum += d;
    m.maxDisplacement = std::max(m.maxDisplacement, d);
    m.kineticEnergy += 0.5 * model.mass[i] * dot(state.v[i], state.v[i]);
  }
  if (n > 0) m.meanDisplacement = sum / static_cast<double>(n);
  for (std::size_t e = 0; e < model.edgeCount(); ++e) {
    const double rest = model.restLength[e];
    const double strain = std::abs(edgeLength(state, model.mesh.edges[e]) - rest) / rest;
    m.maxEdgeStrain = std::max(m.maxEdgeStrain, strain);
  }
  return m;
}

namespace {

/// <PointData> and <Points>: displacement x - rest, velocity, fixed; positions x.
void appendPoints(std::string& xml, const Model& model, const State& state) {
  Payload points, displacement, velocity, fixed;
  for (std::size_t i = 0; i < model.vertexCount(); ++i) {
    points.add(state.x[i]);
    displacement.add(state.x[i] - model.mesh.positions[i]);
    velocity.add(state.v[i]);
    fixed.add(static_cast<std::uint8_t>(i < model.fixed.size() && model.fixed[i] != 0));
  }
  xml += "      <PointData Vectors=\"displacement\">\n";
  appendDataArray(xml, "Float64", "displacement", 3, displacement);
  appendDataArray(xml, "Float64", "velocity", 3, velocity);
  appendDataArray(xml, "UInt8", "fixed", 1, fixed);
  xml += "      </PointData>\n      <Points>\n";
  appendDataArray(xml, "Float64", "Points", 3, points);
  xml += "      </Points>\n";
}

/// <CellData> and <Cells>: one VTK_LINE per edge with l_v - L and l - l_v.
void appendEdges(std::string& xml, const Model& model, const State& state) {
  Payload connectivity, offsets, types, voigt, damper;
  for (std::size_t e = 0; e < model.edgeCount(); ++e) {
    const Edge& edge = model.mesh.edges[e];
    connectivity.add(static_cast<std::int64_t>(edge.a));
    connectivity.add(static_cast<std::int64_t>(edge.b));
    offsets.add(static_cast<std::int64_t>(2 * (e + 1)));
    types.add(std::uint8_t{3});  // VTK_LINE
    voigt.add(state.lv[e] - model.restLength[e]);
    damper.add(edgeLength(state, edge) - state.lv[e]);
  }
  xml += "      <CellData Scalars=\"damper_extension\">\n";
  appendDataArray(xml, "Float64", "voigt_extension", 1, voigt);
  appendDataArray(xml, "Float64", "damper_extension", 1, damper);
  xml += "      </CellData>\n      <Cells>\n";
  appendDataArray(xml, "Int64", "connectivity", 1, connectivity);
  appendDataArray(xml, "Int64", "offsets", 1, offsets);
  appendDataArray(xml, "UInt8", "types", 1, types);
  xml += "      </Cells>\n";
}

}  // namespace

std::string vtuText(const Model& model, const State& state) {
  std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n"
      "  <UnstructuredGrid>\n";
  xml += "    <Piece NumberOfPoints=\"" + std::to_string(model.vertexCount()) +
         "\" NumberOfCells=\"" + std::to_string(model.edgeCount()) + "\">\n";
  appendPoints(xml, model, state);
  appendEdges(xml, model, state);
  xml += "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  return xml;
}

PvdSeries::PvdSeries(std::string directory, std::string name)
    : directory_(std::move(directory)),
      indexPath_((std::filesystem::path(directory_) / (name + ".pvd")).string()) {}

std::string pvtuText(const std::vector<std::string>& pieceFiles) {
  std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      "  <PUnstructuredGrid GhostLevel=\"0\">\n"
      "    <PPointData Vectors=\"displacement\">\n"
      "      <PDataArray type=\"Float64\" Name=\"displacement\" NumberOfComponents=\"3\"/>\n"
      "      <PDataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\"/>\n"
      "      <PDataArray type=\"UInt8\" Name=\"fixed\"/>\n"
      "    </PPointData>\n"
      "    <PCellData Scalars=\"damper_extension\">\n"
      "      <PDataArray type=\"Float64\" Name=\"voigt_extension\"/>\n"
      "      <PDataArray type=\"Float64\" Name=\"damper_extension\"/>\n"
      "    </PCellData>\n"
      "    <PPoints>\n"
      "      <PDataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"/>\n"
      "    </PPoints>\n";
  for (const std::string& f : pieceFiles) xml += "    <Piece Source=\"" + f + "\"/>\n";
  xml += "  </PUnstructuredGrid>\n</VTKFile>\n";
  return xml;
}

std::string PvdSeries::nextFrameName() const {
  char file[32];
  std::snprintf(file, sizeof file, "frame_%06zu", frames_.size());
  return file;
}

Status PvdSeries::addFrame(double time, const Model& model, const State& state) {
  if (!directory_.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(directory_, ec);
    if (ec) return Error{osError("create directory", directory_, ec.value())};
  }
  const std::string file = nextFrameName() + ".vtu";
  const std::string framePath = (std::filesystem::path(directory_) / file).string();
  if (Status s = writeFileAtomic(framePath, vtuText(model, state)); !s) return s;
  return addWrittenFrame(time, file);
}

Status PvdSeries::addWrittenFrame(double time, const std::string& file) {
  frames_.emplace_back(time, file);
  std::string pvd = "<?xml version=\"1.0\"?>\n"
                    "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                    "  <Collection>\n";
  for (const auto& [t, name] : frames_) {
    pvd += "    <DataSet timestep=\"" + formatDouble(t) + "\" part=\"0\" file=\"" + name + "\"/>\n";
  }
  pvd += "  </Collection>\n</VTKFile>\n";
  return writeFileAtomic(indexPath_, pvd);
}

std::string metricsRow(const FrameMetrics& m) {
  return formatDouble(m.time) + "," + formatDouble(m.meanDisplacement) + "," +
         formatDouble(m.maxDisplacement) + "," + formatDouble(m.kineticEnergy) + "," +
         formatDouble(m.maxEdgeStrain);
}

std::string finalStateCsv(const State& state) {
  std::string csv = "id,x,y,z,vx,vy,vz\n";
  for (std::size_t i = 0; i < state.x.size(); ++i) {
    const Vec3& x = state.x[i];
    const Vec3& v = state.v[i];
    csv += std::to_string(i);
    for (double c : {x.x, x.y, x.z, v.x, v.y, v.z}) csv += "," + formatDouble(c);
    csv += '\n';
  }
  return csv;
}

}  // namespace rheo
