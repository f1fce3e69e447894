// Scenario files (TOML) to Scenario; every error names file, line and key.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "io/toml_values.hpp"
#include "rheo/mesh.hpp"
#include "rheo/scenario.hpp"

namespace rheo {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Reads typed values out of one table, naming "file:line: key 'table.key'".
class TableReader {
 public:
  TableReader(const toml::table& table, std::string name, const std::string& origin)
      : table_(table), name_(std::move(name)), origin_(origin) {}

  std::string where(std::string_view key) const {
    const toml::node* n = table_.get(key);
    const auto line = n ? n->source().begin.line : table_.source().begin.line;
    return origin_ + ":" + std::to_string(line) + ": key '" + name_ + "." + std::string(key) + "'";
  }
  std::string whereTable() const {
    return origin_ + ":" + std::to_string(table_.source().begin.line) + ": [" + name_ + "]";
  }
  bool has(std::string_view key) const { return table_.contains(key); }
  const toml::node* node(std::string_view key) const { return table_.get(key); }

  Status allowOnly(std::initializer_list<std::string_view> keys) const {
    for (auto&& [key, value] : table_) {
      bool known = false;
      for (std::string_view k : keys) known = known || key.str() == k;
      if (!known)
        return Error{origin_ + ":" + std::to_string(key.source().begin.line) + ": unknown key '" + name_ + "." +
                     std::string(key.str()) + "'"};
    }
    return okStatus();
  }

  Result<double> number(std::string_view key) const {
    const toml::node* n = table_.get(key);
    if (!n) return Error{whereTable() + ": missing required key '" + std::string(key) + "'"};
    if (!n->is_number()) return Error{where(key) + ": expected a number"};
    const double v = *n->value<double>();
    if (!std::isfinite(v)) return Error{where(key) + ": must be finite, got " + std::to_string(v)};
    return v;
  }
  Result<double> number(std::string_view key, double fallback) const {
    return has(key) ? number(key) : Result<double>(fallback);
  }
  Result<double> positive(std::string_view key) const {
    auto v = number(key);
    if (v && !(*v > 0)) return Error{where(key) + ": must be > 0, got " + fmtNumber(*v)};
    return v;
  }
  Result<double> nonNegative(std::string_view key) const {
    auto v = number(key);
    if (v && *v < 0) return Error{where(key) + ": must be >= 0, got " + fmtNumber(*v)};
    return v;
  }
  Result<std::int64_t> integer(std::string_view key) const {
    const toml::node* n = table_.get(key);
    if (!n) return Error{whereTable() + ": missing required key '" + std::string(key) + "'"};
    if (!n->is_integer()) return Error{where(key) + ": expected an integer"};
    return *n->value<std::int64_t>();
  }
  Result<bool> boolean(std::string_view key, bool fallback) const {
    const toml::node* n = table_.get(key);
    if (!n) return fallback;
    if (!n->is_boolean()) return Error{where(key) + ": expected true or false"};
    return *n->value<bool>();
  }
  Result<std::string> string(std::string_view key) const {
    const toml::node* n = table_.get(key);
    if (!n) return Error{whereTable() + ": missing required key '" + std::string(key) + "'"};
    if (!n->is_string()) return Error{where(key) + ": expected a string"};
    return *n->value<std::string>();
  }
  Result<std::vector<double>> numbers(std::string_view key, std::size_t minCount, std::size_t maxCount) const {
    const toml::array* a = table_.get_as<toml::array>(key);
    if (!a) return Error{where(key) + ": expected an array of numbers"};
    std::vector<double> out;
    for (const toml::node& item : *a) {
      if (!item.is_number()) return Error{where(key) + ": expected an array of numbers"};
      const double v = *item.value<double>();
      if (!std::isfinite(v)) return Error{where(key) + ": values must be finite"};
      out.push_back(v);
    }
    if (out.size() < minCount || out.size() > maxCount) {
      const std::string want = minCount == maxCount ? std::to_string(minCount)
                                                    : std::to_string(minCount) + " to " + std::to_string(maxCount);
      return Error{where(key) + ": expected " + want + " values, got " + std::to_string(out.size())};
    }
    return out;
  }
  Result<std::vector<std::int64_t>> integers(std::string_view key) const {
    const toml::array* a = table_.get_as<toml::array>(key);
    if (!a) return Error{where(key) + ": expected an array of integers"};
    std::vector<std::int64_t> out;
    for (const toml::node& item : *a) {
      if (!item.is_integer()) return Error{where(key) + ": expected an array of integers"};
      out.push_back(*item.value<std::int64_t>());
    }
    return out;
  }
  Result<Vec3> vec3(std::string_view key) const {
    auto v = numbers(key, 2, 3);
    if (!v) return v.error();
    return Vec3{(*v)[0], (*v)[1], v->size() > 2 ? (*v)[2] : 0.0};
  }
  Result<Bounds> box(std::string_view key) const {
    const toml::array* a = table_.get_as<toml::array>(key);
    const auto bad = Error{where(key) + ": expected [[x0, y0, z0], [x1, y1, z1]]"};
    if (!a || a->size() != 2) return bad;
    Bounds b;
    for (std::size_t c = 0; c < 2; ++c) {
      const toml::array* corner = (*a)[c].as_array();
      if (!corner || corner->size() < 2 || corner->size() > 3) return bad;
      Vec3& p = c == 0 ? b.lo : b.hi;
      for (std::size_t i = 0; i < corner->size(); ++i) {
        if (!(*corner)[i].is_number()) return bad;
        p[i] = *(*corner)[i].value<double>();
      }
      if (corner->size() == 2) p.z = c == 0 ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    }
    return b;
  }
  static std::string fmtNumber(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }

