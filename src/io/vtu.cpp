// VTK XML UnstructuredGrid frames with appended binary data, as ParaView
// writes them at scale (rheo/output.hpp, docs/reliability.md).
//
// Layout: the XML head lists every DataArray with format="appended" and its
// offset; then <AppendedData encoding="raw">, one '_' and the arrays back to
// back, each a block: raw = UInt64 byte count + little-endian payload;
// zlib = UInt64 header [blocks, block size, last block size, compressed
// sizes...] + the zlib streams (vtkZLibDataCompressor). A newline follows
// the data: meshio 7.0 cuts the section at its last '\n' (PLATFORM.md), so
// with one after the data no data byte is lost.
//
// The arrays that never change (connectivity, offsets, types, fixed) are
// encoded once per encoder and copied into every later frame.

#include <zlib.h>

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

/// zlib block (vtkZLibDataCompressor) at the fastest level.
std::string zlibBlock(std::string_view payload) {
  const std::size_t blocks = payload.empty() ? 0 : (payload.size() + kZlibBlock - 1) / kZlibBlock;
  std::vector<std::uint64_t> header{blocks, kZlibBlock, payload.size() % kZlibBlock};
  std::string body;
  std::string buf(compressBound(kZlibBlock), '\0');
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t n = std::min(kZlibBlock, payload.size() - b * kZlibBlock);
    uLongf len = static_cast<uLongf>(buf.size());
    compress2(reinterpret_cast<Bytef*>(buf.data()), &len,
              reinterpret_cast<const Bytef*>(payload.data() + b * kZlibBlock), static_cast<uLong>(n), Z_BEST_SPEED);
    header.push_back(len);
    body.append(buf.data(), len);
  }
  std::string out(header.size() * 8, '\0');
  std::memcpy(out.data(), header.data(), out.size());
  return out + body;
}

template <class T>
std::string_view bytesOf(const std::vector<T>& v) {
  return {reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T)};
}

}  // namespace

VtuEncoder::VtuEncoder(const Model& model, VtuOptions options) : model_(model), options_(options) {}

std::string VtuEncoder::block(std::string_view payload) const {
  return options_.compress ? zlibBlock(payload) : rawBlock(payload);
}

void VtuEncoder::encodeConstants() {
  const std::size_t ne = model_.edgeCount(), nm = model_.vertexCount();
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
  connectivity_ = block(narrow ? bytesOf(conn32) : bytesOf(conn64));
  offsets_ = block(narrow ? bytesOf(offs32) : bytesOf(offs64));
  types_ = block(std::string(ne, '\3'));  // VTK_LINE
  std::string fixed(nm, '\0');
  for (std::size_t i = 0; i < nm && i < model_.fixed.size(); ++i) fixed[i] = model_.fixed[i] != 0 ? 1 : 0;
  fixed_ = block(fixed);
}

std::string VtuEncoder::encode(const State& state) {
  if (!idType_) encodeConstants();
  const std::size_t nm = model_.vertexCount(), ne = model_.edgeCount();
  std::vector<double> disp(3 * nm), voigt(ne), damper(ne);
  for (std::size_t i = 0; i < nm; ++i) {
    const Vec3 d = state.x[i] - model_.mesh.positions[i];
    disp[3 * i] = d.x;
    disp[3 * i + 1] = d.y;
    disp[3 * i + 2] = d.z;
  }
  for (std::size_t e = 0; e < ne; ++e) {
    const Edge& edge = model_.mesh.edges[e];
    voigt[e] = state.lv[e] - model_.restLength[e];
    damper[e] = norm(state.x[edge.b] - state.x[edge.a]) - state.lv[e];
  }
  static_assert(sizeof(Vec3) == 3 * sizeof(double));
  const std::string_view points{reinterpret_cast<const char*>(state.x.data()), nm * sizeof(Vec3)};
  const std::string_view velocity{reinterpret_cast<const char*>(state.v.data()), nm * sizeof(Vec3)};
  const std::string pointBlocks[3] = {block(bytesOf(disp)), block(velocity), block(points)};
  const std::string cellBlocks[2] = {block(bytesOf(voigt)), block(bytesOf(damper))};

  struct Array {
    const char* type;
    const char* name;
    int components;
    const std::string* data;
  };
  const Array point[] = {{"Float64", "displacement", 3, &pointBlocks[0]},
                         {"Float64", "velocity", 3, &pointBlocks[1]},
                         {"UInt8", "fixed", 1, &fixed_}};
  const Array cell[] = {{"Float64", "voigt_extension", 1, &cellBlocks[0]},
                        {"Float64", "damper_extension", 1, &cellBlocks[1]}};
  const Array topology[] = {{idType_, "connectivity", 1, &connectivity_},
                            {idType_, "offsets", 1, &offsets_},
                            {"UInt8", "types", 1, &types_}};
  const Array coords = {"Float64", "Points", 3, &pointBlocks[2]};

  std::size_t offset = 0, total = 0;
  std::string xml;
  const auto declare = [&](const Array& a) {
    xml += "        <DataArray type=\"";
    xml += a.type;
    xml += "\" Name=\"";
    xml += a.name;
    xml += "\"";
    if (a.components > 1) xml += " NumberOfComponents=\"" + std::to_string(a.components) + "\"";
    xml += " format=\"appended\" offset=\"" + std::to_string(offset) + "\"/>\n";
    offset += a.data->size();
  };
  xml = "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
        "header_type=\"UInt64\"";
  xml += options_.compress ? " compressor=\"vtkZLibDataCompressor\">\n" : ">\n";
  xml += "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"" + std::to_string(nm) + "\" NumberOfCells=\"" +
         std::to_string(ne) + "\">\n      <PointData Vectors=\"displacement\">\n";
  for (const Array& a : point) declare(a);
  xml += "      </PointData>\n      <Points>\n";
  declare(coords);
  xml += "      </Points>\n      <CellData Scalars=\"damper_extension\">\n";
  for (const Array& a : cell) declare(a);
  xml += "      </CellData>\n      <Cells>\n";
  for (const Array& a : topology) declare(a);
  xml += "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _";
  total = offset;
  std::string out;
  out.reserve(xml.size() + total + 40);
  out += xml;
  for (const Array& a : point) out += *a.data;
  out += *coords.data;
  for (const Array& a : cell) out += *a.data;
  for (const Array& a : topology) out += *a.data;
  out += "\n  </AppendedData>\n</VTKFile>\n";
  return out;
}

std::string vtuText(const Model& model, const State& state, VtuOptions options) {
  return VtuEncoder(model, options).encode(state);
}

}  // namespace rheo
