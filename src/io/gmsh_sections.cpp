// The sections of a Gmsh MSH file, formats 2.2 and 4.1 (gmsh_parse.hpp): the
// header, nodes, elements and (4.1) entities; other sections are skipped.
#include <cmath>

#include "io/gmsh_parse.hpp"

namespace rheo::detail {

int nodesPerElement(int type) {
  static constexpr std::array<int, 32> kNodes = {0,  2,  3, 4, 4, 8,  6,  5,  3,  6,  9,
                                                 10, 27, 18, 14, 1, 8, 20, 15, 13, 9,  10,
                                                 12, 15, 15, 21, 4, 5, 6,  20, 35, 56};
  if (type >= 1 && type <= 31) return kNodes[static_cast<std::size_t>(type)];
  if (type == 92) return 64;   // 64-node third-order hexahedron
  if (type == 93) return 125;  // 125-node fourth-order hexahedron
  return 0;
}

namespace {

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

/// The header of a 4.1 $Nodes or $Elements section ("node" or "element"):
/// where it starts, the number of blocks and of items.
struct BlockHeader {
  std::size_t at = 0;
  std::uint64_t blocks = 0, total = 0;
};

BlockHeader readBlockHeader(Cursor& c, std::string_view item) {
  BlockHeader h{c.here(), 0, 0};
  h.blocks = c.size(fmt::format("the number of {} blocks", item));
  h.total = c.size(fmt::format("the number of {}s", item));
  c.size(fmt::format("the minimum {} tag", item));
  c.size(fmt::format("the maximum {} tag", item));
  return h;
}

void checkBlockTotal(Cursor& c, const BlockHeader& h, std::uint64_t seen, std::string_view item) {
  if (seen != h.total) c.fail(h.at, fmt::format("header declares {} {}s but its blocks hold {}", h.total, item, seen));
}

void readNodes41(Cursor& c, Parsed& p) {
  const BlockHeader h = readBlockHeader(c, "node");
  checkCount(c, h.at, h.total, "nodes");
  p.positions.reserve(p.positions.size() + h.total);
  std::uint64_t seen = 0;
  std::vector<std::uint64_t> tags;
  for (std::uint64_t b = 0; b < h.blocks; ++b) {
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
  checkBlockTotal(c, h, seen, "node");
  c.expect("$EndNodes");
}

void readElements41(Cursor& c, Parsed& p) {
  const BlockHeader h = readBlockHeader(c, "element");
  std::uint64_t seen = 0;
  for (std::uint64_t b = 0; b < h.blocks; ++b) {
    const std::size_t blockAt = c.here();
    c.integer("an entity dimension");
    c.integer("an entity tag");
    const int type = static_cast<int>(c.integer("an element type"));
    const std::uint64_t n = c.size("the number of elements in the block");
    checkCount(c, blockAt, n, "elements");
    const int count = nodesPerElement(type);
    if (count == 0) {
      if (c.binary) c.fail(blockAt, fmt::format("element type {} is unknown, so the size of its binary block is unknown too", type));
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
  checkBlockTotal(c, h, seen, "element");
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
    if (nodes == 0) c.fail(blockAt, fmt::format("element type {} is unknown, so the size of its binary block is unknown too", type));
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

}  // namespace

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

// ---- sections ------------------------------------------------------------------

void readSections(Cursor& c, Parsed& p) {
  while (!c.atEnd()) {
    c.section.clear();
    const std::size_t at = c.here();
    const std::string name(c.token("a section"));
    if (name.size() < 2 || name[0] != '$' || name.starts_with("$End")) {
      c.fail(at, fmt::format("expected a section such as $Nodes, found '{}'", Cursor::clip(name)));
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

}  // namespace rheo::detail
