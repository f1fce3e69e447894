/// \file
/// Gmsh MSH reader: formats 2.2 and 4.1, ASCII and binary, written from the
/// format description in the Gmsh reference manual (no Gmsh code is used or
/// linked; see docs/mesh-import.md). Keeps 4-node tetrahedra, or 3-node
/// triangles when there are none; every other element type is skipped.
///
/// Parsing errors are thrown as ParseError inside this file only and turned
/// into the Error of readGmsh; they name the file and the line (ASCII) or the
/// byte offset (binary) where the offending value starts.

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <string>
#include <string_view>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "rheo/mesh.hpp"

namespace rheo {
namespace {

struct ParseError {
  std::string message;
};

constexpr int kTriangle = 2;     // 3-node triangle
constexpr int kTetrahedron = 4;  // 4-node tetrahedron

/// Nodes per element of the Gmsh element types (reference manual, "MSH file
/// format"); 0 for a type this reader does not know.
int nodesPerElement(int type) {
  static constexpr std::array<int, 32> kNodes = {0,  2,  3, 4, 4, 8,  6,  5,  3,  6,  9,
                                                 10, 27, 18, 14, 1, 8, 20, 15, 13, 9,  10,
                                                 12, 15, 15, 21, 4, 5, 6,  20, 35, 56};
  if (type >= 1 && type <= 31) return kNodes[static_cast<std::size_t>(type)];
  if (type == 92) return 64;   // 64-node third-order hexahedron
  if (type == 93) return 125;  // 125-node fourth-order hexahedron
  return 0;
}

/// Reads values from the whole file held in memory: whitespace-separated
/// tokens (ASCII) or raw little- or big-endian values (binary).
class Cursor {
 public:
  Cursor(std::string path, std::string data) : path_(std::move(path)), data_(std::move(data)) {}

  bool binary = false;      ///< values are raw bytes (set by $MeshFormat)
  bool swap = false;        ///< file endianness differs from this machine's
  int sizeTBytes = 8;       ///< 4.1 binary: bytes of a size_t value
  std::string section;      ///< "$Nodes" etc., named in messages

  std::size_t pos() const { return pos_; }
  std::size_t remaining() const { return data_.size() - pos_; }

