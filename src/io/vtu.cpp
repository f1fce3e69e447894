// VTK XML UnstructuredGrid frames with appended binary data, as ParaView
// writes them at scale (rheo/output.hpp, docs/reliability.md), and the
// .pvtu header of a frame written as pieces (the same arrays).
//
// Layout: the XML head lists every DataArray with format="appended" and its
// offset; then <AppendedData encoding="raw">, one '_' and the arrays back to
// back, each a block: raw = UInt64 byte count + little-endian payload;
// zlib = UInt64 header [blocks, block size, last block size, compressed
// sizes...] + the zlib streams (vtkZLibDataCompressor). A newline follows
// the data: meshio cuts the section at its last '\n' (PLATFORM.md), so with
// one after the data no data byte is lost.
//
// The arrays that never change (connectivity, offsets, types, fixed) are
// encoded once per encoder and copied into every later frame; with the
// default VtuCompression::Constant they are compressed hard once, and the
// per-frame floats (which zlib shrinks by a few percent at a large cost in
// time) go into stored zlib blocks: memcpy plus a checksum.

#include <zlib.h>

#include <array>
#include <bit>
#include <cstring>

#include "rheo/output.hpp"

namespace rheo {
namespace {

static_assert(std::endian::native == std::endian::little, "VTU payloads are written as the host's bytes");

constexpr std::size_t kZlibBlock = 1u << 20;  // uncompressed bytes per zlib block

/// Raw block: UInt64 count + payload.
std::string rawBlock(std::string_view payload) {
  std::string b(8 + payload.size(), '\0');
  const std::uint64_t n = payload.size();
  std::memcpy(b.data(), &n, 8);
  std::memcpy(b.data() + 8, payload.data(), payload.size());
  return b;
}

/// zlib block (vtkZLibDataCompressor) at `level` (Z_NO_COMPRESSION: stored),
/// compressed in place into one buffer.
std::string zlibBlock(std::string_view payload, int level) {
  const std::size_t blocks = payload.empty() ? 0 : (payload.size() + kZlibBlock - 1) / kZlibBlock;
  const std::size_t head = 8 * (3 + blocks);
  std::vector<std::uint64_t> header{blocks, kZlibBlock, payload.size() % kZlibBlock};
  std::string out(head + blocks * compressBound(kZlibBlock), '\0');
  std::size_t at = head;
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t n = std::min(kZlibBlock, payload.size() - b * kZlibBlock);
    uLongf len = static_cast<uLongf>(out.size() - at);
    compress2(reinterpret_cast<Bytef*>(out.data() + at), &len,
              reinterpret_cast<const Bytef*>(payload.data() + b * kZlibBlock), static_cast<uLong>(n), level);
    header.push_back(len);
    at += len;
  }
  std::memcpy(out.data(), header.data(), head);
  out.resize(at);
  return out;
}

template <class T>
std::string_view bytesOf(const std::vector<T>& v) {
  return {reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T)};
}

/// One DataArray of a frame.
struct ArrayDecl {
  const char* type;
  const char* name;
  int components;
};

/// Point data, points and cell data of a frame, in file order; `real` is
/// "Float32" or "Float64".
std::array<ArrayDecl, 3> pointData(const char* real) {
  return {{{real, "displacement", 3}, {real, "velocity", 3}, {"UInt8", "fixed", 1}}};
}
ArrayDecl pointsArray(const char* real) { return {real, "Points", 3}; }
std::array<ArrayDecl, 2> cellData(const char* real) {
  return {{{real, "voigt_extension", 1}, {real, "damper_extension", 1}}};
}

const char* realType(const VtuOptions& o) { return o.float64 ? "Float64" : "Float32"; }

/// `<tag type=".." Name=".." [NumberOfComponents=".."]`, unterminated.
std::string openTag(const char* tag, const ArrayDecl& a) {
  std::string s = std::string("<") + tag + " type=\"" + a.type + "\" Name=\"" + a.name + "\"";
  if (a.components > 1) s += " NumberOfComponents=\"" + std::to_string(a.components) + "\"";
  return s;
}

}  // namespace

VtuEncoder::VtuEncoder(const Model& model, VtuOptions options) : model_(model), options_(options) {}

std::string VtuEncoder::block(std::string_view payload, int level) const {
  return options_.compress == VtuCompression::None ? rawBlock(payload) : zlibBlock(payload, level);
}

std::string VtuEncoder::frameBlock(std::string_view payload) const {
  return block(payload, options_.compress == VtuCompression::All ? Z_BEST_SPEED : Z_NO_COMPRESSION);
}

void VtuEncoder::encodeConstants() {
  const std::size_t ne = model_.edgeCount(), nm = model_.vertexCount();
  // Once per run: the best level (All keeps the fastest, as for every array).
  const int level = options_.compress == VtuCompression::All ? Z_BEST_SPEED : Z_BEST_COMPRESSION;
  // Int32 ids and offsets whenever they fit (always below the 2^31 cap).
  const bool narrow = 2 * ne < (std::size_t{1} << 31);
  idType_ = narrow ? "Int32" : "Int64";
  std::vector<std::int64_t> conn64, offs64;
  std::vector<std::int32_t> conn32, offs32;
  for (std::size_t e = 0; e < ne; ++e) {
    const Edge& edge = model_.mesh.edges[e];
    if (narrow) {
      conn32.insert(conn32.end(), {static_cast<std::int32_t>(edge.a), static_cast<std::int32_t>(edge.b)});
      offs32.push_back(static_cast<std::int32_t>(2 * (e + 1)));
    } else {
      conn64.insert(conn64.end(), {static_cast<std::int64_t>(edge.a), static_cast<std::int64_t>(edge.b)});
      offs64.push_back(static_cast<std::int64_t>(2 * (e + 1)));
    }
  }
  connectivity_ = block(narrow ? bytesOf(conn32) : bytesOf(conn64), level);
  offsets_ = block(narrow ? bytesOf(offs32) : bytesOf(offs64), level);
  types_ = block(std::string(ne, '\3'), level);  // VTK_LINE
  std::string fixed(nm, '\0');
  for (std::size_t i = 0; i < nm && i < model_.fixed.size(); ++i) fixed[i] = model_.fixed[i] != 0 ? 1 : 0;
  fixed_ = block(fixed, level);
}