 private:
  const toml::table& table_;
  std::string name_;
  const std::string& origin_;
};

bool inside(const Bounds& b, const Vec3& p) {
  return b.lo.x <= p.x && p.x <= b.hi.x && b.lo.y <= p.y && p.y <= b.hi.y && b.lo.z <= p.z && p.z <= b.hi.z;
}

// Vertex selection by `nodes = [...]` or `box = [[lo], [hi]]` (exactly one).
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
  auto b = r.box("box");
  if (!b) return b.error();
  for (std::size_t i = 0; i < mesh.vertexCount(); ++i)
    if (inside(*b, mesh.positions[i])) ids.push_back(static_cast<std::uint32_t>(i));
  if (ids.empty()) return Error{r.where("box") + ": selects no vertex"};
  return ids;
}

template <class F>
Status forEachTable(const toml::table& root, std::string_view key, const std::string& origin, F&& f) {
  const toml::node* n = root.get(key);
  if (!n) return okStatus();
  const toml::array* arr = n->as_array();
  if (!arr || !arr->is_array_of_tables())
    return Error{origin + ":" + std::to_string(n->source().begin.line) + ": '" + std::string(key) +
                 "' must be an array of tables ([[" + std::string(key) + "]])"};
  for (std::size_t i = 0; i < arr->size(); ++i) {
    TableReader r(*(*arr)[i].as_table(), std::string(key) + "[" + std::to_string(i) + "]", origin);
    if (auto s = f(r); !s) return s;
  }
  return okStatus();
}

const toml::table* subTable(const toml::table& root, std::string_view key, const std::string& origin, Status& status) {
  const toml::node* n = root.get(key);
  if (!n) return nullptr;
  if (!n->is_table()) status = Error{origin + ":" + std::to_string(n->source().begin.line) + ": '" + std::string(key) + "' must be a table"};
  return n->as_table();
}