  /// "file:line" (ASCII) or "file: byte offset" (binary) of a position.
  std::string where(std::size_t at) const {
    if (binary) return fmt::format("{}: byte {}", path_, at);
    return fmt::format("{}:{}", path_, 1 + std::count(data_.begin(), data_.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  }
  [[noreturn]] void fail(std::size_t at, const std::string& what) const {
    throw ParseError{fmt::format("{}: {}{}", where(at), section.empty() ? "" : "in " + section + ": ", what)};
  }
  [[noreturn]] void failHere(const std::string& what) const { fail(pos_, what); }
  /// An error about the file as a whole (no line or offset).
  [[noreturn]] void failFile(const std::string& what) const { throw ParseError{fmt::format("{}: {}", path_, what)}; }

  /// Skips whitespace and returns where the next value starts.
  std::size_t here() {
    if (!binary) skipSpace();
    return pos_;
  }
  bool atEnd() {
    skipSpace();
    return pos_ >= data_.size();
  }

  /// The next whitespace-separated token (ASCII, also the section markers of binary files).
  std::string_view token(std::string_view what) {
    skipSpace();
    if (pos_ >= data_.size()) failHere(fmt::format("file ends where {} was expected (truncated?)", what));
    const std::size_t start = pos_;
    while (pos_ < data_.size() && !isSpace(data_[pos_])) ++pos_;
    tokenAt_ = start;
    return std::string_view(data_).substr(start, pos_ - start);
  }
  void expect(std::string_view marker) {
    const std::string_view t = token(marker);
    if (t != marker) fail(tokenAt_, fmt::format("expected {}, found '{}'", marker, clip(t)));
  }
  /// Moves past the end of the current line.
  void skipLine() {
    const std::size_t nl = data_.find('\n', pos_);
    pos_ = nl == std::string::npos ? data_.size() : nl + 1;
  }
  /// Consumes the line end that precedes binary data.
  void endHeaderLine() {
    while (pos_ < data_.size() && (data_[pos_] == ' ' || data_[pos_] == '\r')) ++pos_;
    if (pos_ >= data_.size() || data_[pos_] != '\n') failHere("expected a line end before binary data");
    ++pos_;
  }
  /// Moves past "$End<name>" at the start of a line.
  void skipSection(std::string_view name, std::size_t start) {
    const std::string marker = fmt::format("\n$End{}", name);
    const std::size_t at = data_.find(marker, pos_);
    if (at == std::string::npos) fail(start, fmt::format("section ${} has no $End{} (truncated?)", name, name));
    pos_ = at + marker.size();
  }

  /// An ASCII unsigned integer, also inside binary files (header counts).
  std::uint64_t asciiSize(std::string_view what) { return parseToken<std::uint64_t>(what); }
  std::int64_t asciiInt(std::string_view what) { return parseToken<std::int64_t>(what); }

  /// A size_t of format 4.1 (binary: sizeTBytes bytes).
  std::uint64_t size(std::string_view what) {
    if (!binary) return asciiSize(what);
    if (sizeTBytes == 4) return raw<std::uint32_t>(what);
    return raw<std::uint64_t>(what);
  }
  /// An int (binary: 4 bytes).
  std::int64_t integer(std::string_view what) {
    return binary ? raw<std::int32_t>(what) : asciiInt(what);
  }
  /// A double (binary: 8 bytes).
  double real(std::string_view what) { return binary ? raw<double>(what) : parseToken<double>(what); }

  /// A raw binary value of type T, byte-swapped when the file's endianness differs.
  template <class T>
  T raw(std::string_view what) {
    if (remaining() < sizeof(T)) failHere(fmt::format("file ends where {} was expected (truncated?)", what));
    std::array<char, sizeof(T)> bytes{};
    std::memcpy(bytes.data(), data_.data() + pos_, sizeof(T));
    if (swap) std::reverse(bytes.begin(), bytes.end());
    T value{};
    std::memcpy(&value, bytes.data(), sizeof(T));
    pos_ += sizeof(T);
    return value;
  }
  void skipBytes(std::size_t n, std::string_view what) {
    if (remaining() < n) failHere(fmt::format("file ends where {} was expected (truncated?)", what));
    pos_ += n;
  }

 private:
  static bool isSpace(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }
  static std::string clip(std::string_view t) {
    return t.size() > 40 ? std::string(t.substr(0, 40)) + "..." : std::string(t);
  }
  void skipSpace() {
    while (pos_ < data_.size() && isSpace(data_[pos_])) ++pos_;
  }
  template <class T>
  T parseToken(std::string_view what) {
    std::string_view t = token(what);
    if constexpr (std::is_floating_point_v<T>) {
      if (t.size() > 1 && t[0] == '+') t.remove_prefix(1);
    }
    T value{};
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (ec != std::errc() || end != t.data() + t.size()) {
      fail(tokenAt_, fmt::format("expected {}, found '{}'", what, clip(t)));
    }
    return value;
  }

  std::string path_;
  std::string data_;
  std::size_t pos_ = 0;
  std::size_t tokenAt_ = 0;
};

/// A kept element as read: node tags, element tag and where it starts.
struct RawCell {
  std::array<std::uint64_t, 4> nodes{};
  std::uint64_t tag = 0;
  std::size_t at = 0;
};

/// What the sections hold, in file order.
struct Parsed {
  int version = 0;                                   ///< 22 or 41
  std::vector<Vec3> positions;                       ///< [nodes in file]
  std::vector<std::uint64_t> nodeTag;                ///< [nodes in file]
  std::vector<std::size_t> nodeAt;                   ///< [nodes in file] where the coordinates start
  std::unordered_map<std::uint64_t, std::uint32_t> index;  ///< node tag -> file index
  std::vector<RawCell> tets, triangles;
  std::set<int> skippedTypes;
  bool sawNodes = false, sawElements = false;
};

void addNode(Cursor& c, Parsed& p, std::uint64_t tag, std::size_t at) {
  const double x = c.real("an x coordinate");
  const double y = c.real("a y coordinate");
  const double z = c.real("a z coordinate");
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
    c.fail(at, fmt::format("node {} has a non-finite coordinate", tag));
  }
  if (p.positions.size() >= kNoVertex) c.fail(at, "more than 2^32 - 1 nodes");
  const auto [it, fresh] = p.index.emplace(tag, static_cast<std::uint32_t>(p.positions.size()));
  if (!fresh) c.fail(at, fmt::format("node tag {} defined twice", tag));
  p.positions.push_back({x, y, z});
  p.nodeTag.push_back(tag);
  p.nodeAt.push_back(at);
}

/// Reads one element's tag and `count` node tags; keeps tetrahedra and triangles.
void addElement(Cursor& c, Parsed& p, int type, int count, std::uint64_t tag, std::size_t at,
                bool tagsAreInt) {
  RawCell cell{{}, tag, at};
  for (int k = 0; k < count; ++k) {
    const std::uint64_t node = tagsAreInt ? static_cast<std::uint64_t>(c.integer("a node tag"))
                                          : c.size("a node tag");
    if (k < 4) cell.nodes[static_cast<std::size_t>(k)] = node;
  }
  if (type == kTetrahedron) {
    p.tets.push_back(cell);
  } else if (type == kTriangle) {
    p.triangles.push_back(cell);
  } else {
    p.skippedTypes.insert(type);
  }
}

/// Guards a declared count against the bytes left, before anything is reserved.
void checkCount(Cursor& c, std::size_t at, std::uint64_t count, std::string_view what) {
  if (count > c.remaining()) {
    c.fail(at, fmt::format("declares {} {}, more than the rest of the file can hold (truncated?)", count, what));
  }
}

// ---- $MeshFormat -------------------------------------------------------------

void readMeshFormat(Cursor& c, Parsed& p) {
  const std::string_view first = c.token("$MeshFormat");
  if (first != "$MeshFormat") c.fail(0, "not a Gmsh MSH file: it does not start with $MeshFormat");
  c.section = "$MeshFormat";
  const std::size_t versionAt = c.here();
  const std::string version(c.token("the version number"));
  if (version == "4.1") {
    p.version = 41;
  } else if (version == "2.2") {
    p.version = 22;
  } else {
    c.fail(versionAt, fmt::format("MSH version {} is not supported (rheo reads 4.1 and 2.2, ASCII or "
                                  "binary; convert with: gmsh in.msh -save -format msh41 -o out.msh)",
                                  version));
  }
  const std::size_t typeAt = c.here();
  const std::int64_t fileType = c.asciiInt("the file type (0 ASCII, 1 binary)");
  if (fileType != 0 && fileType != 1) c.fail(typeAt, fmt::format("file type {} is neither 0 (ASCII) nor 1 (binary)", fileType));
  const std::size_t sizeAt = c.here();
  const std::int64_t dataSize = c.asciiInt("the data size");
  if (fileType == 1) {
    const bool ok = p.version == 41 ? (dataSize == 4 || dataSize == 8) : dataSize == 8;
    if (!ok) c.fail(sizeAt, fmt::format("binary data size {} is not supported (4.1: 4 or 8; 2.2: 8)", dataSize));
    c.binary = true;
    c.sizeTBytes = static_cast<int>(dataSize);
    c.endHeaderLine();
    const std::size_t oneAt = c.pos();
    const auto one = c.raw<std::uint32_t>("the endianness marker (binary int 1)");
    if (one == 0x01000000u) {
      c.swap = true;
    } else if (one != 1) {
      c.fail(oneAt, fmt::format("endianness marker is 0x{:08x}, expected the int 1", one));
    }
  }
  c.expect("$EndMeshFormat");
}

// ---- format 4.1 --------------------------------------------------------------

void skipEntityList(Cursor& c, std::string_view what) {
  const std::size_t at = c.here();
  const std::uint64_t n = c.size(what);
  checkCount(c, at, n, what);
  for (std::uint64_t i = 0; i < n; ++i) c.integer(what);
}

/// $Entities holds nothing rheo needs, but binary files must be parsed to skip it.
void readEntities41(Cursor& c) {
  std::array<std::uint64_t, 4> counts{};
  for (auto& n : counts) {
    const std::size_t at = c.here();
    n = c.size("an entity count");
    checkCount(c, at, n, "entities");
  }
  for (int dim = 0; dim < 4; ++dim) {
    for (std::uint64_t i = 0; i < counts[static_cast<std::size_t>(dim)]; ++i) {
      c.integer("an entity tag");
      for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) c.real("an entity bounding box");
      skipEntityList(c, "physical tags");
      if (dim > 0) skipEntityList(c, "bounding entities");
    }
  }
  c.expect("$EndEntities");
}

void readNodes41(Cursor& c, Parsed& p) {
  const std::size_t headerAt = c.here();
  const std::uint64_t blocks = c.size("the number of node blocks");
  const std::uint64_t total = c.size("the number of nodes");
  c.size("the minimum node tag");
  c.size("the maximum node tag");
  checkCount(c, headerAt, total, "nodes");
  p.positions.reserve(p.positions.size() + total);
  std::uint64_t seen = 0;
  std::vector<std::uint64_t> tags;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::size_t blockAt = c.here();
    const std::int64_t dim = c.integer("an entity dimension");
    c.integer("an entity tag");
    const std::int64_t parametric = c.integer("the parametric flag");
    const std::uint64_t n = c.size("the number of nodes in the block");
    if (dim < 0 || dim > 3) c.fail(blockAt, fmt::format("entity dimension {} is not 0-3", dim));
    if (parametric != 0 && parametric != 1) c.fail(blockAt, fmt::format("parametric flag {} is not 0 or 1", parametric));
    checkCount(c, blockAt, n, "nodes");
    tags.resize(n);
    for (auto& t : tags) t = c.size("a node tag");
    for (const std::uint64_t t : tags) {
      const std::size_t at = c.here();
      addNode(c, p, t, at);
      for (std::int64_t k = 0; k < (parametric ? dim : 0); ++k) c.real("a parametric coordinate");
    }
    seen += n;
  }
  if (seen != total) c.fail(headerAt, fmt::format("header declares {} nodes but its blocks hold {}", total, seen));
  c.expect("$EndNodes");
}

void readElements41(Cursor& c, Parsed& p) {
  const std::size_t headerAt = c.here();
  const std::uint64_t blocks = c.size("the number of element blocks");
  const std::uint64_t total = c.size("the number of elements");
  c.size("the minimum element tag");
  c.size("the maximum element tag");
  std::uint64_t seen = 0;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::size_t blockAt = c.here();
    c.integer("an entity dimension");
    c.integer("an entity tag");
    const int type = static_cast<int>(c.integer("an element type"));
    const std::uint64_t n = c.size("the number of elements in the block");
    checkCount(c, blockAt, n, "elements");
    const int count = nodesPerElement(type);
    if (count == 0) {
      if (c.binary) c.fail(blockAt, fmt::format("element type {} is unknown, so its size is too", type));
      p.skippedTypes.insert(type);
      c.skipLine();
      for (std::uint64_t i = 0; i < n; ++i) c.skipLine();
    } else {
      for (std::uint64_t i = 0; i < n; ++i) {
        const std::size_t at = c.here();
        const std::uint64_t tag = c.size("an element tag");
        addElement(c, p, type, count, tag, at, false);
      }
    }
    seen += n;
  }
  if (seen != total) c.fail(headerAt, fmt::format("header declares {} elements but its blocks hold {}", total, seen));
  c.expect("$EndElements");
}

