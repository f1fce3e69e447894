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
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <regex>
#include <tuple>

#include "io/gmsh_parse.hpp"
#include "rheo/input_file.hpp"

namespace rheo {
namespace {

using detail::Cursor;
using detail::ParseError;
using detail::Parsed;
using detail::RawCell;
using detail::readMeshFormat;
using detail::readSections;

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
  // Without tetrahedra the triangles make a 2D object; a block of a type no
  // Gmsh version defines is more likely a damaged tetrahedron block.
  for (const int t : p.skippedTypes)
    if (!solid && detail::nodesPerElement(t) == 0)
      c.failFile(fmt::format("no 4-node tetrahedra (type 4), and element type {} is not a Gmsh element type "
                             "(a damaged block?); a 2D mesh holds triangles (type 2) only",
                             t));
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

}  // namespace

Result<Mesh> readGmsh(const std::string& path) {
  auto data = readInputFile(path, "mesh file");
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