// [object] points = [[x, y, z], ...] and edges = [[a, b], ...]: a truss
// without cells (the paper's single element of Fig. 8, hand-made objects).
Result<Mesh> buildTruss(const TableReader& r, const std::string& origin) {
  if (!r.has("edges")) return Error{r.whereTable() + ": 'points' needs 'edges'"};
  Mesh mesh;
  mesh.dimension = 3;
  const toml::array* pts = r.node("points")->as_array();
  const auto badPoints = Error{r.where("points") + ": expected [[x, y, z], ...]"};
  if (!pts || pts->empty()) return badPoints;
  for (const toml::node& item : *pts) {
    const toml::array* p = item.as_array();
    if (!p || p->size() != 3) return badPoints;
    Vec3 q;
    for (std::size_t i = 0; i < 3; ++i) {
      if (!(*p)[i].is_number()) return badPoints;
      q[i] = *(*p)[i].value<double>();
    }
    mesh.positions.push_back(q);
  }
  const toml::array* es = r.node("edges")->as_array();
  const auto badEdges = Error{r.where("edges") + ": expected [[a, b], ...] with vertex ids"};
  if (!es || es->empty()) return badEdges;
  for (const toml::node& item : *es) {
    const toml::array* e = item.as_array();
    if (!e || e->size() != 2 || !(*e)[0].is_integer() || !(*e)[1].is_integer()) return badEdges;
    const std::int64_t a = *(*e)[0].value<std::int64_t>(), b = *(*e)[1].value<std::int64_t>();
    const auto n = static_cast<std::int64_t>(mesh.positions.size());
    if (a < 0 || b < 0 || a >= n || b >= n || a == b)
      return Error{r.where("edges") + ": edge [" + std::to_string(a) + ", " + std::to_string(b) + "] needs two different ids in 0.." + std::to_string(n - 1)};
    mesh.edges.push_back({static_cast<std::uint32_t>(std::min(a, b)), static_cast<std::uint32_t>(std::max(a, b))});
  }
  std::sort(mesh.edges.begin(), mesh.edges.end());
  if (std::adjacent_find(mesh.edges.begin(), mesh.edges.end()) != mesh.edges.end())
    return Error{r.where("edges") + ": an edge is listed twice"};
  std::vector<char> used(mesh.positions.size(), 0);
  for (const Edge& e : mesh.edges) {
    used[e.a] = used[e.b] = 1;
    if (norm(mesh.positions[e.b] - mesh.positions[e.a]) == 0)
      return Error{r.where("edges") + ": edge " + std::to_string(e.a) + "-" + std::to_string(e.b) + " has zero length"};
  }
  for (std::size_t i = 0; i < used.size(); ++i)
    if (!used[i]) return Error{r.where("points") + ": vertex " + std::to_string(i) + " is used by no edge"};
  (void)origin;
  return mesh;
}

Result<Mesh> buildObject(const TableReader& r, const std::string& origin) {
  if (auto s = r.allowOnly({"lattice", "spacing", "mesh", "scale", "points", "edges"}); !s) return s.error();
  if (r.has("lattice") + r.has("mesh") + r.has("points") != 1)
    return Error{r.whereTable() + ": give exactly one of 'lattice', 'mesh' or 'points' (with 'edges')"};
  if (r.has("edges") && !r.has("points")) return Error{r.where("edges") + ": only with 'points'"};
  if (r.has("points")) {
    if (r.has("spacing") || r.has("scale")) return Error{r.whereTable() + ": 'spacing' and 'scale' do not apply to 'points'"};
    return buildTruss(r, origin);
  }
  if (r.has("lattice")) {
    if (r.has("scale")) return Error{r.where("scale") + ": only for 'mesh' (use 'spacing' for a lattice)"};
    auto counts = r.integers("lattice");
    if (!counts) return counts.error();
    std::vector<int> c;
    for (std::int64_t n : *counts) {
      if (n < 2 || n > 100000) return Error{r.where("lattice") + ": vertex counts must be between 2 and 100000, got " + std::to_string(n)};
      c.push_back(static_cast<int>(n));
    }
    double spacing = 1.0;
    if (r.has("spacing")) {
      auto s = r.positive("spacing");
      if (!s) return s.error();
      spacing = *s;
    }
    auto mesh = makeLattice(c, spacing);
    if (!mesh) return Error{r.where("lattice") + ": " + mesh.error().message};
    return mesh;
  }
  if (r.has("spacing")) return Error{r.where("spacing") + ": only for 'lattice' (use 'scale' for a mesh)"};
  auto file = r.string("mesh");
  if (!file) return file.error();
  std::filesystem::path p(*file);
  if (p.is_relative() && origin.front() != '<') p = std::filesystem::path(origin).parent_path() / p;
  auto mesh = readGmsh(p.string());
  if (!mesh) return Error{r.where("mesh") + ": " + mesh.error().message};
  if (r.has("scale")) {
    auto s = r.positive("scale");
    if (!s) return s.error();
    for (Vec3& q : mesh->positions) q = q * *s;
  }
  return mesh;
}