template <class Real>
void VtuEncoder::encodeFrameArrays(const State& state, std::string (&point)[3], std::string (&cell)[2]) const {
  const std::size_t nm = model_.vertexCount(), ne = model_.edgeCount();
  std::vector<Real> disp(3 * nm), vel(3 * nm), x(3 * nm), voigt(ne), damper(ne);
  const auto put = [](std::vector<Real>& out, std::size_t i, const Vec3& v) {
    out[3 * i] = static_cast<Real>(v.x);
    out[3 * i + 1] = static_cast<Real>(v.y);
    out[3 * i + 2] = static_cast<Real>(v.z);
  };
  for (std::size_t i = 0; i < nm; ++i) {
    put(disp, i, state.x[i] - model_.mesh.positions[i]);
    put(vel, i, state.v[i]);
    put(x, i, state.x[i]);
  }
  for (std::size_t e = 0; e < ne; ++e) {
    const Edge& edge = model_.mesh.edges[e];
    voigt[e] = static_cast<Real>(state.lv[e] - model_.restLength[e]);
    damper[e] = static_cast<Real>(norm(state.x[edge.b] - state.x[edge.a]) - state.lv[e]);
  }
  point[0] = frameBlock(bytesOf(disp));
  point[1] = frameBlock(bytesOf(vel));
  point[2] = frameBlock(bytesOf(x));
  cell[0] = frameBlock(bytesOf(voigt));
  cell[1] = frameBlock(bytesOf(damper));
}

std::string VtuEncoder::encode(const State& state) {
  if (!idType_) encodeConstants();
  std::string point[3], cell[2];  // displacement, velocity, Points; voigt, damper
  if (options_.float64) {
    encodeFrameArrays<double>(state, point, cell);
  } else {
    encodeFrameArrays<float>(state, point, cell);
  }
  const char* real = realType(options_);
  const auto pd = pointData(real);
  const auto cd = cellData(real);
  const std::pair<ArrayDecl, const std::string*> points[] = {{pd[0], &point[0]}, {pd[1], &point[1]}, {pd[2], &fixed_}},
                                                 coords[] = {{pointsArray(real), &point[2]}},
                                                 cells[] = {{cd[0], &cell[0]}, {cd[1], &cell[1]}},
                                                 topology[] = {{{idType_, "connectivity", 1}, &connectivity_},
                                                               {{idType_, "offsets", 1}, &offsets_},
                                                               {{"UInt8", "types", 1}, &types_}};
  std::size_t offset = 0;
  std::string xml;
  const auto declare = [&](const auto& arrays) {
    for (const auto& [a, data] : arrays) {
      xml += "        " + openTag("DataArray", a) + " format=\"appended\" offset=\"" + std::to_string(offset) + "\"/>\n";
      offset += data->size();
    }
  };
  xml = "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
        "header_type=\"UInt64\"";
  xml += options_.compress == VtuCompression::None ? ">\n" : " compressor=\"vtkZLibDataCompressor\">\n";
  xml += "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"" + std::to_string(model_.vertexCount()) +
         "\" NumberOfCells=\"" + std::to_string(model_.edgeCount()) + "\">\n      <PointData Vectors=\"displacement\">\n";
  declare(points);
  xml += "      </PointData>\n      <Points>\n";
  declare(coords);
  xml += "      </Points>\n      <CellData Scalars=\"damper_extension\">\n";
  declare(cells);
  xml += "      </CellData>\n      <Cells>\n";
  declare(topology);
  xml += "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _";
  const std::string_view tail = "\n  </AppendedData>\n</VTKFile>\n";
  std::string out;
  out.reserve(xml.size() + offset + tail.size());
  out += xml;
  const auto append = [&out](const auto& arrays) {
    for (const auto& [a, data] : arrays) out += *data;
  };
  append(points);
  append(coords);
  append(cells);
  append(topology);
  out += tail;
  return out;
}

std::string vtuText(const Model& model, const State& state, VtuOptions options) {
  return VtuEncoder(model, options).encode(state);
}

std::string pvtuText(const std::vector<std::string>& pieceFiles, VtuOptions options) {
  const char* real = realType(options);
  std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      "  <PUnstructuredGrid GhostLevel=\"0\">\n"
      "    <PPointData Vectors=\"displacement\">\n";
  for (const ArrayDecl& a : pointData(real)) xml += "      " + openTag("PDataArray", a) + "/>\n";
  xml += "    </PPointData>\n    <PCellData Scalars=\"damper_extension\">\n";
  for (const ArrayDecl& a : cellData(real)) xml += "      " + openTag("PDataArray", a) + "/>\n";
  xml += "    </PCellData>\n    <PPoints>\n      " + openTag("PDataArray", pointsArray(real)) + "/>\n    </PPoints>\n";
  for (const std::string& f : pieceFiles) xml += "    <Piece Source=\"" + f + "\"/>\n";
  xml += "  </PUnstructuredGrid>\n</VTKFile>\n";
  return xml;
}

}  // namespace rheo
