// Vertex selections and sub-tables of scenario files (scenario_tables.hpp).
#include <set>

#include "io/scenario_tables.hpp"

namespace rheo::detail {

namespace {

bool inside(const Bounds& b, const Vec3& p) {
  return b.lo.x <= p.x && p.x <= b.hi.x && b.lo.y <= p.y && p.y <= b.hi.y && b.lo.z <= p.z && p.z <= b.hi.z;
}

}  // namespace

Result<std::vector<std::uint32_t>> selectVertices(const TableReader& r, const Mesh& mesh) {
  if (r.has("nodes") == r.has("box")) return Error{r.whereTable() + ": give exactly one of 'nodes' or 'box'"};
  std::vector<std::uint32_t> ids;
  if (r.has("nodes")) {
    auto list = r.integers("nodes");
    if (!list) return list.error();
    std::set<std::int64_t> seen;
    for (std::int64_t id : *list) {
      if (id < 0 || static_cast<std::size_t>(id) >= mesh.vertexCount())
        return Error{r.where("nodes") + ": vertex " + std::to_string(id) + " does not exist (the object has " +
                     std::to_string(mesh.vertexCount()) + " vertices, ids 0.." + std::to_string(mesh.vertexCount() - 1) + ")"};
      if (!seen.insert(id).second) return Error{r.where("nodes") + ": vertex " + std::to_string(id) + " listed twice"};
      ids.push_back(static_cast<std::uint32_t>(id));
    }
    if (ids.empty()) return Error{r.where("nodes") + ": selects no vertex"};
    return ids;
  }
  auto b = r.box("box", mesh.dimension);
  if (!b) return b.error();
  for (std::size_t i = 0; i < mesh.vertexCount(); ++i)
    if (inside(*b, mesh.positions[i])) ids.push_back(static_cast<std::uint32_t>(i));
  if (ids.empty()) return Error{r.where("box") + ": selects no vertex"};
  return ids;
}

const toml::table* subTable(const toml::table& root, std::string_view key, const std::string& origin, Status& status) {
  const toml::node* n = root.get(key);
  if (!n) return nullptr;
  if (!n->is_table()) status = Error{origin + ":" + std::to_string(n->source().begin.line) + ": '" + std::string(key) + "' must be a table"};
  return n->as_table();
}

}  // namespace rheo::detail