Status readMaterial(const TableReader& r, Material& m, double& mass) {
  if (auto s = r.allowOnly({"k1", "c1", "c2", "mass"}); !s) return s;
  auto k1 = r.nonNegative("k1");
  if (!k1) return k1.error();
  auto c1 = r.nonNegative("c1");
  if (!c1) return c1.error();
  auto c2 = r.positive("c2");
  if (!c2) return c2.error();
  auto ms = r.positive("mass");
  if (!ms) return ms.error();
  m = {*k1, *c1, *c2};
  mass = *ms;
  return okStatus();
}

// [[region]]: per-edge material (and per-vertex mass) overrides, in file order.
Status applyRegion(const TableReader& r, Model& model) {
  if (auto s = r.allowOnly({"box", "nodes", "edges", "direction", "max_angle", "k1", "c1", "c2", "mass"}); !s) return s;
  const Mesh& mesh = model.mesh;
  std::vector<char> vsel(mesh.vertexCount(), 1);
  bool byVertices = false;
  if (r.has("box") || r.has("nodes")) {
    auto ids = selectVertices(r, mesh);
    if (!ids) return ids.error();
    std::fill(vsel.begin(), vsel.end(), 0);
    for (auto id : *ids) vsel[id] = 1;
    byVertices = true;
  }
  std::vector<char> esel(mesh.edgeCount(), 0);
  for (std::size_t k = 0; k < mesh.edgeCount(); ++k) esel[k] = vsel[mesh.edges[k].a] && vsel[mesh.edges[k].b];
  if (r.has("edges")) {
    const toml::array* a = r.node("edges")->as_array();
    if (!a) return Error{r.where("edges") + ": expected [[a, b], ...]"};
    std::vector<char> listed(mesh.edgeCount(), 0);
    for (const toml::node& item : *a) {
      const toml::array* pair = item.as_array();
      if (!pair || pair->size() != 2 || !(*pair)[0].is_integer() || !(*pair)[1].is_integer())
        return Error{r.where("edges") + ": expected [[a, b], ...]"};
      std::int64_t p = *(*pair)[0].value<std::int64_t>(), q = *(*pair)[1].value<std::int64_t>();
      if (p > q) std::swap(p, q);
      const Edge want{static_cast<std::uint32_t>(p), static_cast<std::uint32_t>(q)};
      const auto it = std::lower_bound(mesh.edges.begin(), mesh.edges.end(), want);
      if (p < 0 || it == mesh.edges.end() || *it != want)
        return Error{r.where("edges") + ": edge " + std::to_string(p) + "-" + std::to_string(q) + " does not exist"};
      listed[static_cast<std::size_t>(it - mesh.edges.begin())] = 1;
    }
    for (std::size_t k = 0; k < esel.size(); ++k) esel[k] = esel[k] && listed[k];
  }
  if (r.has("direction")) {
    auto dir = r.vec3("direction");
    if (!dir) return dir.error();
    if (norm(*dir) == 0) return Error{r.where("direction") + ": must not be zero"};
    auto angle = r.number("max_angle", 10.0);
    if (!angle) return angle.error();
    if (*angle < 0 || *angle > 90) return Error{r.where("max_angle") + ": must be between 0 and 90 degrees"};
    const double cosMax = std::cos(*angle * kPi / 180.0);
    const Vec3 u = *dir * (1.0 / norm(*dir));
    for (std::size_t k = 0; k < mesh.edgeCount(); ++k) {
      const Vec3 d = mesh.positions[mesh.edges[k].b] - mesh.positions[mesh.edges[k].a];
      esel[k] = esel[k] && std::abs(dot(d, u)) >= cosMax * norm(d);
    }
  } else if (r.has("max_angle")) {
    return Error{r.where("max_angle") + ": needs 'direction'"};
  }
  if (!byVertices && !r.has("edges") && !r.has("direction"))
    return Error{r.whereTable() + ": select with 'box', 'nodes', 'edges' or 'direction'"};
  if (!r.has("k1") && !r.has("c1") && !r.has("c2") && !r.has("mass"))
    return Error{r.whereTable() + ": sets nothing (give k1, c1, c2 or mass)"};
  std::size_t count = 0;
  for (std::size_t k = 0; k < esel.size(); ++k) {
    if (!esel[k]) continue;
    ++count;
    Material& m = model.material[k];
    if (r.has("k1")) { auto v = r.nonNegative("k1"); if (!v) return v.error(); m.k1 = *v; }
    if (r.has("c1")) { auto v = r.nonNegative("c1"); if (!v) return v.error(); m.c1 = *v; }
    if (r.has("c2")) { auto v = r.positive("c2"); if (!v) return v.error(); m.c2 = *v; }
  }
  if (r.has("mass")) {
    if (!byVertices) return Error{r.where("mass") + ": needs a vertex selection ('box' or 'nodes')"};
    auto v = r.positive("mass");
    if (!v) return v.error();
    for (std::size_t i = 0; i < vsel.size(); ++i)
      if (vsel[i]) model.mass[i] = *v;
  } else if (count == 0) {
    return Error{r.whereTable() + ": selects no edge"};
  }
  return okStatus();
}