// ---- format 2.2 --------------------------------------------------------------

void readNodes22(Cursor& c, Parsed& p) {
  const std::size_t headerAt = c.here();
  const std::uint64_t n = c.asciiSize("the number of nodes");
  checkCount(c, headerAt, n, "nodes");
  if (c.binary) c.endHeaderLine();
  p.positions.reserve(p.positions.size() + n);
  for (std::uint64_t i = 0; i < n; ++i) {
    const std::size_t at = c.here();
    const std::int64_t tag = c.integer("a node tag");
    if (tag <= 0) c.fail(at, fmt::format("node tag {} is not positive", tag));
    addNode(c, p, static_cast<std::uint64_t>(tag), at);
  }
  c.expect("$EndNodes");
}

void readElementsAscii22(Cursor& c, Parsed& p, std::uint64_t n) {
  for (std::uint64_t i = 0; i < n; ++i) {
    const std::size_t at = c.here();
    const std::uint64_t tag = c.asciiSize("an element tag");
    const int type = static_cast<int>(c.integer("an element type"));
    const std::int64_t tags = c.integer("the number of element tags");
    if (tags < 0) c.fail(at, fmt::format("element {} has {} tags", tag, tags));
    for (std::int64_t k = 0; k < tags; ++k) c.integer("a physical or entity tag");
    const int count = nodesPerElement(type);
    if (count == 0) {
      p.skippedTypes.insert(type);
      c.skipLine();
    } else {
      addElement(c, p, type, count, tag, at, true);
    }
  }
}

