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

/// Raw block into `out`: UInt64 count + payload.
void rawBlock(VtuBlock& out, std::string_view payload) {
  out.size = 8 + payload.size();
  if (out.bytes.size() < out.size) out.bytes.resize(out.size);
  const std::uint64_t n = payload.size();
  std::memcpy(out.bytes.data(), &n, 8);
  std::memcpy(out.bytes.data() + 8, payload.data(), payload.size());
}

/// zlib block (vtkZLibDataCompressor) at `level` (Z_NO_COMPRESSION: stored)
/// into `out`, compressed in place.
void zlibBlock(VtuBlock& out, std::string_view payload, int level) {
  const std::size_t blocks = payload.empty() ? 0 : (payload.size() + kZlibBlock - 1) / kZlibBlock;
  const std::size_t head = 8 * (3 + blocks);
  std::vector<std::uint64_t> header{blocks, kZlibBlock, payload.size() % kZlibBlock};
  const std::size_t bound = head + compressBound(static_cast<uLong>(payload.size())) + 16 * blocks;
  if (out.bytes.size() < bound) out.bytes.resize(bound);
  std::size_t at = head;
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t n = std::min(kZlibBlock, payload.size() - b * kZlibBlock);
    uLongf len = static_cast<uLongf>(out.bytes.size() - at);
    compress2(reinterpret_cast<Bytef*>(out.bytes.data() + at), &len,
              reinterpret_cast<const Bytef*>(payload.data() + b * kZlibBlock), static_cast<uLong>(n), level);
    header.push_back(len);
    at += len;
  }
  std::memcpy(out.bytes.data(), header.data(), head);
  out.size = at;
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

void VtuEncoder::block(VtuBlock& out, std::string_view payload, int level) const {
  if (options_.compress == VtuCompression::None) {
    rawBlock(out, payload);
  } else {
    zlibBlock(out, payload, level);
  }
}

void VtuEncoder::frameBlock(VtuBlock& out, std::string_view payload) const {
  block(out, payload, options_.compress == VtuCompression::All ? Z_BEST_SPEED : Z_NO_COMPRESSION);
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
  block(connectivity_, narrow ? bytesOf(conn32) : bytesOf(conn64), level);
  block(offsets_, narrow ? bytesOf(offs32) : bytesOf(offs64), level);
  block(types_, std::string(ne, '\3'), level);  // VTK_LINE
  std::string fixed(nm, '\0');
  for (std::size_t i = 0; i < nm && i < model_.fixed.size(); ++i) fixed[i] = model_.fixed[i] != 0 ? 1 : 0;
  block(fixed_, fixed, level);
}

template <class Real>
void VtuEncoder::encodeFrameArrays(const State& state, std::vector<Real> (&scratch)[5]) {
  const std::size_t nm = model_.vertexCount(), ne = model_.edgeCount();
  auto& [disp, vel, x, voigt, damper] = scratch;
  for (std::vector<Real>* v : {&disp, &vel, &x}) v->resize(3 * nm);
  voigt.resize(ne);
  damper.resize(ne);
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
  for (std::size_t k = 0; k < 5; ++k) frameBlock(frame_[k], bytesOf(scratch[k]));
}

std::string VtuEncoder::encode(const State& state) {
  std::string out;
  encode(state, out);
  return out;
}

void VtuEncoder::encode(const State& state, std::string& out) {
  if (!idType_) encodeConstants();
  if (options_.float64) {
    encodeFrameArrays<double>(state, wide_);
  } else {
    encodeFrameArrays<float>(state, narrow_);
  }
  const char* real = realType(options_);
  const auto pd = pointData(real);
  const auto cd = cellData(real);
  const std::pair<ArrayDecl, const VtuBlock*> points[] = {{pd[0], &frame_[0]}, {pd[1], &frame_[1]}, {pd[2], &fixed_}},
                                              coords[] = {{pointsArray(real), &frame_[2]}},
                                              cells[] = {{cd[0], &frame_[3]}, {cd[1], &frame_[4]}},
                                              topology[] = {{{idType_, "connectivity", 1}, &connectivity_},
                                                            {{idType_, "offsets", 1}, &offsets_},
                                                            {{"UInt8", "types", 1}, &types_}};
  std::size_t offset = 0;
  std::string xml;
  const auto declare = [&](const auto& arrays) {
    for (const auto& [a, data] : arrays) {
      xml += "        " + openTag("DataArray", a) + " format=\"appended\" offset=\"" + std::to_string(offset) + "\"/>\n";
      offset += data->size;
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
  out.clear();
  out.reserve(xml.size() + offset + tail.size());
  out += xml;
  const auto append = [&out](const auto& arrays) {
    for (const auto& [a, data] : arrays) out.append(data->bytes.data(), data->size);
  };
  append(points);
  append(coords);
  append(cells);
  append(topology);
  out += tail;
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