Status readTime(const TableReader& r, Scenario& s) {
  if (auto st = r.allowOnly({"step", "steps", "duration", "integrator"}); !st) return st;
  auto h = r.positive("step");
  if (!h) return h.error();
  s.model.step = *h;
  if (r.has("steps") == r.has("duration")) return Error{r.whereTable() + ": give exactly one of 'steps' or 'duration'"};
  if (r.has("steps")) {
    auto n = r.integer("steps");
    if (!n) return n.error();
    if (*n < 0) return Error{r.where("steps") + ": must be >= 0"};
    s.steps = *n;
  } else {
    auto d = r.nonNegative("duration");
    if (!d) return d.error();
    s.steps = std::llround(*d / *h);
  }
  if (r.has("integrator")) {
    auto name = r.string("integrator");
    if (!name) return name.error();
    if (*name == "euler") s.model.integrator = Integrator::Euler;
    else if (*name == "symplectic") s.model.integrator = Integrator::Symplectic;
    else return Error{r.where("integrator") + ": must be \"euler\" or \"symplectic\", got \"" + *name + "\""};
  }
  return okStatus();
}

Status readLoad(const TableReader& r, Model& model) {
  if (auto s = r.allowOnly({"nodes", "box", "force", "total_force", "start", "end"}); !s) return s;
  auto ids = selectVertices(r, model.mesh);
  if (!ids) return ids.error();
  if (r.has("force") == r.has("total_force")) return Error{r.whereTable() + ": give exactly one of 'force' or 'total_force'"};
  Load load;
  load.nodes = *ids;
  auto f = r.vec3(r.has("force") ? "force" : "total_force");
  if (!f) return f.error();
  load.force = r.has("force") ? *f : *f * (1.0 / static_cast<double>(ids->size()));
  auto start = r.number("start", 0.0);
  if (!start) return start.error();
  auto end = r.number("end", std::numeric_limits<double>::infinity());
  if (!end) return end.error();
  if (!(*end > *start)) return Error{r.where("end") + ": must be greater than start"};
  load.start = *start;
  load.end = *end;
  model.loads.push_back(std::move(load));
  return okStatus();
}