/// Binary 2.2 elements come in blocks headed by (type, count, number of tags).
void readElementsBinary22(Cursor& c, Parsed& p, std::uint64_t n) {
  std::uint64_t seen = 0;
  while (seen < n) {
    const std::size_t blockAt = c.pos();
    const int type = c.raw<std::int32_t>("an element block type");
    const std::int32_t count = c.raw<std::int32_t>("an element block count");
    const std::int32_t tags = c.raw<std::int32_t>("an element block tag count");
    const int nodes = nodesPerElement(type);
    if (nodes == 0) c.fail(blockAt, fmt::format("element type {} is unknown, so its size is too", type));
    if (count <= 0 || tags < 0 || static_cast<std::uint64_t>(count) > n - seen) {
      c.fail(blockAt, fmt::format("bad element block header (type {}, {} elements, {} tags)", type, count, tags));
    }
    for (std::int32_t i = 0; i < count; ++i) {
      const std::size_t at = c.pos();
      const auto tag = static_cast<std::uint64_t>(c.raw<std::int32_t>("an element tag"));
      c.skipBytes(4 * static_cast<std::size_t>(tags), "element tags");
      addElement(c, p, type, nodes, tag, at, true);
    }
    seen += static_cast<std::uint64_t>(count);
  }
}

void readElements22(Cursor& c, Parsed& p) {
  const std::size_t headerAt = c.here();
  const std::uint64_t n = c.asciiSize("the number of elements");
  checkCount(c, headerAt, n, "elements");
  if (c.binary) {
    c.endHeaderLine();
    readElementsBinary22(c, p, n);
  } else {
    readElementsAscii22(c, p, n);
  }
  c.expect("$EndElements");
}