/// [[tool]] path = [[t, x, y, z], ...] (z may be left out in 2D).
Result<ToolPath> readToolPath(const TableReader& r) {
  const toml::array* a = r.node("path") ? r.node("path")->as_array() : nullptr;
  const auto bad = Error{r.where("path") + ": expected [[t, x, y, z], ...] with finite numbers"};
  if (!a || a->empty()) return bad;
  ToolPath path;
  for (const toml::node& item : *a) {
    const toml::array* key = item.as_array();
    if (!key || key->size() < 3 || key->size() > 4) return bad;
    double v[4] = {0, 0, 0, 0};
    for (std::size_t i = 0; i < key->size(); ++i) {
      if (!(*key)[i].is_number()) return bad;
      v[i] = *(*key)[i].value<double>();
      if (!std::isfinite(v[i])) return bad;
    }
    if (!path.time.empty() && !(v[0] > path.time.back())) return Error{r.where("path") + ": times must increase"};
    path.time.push_back(v[0]);
    path.point.push_back({v[1], v[2], v[3]});
  }
  return path;
}

/// The vertex whose rest position is nearest p.
std::uint32_t nearestVertex(const Mesh& mesh, const Vec3& p) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < mesh.vertexCount(); ++i)
    if (dot(mesh.positions[i] - p, mesh.positions[i] - p) < dot(mesh.positions[best] - p, mesh.positions[best] - p)) best = i;
  return static_cast<std::uint32_t>(best);
}

Status readToolTarget(const TableReader& r, Tool& tool) {
  if (r.has("position") == r.has("path")) return Error{r.whereTable() + ": give exactly one of 'position' or 'path'"};
  if (r.has("position")) {
    auto p = r.vec3("position");
    if (!p) return p.error();
    tool.position = *p;
    return okStatus();
  }
  auto path = readToolPath(r);
  if (!path) return path.error();
  tool.path = std::move(*path);
  tool.position = tool.path.point.front();
  return okStatus();
}

/// [[tool]]: a scripted pull or press (docs/scenarios.md, docs/tools.md).
Status readTool(const TableReader& r, Scenario& s) {
  if (auto a = r.allowOnly({"kind", "vertex", "grab", "position", "path", "radius", "stiffness", "stiffness_multiple",
                            "damping", "start", "end"});
      !a)
    return a;
  const Model& model = s.model;
  auto kind = r.string("kind");
  if (!kind) return kind.error();
  Tool tool;
  if (*kind == "pull") tool.kind = ToolKind::Pull;
  else if (*kind == "press") tool.kind = ToolKind::Press;
  else return Error{r.where("kind") + ": must be \"pull\" or \"press\", got \"" + *kind + "\""};
  const bool pull = tool.kind == ToolKind::Pull;
  if (auto t = readToolTarget(r, tool); !t) return t;
  for (const char* key : {"vertex", "grab", "stiffness_multiple"})
    if (!pull && r.has(key)) return Error{r.where(key) + ": only a pull tool has it"};
  if (pull) {
    if (r.has("vertex") == r.has("grab")) return Error{r.whereTable() + ": a pull needs exactly one of 'vertex' or 'grab'"};
    if (r.has("vertex")) {
      auto v = r.integer("vertex");
      if (!v) return v.error();
      if (*v < 0 || static_cast<std::size_t>(*v) >= model.vertexCount())
        return Error{r.where("vertex") + ": vertex " + std::to_string(*v) + " does not exist"};
      tool.vertex = static_cast<std::uint32_t>(*v);
    } else {
      auto g = r.vec3("grab");
      if (!g) return g.error();
      tool.vertex = nearestVertex(model.mesh, *g);
    }
  } else {
    auto radius = r.positive("radius");
    if (!radius) return radius.error();
    tool.radius = *radius;
  }
  if (r.has("stiffness") == r.has("stiffness_multiple"))
    return Error{r.whereTable() + (pull ? ": give exactly one of 'stiffness' or 'stiffness_multiple'" : ": missing required key 'stiffness'")};
  if (r.has("stiffness")) {
    auto k = r.nonNegative("stiffness");
    if (!k) return k.error();
    tool.stiffness = *k;
  } else {
    auto m = r.positive("stiffness_multiple");
    if (!m) return m.error();
    tool.stiffness = pullStiffness(model, tool.vertex, *m);
  }
  const double critical = pull ? criticalDamping(model, tool.vertex, tool.stiffness) : 0.0;
  auto damping = r.has("damping") ? r.nonNegative("damping") : Result<double>(critical);
  if (!damping) return damping.error();
  tool.damping = *damping;
  auto start = r.number("start", 0.0);
  if (!start) return start.error();
  auto end = r.number("end", std::numeric_limits<double>::infinity());
  if (!end) return end.error();
  if (!(*end > *start)) return Error{r.where("end") + ": must be greater than start"};
  tool.start = *start;
  tool.end = *end;
  if (auto c = ToolSet(model).check(tool); !c) return Error{r.whereTable() + ": " + c.error().message};
  s.tools.push_back(std::move(tool));
  return okStatus();
}

Status readOutput(const TableReader& r, Scenario& s) {
  if (auto st = r.allowOnly({"every", "interval", "vtu", "metrics"}); !st) return st;
  if (r.has("every") && r.has("interval")) return Error{r.whereTable() + ": give at most one of 'every' or 'interval'"};
  if (r.has("every")) {
    auto n = r.integer("every");
    if (!n) return n.error();
    if (*n < 1) return Error{r.where("every") + ": must be >= 1"};
    s.output.every = *n;
  }
  if (r.has("interval")) {
    auto t = r.positive("interval");
    if (!t) return t.error();
    s.output.every = std::max<std::int64_t>(1, std::llround(*t / s.model.step));
  }
  auto vtu = r.boolean("vtu", true);
  if (!vtu) return vtu.error();
  auto metrics = r.boolean("metrics", true);
  if (!metrics) return metrics.error();
  s.output.vtu = *vtu;
  s.output.metrics = *metrics;
  return okStatus();
}

Result<Scenario> parseTable(const toml::table& root, const std::string& origin) {
  Scenario s;
  s.origin = origin;
  s.name = origin.front() == '<' ? "default" : std::filesystem::path(origin).stem().string();
  for (auto&& [key, node] : root) {
    static const std::set<std::string_view> known = {"scenario", "object", "material", "region", "time",
                                                     "load", "fix", "tool", "output", "fixed", "fast", "rtl", "hw"};
    if (!known.count(key.str()))
      return Error{origin + ":" + std::to_string(key.source().begin.line) + ": unknown key '" + std::string(key.str()) + "'"};
  }
  Status st = okStatus();
  if (const toml::table* t = subTable(root, "scenario", origin, st)) {
    TableReader r(*t, "scenario", origin);
    if (auto a = r.allowOnly({"name", "description"}); !a) return a.error();
    if (r.has("name")) { auto n = r.string("name"); if (!n) return n.error(); s.name = *n; }
    if (r.has("description")) { auto d = r.string("description"); if (!d) return d.error(); }
  }
  const toml::table* object = subTable(root, "object", origin, st);
  const toml::table* material = subTable(root, "material", origin, st);
  const toml::table* time = subTable(root, "time", origin, st);
  const toml::table* output = subTable(root, "output", origin, st);
  if (!st) return st.error();
  for (const char* required : {"object", "material", "time"})
    if (!root.contains(required)) return Error{origin + ": missing required table [" + std::string(required) + "]"};

  auto mesh = buildObject(TableReader(*object, "object", origin), origin);
  if (!mesh) return mesh.error();
  Material mat;
  double mass = 0;
  if (auto m = readMaterial(TableReader(*material, "material", origin), mat, mass); !m) return m.error();
  s.model = makeModel(std::move(*mesh), mat, mass);
  if (auto t = readTime(TableReader(*time, "time", origin), s); !t) return t.error();
  if (auto r = forEachTable(root, "region", origin, [&](const TableReader& rr) { return applyRegion(rr, s.model); }); !r)
    return r.error();
  if (auto l = forEachTable(root, "load", origin, [&](const TableReader& rr) { return readLoad(rr, s.model); }); !l)
    return l.error();
  auto fix = forEachTable(root, "fix", origin, [&](const TableReader& rr) -> Status {
    if (auto a = rr.allowOnly({"nodes", "box"}); !a) return a;
    auto ids = selectVertices(rr, s.model.mesh);
    if (!ids) return ids.error();
    for (auto id : *ids) s.model.fixed[id] = 1;
    return okStatus();
  });
  if (!fix) return fix.error();
  if (output) {
    if (auto o = readOutput(TableReader(*output, "output", origin), s); !o) return o.error();
  }
  for (const char* name : kToolSections) {
    const toml::node* n = root.get(name);
    if (!n) continue;
    if (!n->is_table()) return Error{origin + ":" + std::to_string(n->source().begin.line) + ": '" + name + "' must be a table"};
    ConfigSection section(name, origin);
    if (auto f = detail::flattenInto(*n->as_table(), "", section); !f) return f.error();
    s.sections[name] = std::move(section);
  }
  if (auto v = validateModel(s.model, origin); !v) return v.error();
  if (auto t = forEachTable(root, "tool", origin, [&](const TableReader& rr) { return readTool(rr, s); }); !t)
    return t.error();
  return s;
}

}  // namespace