// ---- sections ------------------------------------------------------------------

void readSections(Cursor& c, Parsed& p) {
  while (!c.atEnd()) {
    c.section.clear();
    const std::size_t at = c.here();
    const std::string name(c.token("a section"));
    if (name.size() < 2 || name[0] != '$' || name.starts_with("$End")) {
      c.fail(at, fmt::format("expected a section such as $Nodes, found '{}'", name.substr(0, 40)));
    }
    const bool parsed = name == "$Nodes" || name == "$Elements" || (name == "$Entities" && p.version == 41);
    if (!parsed) {
      c.skipSection(std::string_view(name).substr(1), at);  // $PhysicalNames, $NodeData, ...
      continue;
    }
    c.section = name;
    if (c.binary && p.version == 41) c.endHeaderLine();
    if (name == "$Nodes") {
      p.version == 41 ? readNodes41(c, p) : readNodes22(c, p);
      p.sawNodes = true;
    } else if (name == "$Elements") {
      p.version == 41 ? readElements41(c, p) : readElements22(c, p);
      p.sawElements = true;
    } else {
      readEntities41(c);
    }
  }
  c.section.clear();
}

// ---- building the Mesh -----------------------------------------------------------

/// Maps node tags to file indices, marks the used nodes and renumbers them in
/// file order; returns the cells in new ids.
std::vector<Cell> resolveCells(Cursor& c, const Parsed& p, const std::vector<RawCell>& raw, int corners,
                               std::vector<std::uint32_t>& newId) {
  std::vector<Cell> cells(raw.size());
  newId.assign(p.positions.size(), kNoVertex);
  for (std::size_t i = 0; i < raw.size(); ++i) {
    for (int k = 0; k < corners; ++k) {
      const std::uint64_t tag = raw[i].nodes[static_cast<std::size_t>(k)];
      const auto it = p.index.find(tag);
      if (it == p.index.end()) {
        c.fail(raw[i].at, fmt::format("element {} uses node tag {}, which $Nodes does not define", raw[i].tag, tag));
      }
      cells[i][static_cast<std::size_t>(k)] = it->second;
      newId[it->second] = 0;
    }
    if (corners == 3) cells[i][3] = kNoVertex;
  }
  std::uint32_t next = 0;
  for (auto& id : newId) {
    if (id != kNoVertex) id = next++;
  }
  for (auto& cell : cells) {
    for (int k = 0; k < corners; ++k) cell[static_cast<std::size_t>(k)] = newId[cell[static_cast<std::size_t>(k)]];
  }
  return cells;
}

/// The kept cells in new vertex ids, and for each new id its index in the file.
struct Built {
  Mesh mesh;
  const std::vector<RawCell>* raw = nullptr;  ///< [n_c] where each cell came from
  std::vector<std::uint32_t> fileIndex;       ///< [n_m] new vertex id -> node in file order
};

Built buildMesh(Cursor& c, const Parsed& p) {
  if (!p.sawNodes) c.failFile("the file has no $Nodes section");
  if (!p.sawElements) c.failFile("the file has no $Elements section");
  const bool solid = !p.tets.empty();
  if (!solid && p.triangles.empty()) {
    std::string types;
    for (const int t : p.skippedTypes) types += fmt::format("{}{}", types.empty() ? "" : ", ", t);
    c.failFile(fmt::format("no 4-node tetrahedra (type 4) or 3-node triangles (type 2); element types found: {}",
                           types.empty() ? "none" : types));
  }
  Built b;
  b.raw = solid ? &p.tets : &p.triangles;
  b.mesh.dimension = solid ? 3 : 2;
  std::vector<std::uint32_t> newId;
  b.mesh.cells = resolveCells(c, p, *b.raw, solid ? 4 : 3, newId);
  for (std::size_t i = 0; i < p.positions.size(); ++i) {
    if (newId[i] == kNoVertex) continue;
    const std::size_t first = b.fileIndex.empty() ? i : b.fileIndex.front();
    if (!solid && p.positions[i].z != p.positions[first].z) {
      c.fail(p.nodeAt[i], fmt::format("node {} has z = {} but node {} has z = {}: a mesh of triangles only "
                                      "must lie in one plane z = const (a 3D mesh needs tetrahedra)",
                                      p.nodeTag[i], p.positions[i].z, p.nodeTag[first], p.positions[first].z));
    }
    b.fileIndex.push_back(static_cast<std::uint32_t>(i));
    b.mesh.positions.push_back(solid ? p.positions[i] : Vec3{p.positions[i].x, p.positions[i].y, 0.0});
  }
  return b;
}