ConfigSection& Scenario::section(const std::string& sectionName) {
  auto it = sections.find(sectionName);
  if (it == sections.end()) it = sections.emplace(sectionName, ConfigSection(sectionName, origin)).first;
  return it->second;
}

Status validateModel(const Model& model, const std::string& origin) {
  for (std::size_t i = 0; i < model.mass.size(); ++i)
    if (!(model.mass[i] > 0) || !std::isfinite(model.mass[i]))
      return Error{origin + ": vertex " + std::to_string(i) + ": mass must be a finite number > 0"};
  for (std::size_t k = 0; k < model.material.size(); ++k) {
    const Material& m = model.material[k];
    if (!(m.k1 >= 0) || !(m.c1 >= 0) || !(m.c2 > 0) || !std::isfinite(m.k1 + m.c1 + m.c2))
      return Error{origin + ": edge " + std::to_string(k) + ": need finite k1 >= 0, c1 >= 0, c2 > 0"};
    if (!(model.restLength[k] > 0)) return Error{origin + ": edge " + std::to_string(k) + " has zero rest length"};
  }
  if (!(model.step > 0) || !std::isfinite(model.step)) return Error{origin + ": time step must be finite and > 0"};
  for (const Load& l : model.loads)
    for (auto id : l.nodes)
      if (id >= model.vertexCount()) return Error{origin + ": load names vertex " + std::to_string(id) + ", which does not exist"};
  return okStatus();
}

Result<Scenario> parseScenario(const std::string& text, const std::string& origin) {
  toml::table root;
  try {
    root = toml::parse(text, std::string_view{origin});
  } catch (const toml::parse_error& e) {
    return Error{origin + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description())};
  }
  return parseTable(root, origin);
}

Result<Scenario> loadScenario(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open scenario file (" + std::string(std::strerror(errno)) + ")"};
  std::ostringstream text;
  text << in.rdbuf();
  return parseScenario(text.str(), path);
}

const char* defaultScenarioText() {
  return R"(# The paper's 3D cube (Fig. 9): 9x9x9 masses, spacing 1 m, base fixed,
# two corner forces on the top face from t = 0 to 30 s.
[scenario]
name = "cube9"
description = "Tomokuni & Hirai Fig. 9: 9x9x9 lattice, corner forces F0 and F1 for 30 s"

[object]
lattice = [9, 9, 9]
spacing = 1.0

[material]
k1 = 250.0
c1 = 20.0
c2 = 100.0
mass = 1.0

[time]
step = 0.001
duration = 30.0
integrator = "euler"

[[load]]
nodes = [728]              # corner (8, 8, 8) of the top face
force = [6.0, 30.0, 6.0]
start = 0.0
end = 30.0

[[load]]
nodes = [648]              # corner (0, 0, 8) of the top face
force = [-30.0, -15.0, -30.0]
start = 0.0
end = 30.0

[[fix]]
box = [[-0.1, -0.1, -0.1], [8.1, 8.1, 0.1]]   # the base z = 0

[output]
interval = 0.5             # s between frames
)";
}

Scenario defaultScenario() {
  auto s = parseScenario(defaultScenarioText(), "<built-in default>");
  return std::move(s).value();
}

}  // namespace rheo