/// Puts the file position of the first cell or vertex that validateMesh's
/// message names in front of it ("mesh.msh:40: element 7: tetrahedron 3 (...)
/// is inverted"); a message naming neither is returned unchanged.
std::string locate(const Cursor& c, const Parsed& p, const Built& b, const std::string& path,
                   const std::string& message) {
  static const std::regex kCell(R"((tetrahedron|triangle) (\d+))");
  static const std::regex kVertex(R"((vertex|edge \d+-)(\d+))");
  std::smatch m;
  std::string place;
  if (std::regex_search(message, m, kCell) && std::stoull(m[2].str()) < b.raw->size()) {
    const RawCell& cell = (*b.raw)[std::stoull(m[2].str())];
    place = fmt::format("{}: element {}", c.where(cell.at), cell.tag);
  } else if (std::regex_search(message, m, kVertex) && std::stoull(m[2].str()) < b.fileIndex.size()) {
    const std::uint32_t node = b.fileIndex[std::stoull(m[2].str())];
    place = fmt::format("{}: node {}", c.where(p.nodeAt[node]), p.nodeTag[node]);
  } else {
    return message;
  }
  const std::string prefix = path + ": ";
  const std::string rest = message.starts_with(prefix) ? message.substr(prefix.size()) : message;
  return place + ": " + rest;
}

/// Used nodes at exactly one position (validateMesh catches those joined by
/// an edge; these share no cell, so the object would come apart there).
void checkCoincident(const Cursor& c, const Parsed& p, const Built& b) {
  const auto& x = b.mesh.positions;
  std::vector<std::uint32_t> order(x.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto key = [&](std::uint32_t i) { return std::tuple(x[i].x, x[i].y, x[i].z, i); };
  std::sort(order.begin(), order.end(), [&](auto i, auto j) { return key(i) < key(j); });
  std::uint32_t later = kNoVertex, earlier = kNoVertex;
  for (std::size_t k = 1, first = 0; k < order.size(); ++k) {
    if (!(x[order[k]] == x[order[first]])) {
      first = k;
    } else if (order[k] < later) {
      later = order[k];
      earlier = order[first];
    }
  }
  if (later == kNoVertex) return;
  const std::uint32_t a = b.fileIndex[later], e = b.fileIndex[earlier];
  throw ParseError{fmt::format("{}: node {} and node {} share the position ({}, {}, {})", c.where(p.nodeAt[a]),
                               p.nodeTag[a], p.nodeTag[e], x[later].x, x[later].y, x[later].z)};
}

Result<std::string> readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{fmt::format("{}: cannot open mesh file ({})", path, std::strerror(errno))};
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return Error{fmt::format("{}: cannot read mesh file", path)};
  return data;
}

}  // namespace

Result<Mesh> readGmsh(const std::string& path) {
  auto data = readWholeFile(path);
  if (!data) return data.error();
  Cursor cursor(path, std::move(data).value());
  Parsed parsed;
  Built built;
  try {
    readMeshFormat(cursor, parsed);
    readSections(cursor, parsed);
    built = buildMesh(cursor, parsed);
  } catch (const ParseError& e) {
    return Error{e.message};
  }
  built.mesh.edges = edgesFromCells(built.mesh.cells);
  if (Status s = validateMesh(built.mesh, path); !s) {
    return Error{locate(cursor, parsed, built, path, s.error().message)};
  }
  try {
    checkCoincident(cursor, parsed, built);
  } catch (const ParseError& e) {
    return Error{e.message};
  }
  return std::move(built.mesh);
}

}  // namespace rheo
