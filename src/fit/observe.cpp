// `--observe` of a scenario fit (observe.hpp).
#include "fit/observe.hpp"

#include <cstdlib>
#include <sstream>

#include "rheo/mesh.hpp"
#include "rheo/reference_engine.hpp"

namespace rheo::fit {
namespace {

constexpr const char* kSets = "load[i], tool[i], box=x0,y0,z0,x1,y1,z1, nodes=i,j,... or all";

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, sep)) out.push_back(item);
  if (!text.empty() && text.back() == sep) out.emplace_back();
  return out;
}

bool parseNumber(const std::string& s, double& out) {
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return !s.empty() && *end == '\0';
}

// The index i of "name[i]", or -1 when `set` is not spelled so.
long indexOf(const std::string& set, const std::string& name) {
  if (set.rfind(name + "[", 0) != 0 || set.back() != ']') return -1;
  const std::string digits = set.substr(name.size() + 1, set.size() - name.size() - 2);
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) return -1;
  return std::strtol(digits.c_str(), nullptr, 10);
}

Result<std::vector<std::uint32_t>> nodeSet(const std::string& set, const Scenario& s, const std::string& where) {
  const Model& m = s.model;
  std::vector<std::uint32_t> out;
  if (const long i = indexOf(set, "load"); i >= 0) {
    if (static_cast<std::size_t>(i) >= m.loads.size())
      return Error{where + ": " + s.origin + " has " + std::to_string(m.loads.size()) + " [[load]] tables"};
    return m.loads[static_cast<std::size_t>(i)].nodes;
  }
  if (const long i = indexOf(set, "tool"); i >= 0) {
    if (static_cast<std::size_t>(i) >= s.tools.size())
      return Error{where + ": " + s.origin + " has " + std::to_string(s.tools.size()) + " [[tool]] tables"};
    const Tool& t = s.tools[static_cast<std::size_t>(i)];
    if (t.kind != ToolKind::Pull) return Error{where + ": tool[" + std::to_string(i) + "] is not a pull, only a pull has a vertex"};
    return std::vector<std::uint32_t>{t.vertex};
  }
  if (set == "all") {
    for (std::uint32_t v = 0; v < m.vertexCount(); ++v) out.push_back(v);
    return out;
  }
  if (set.rfind("box=", 0) == 0) {
    const std::vector<std::string> c = split(set.substr(4), ',');
    const std::size_t d = static_cast<std::size_t>(m.mesh.dimension);
    double v[6] = {};
    bool ok = c.size() == 2 * d;
    for (std::size_t j = 0; ok && j < c.size(); ++j) ok = parseNumber(c[j], v[j]);
    if (!ok) return Error{where + ": box= takes " + std::to_string(2 * d) + " numbers (lower corner, then upper)"};
    for (std::uint32_t i = 0; i < m.vertexCount(); ++i) {
      bool inside = true;
      for (std::size_t a = 0; a < d; ++a) inside = inside && m.mesh.positions[i][a] >= v[a] && m.mesh.positions[i][a] <= v[d + a];
      if (inside) out.push_back(i);
    }
  } else if (set.rfind("nodes=", 0) == 0) {
    for (const std::string& id : split(set.substr(6), ',')) {
      double x = 0;
      if (!parseNumber(id, x) || x != static_cast<double>(static_cast<long>(x)) || x < 0 || x >= static_cast<double>(m.vertexCount()))
        return Error{where + ": '" + id + "' is not a vertex id (0.." + std::to_string(m.vertexCount() - 1) + ")"};
      out.push_back(static_cast<std::uint32_t>(x));
    }
  } else {
    return Error{where + ": unknown node set '" + set + "' (" + kSets + ")"};
  }
  if (out.empty()) return Error{where + ": '" + set + "' selects no vertex"};
  return out;
}

Result<std::size_t> axisOf(const std::string& name, const Model& m, const std::string& where) {
  const std::string axes = m.mesh.dimension == 3 ? "xyz" : "xy";
  if (name.size() != 1 || axes.find(name[0]) == std::string::npos)
    return Error{where + ": unknown axis '" + name + "' (" + (m.mesh.dimension == 3 ? "x, y or z" : "x or y: the object is 2D") + ")"};
  return axes.find(name[0]);
}

}  // namespace

Result<Observable> parseObservable(const std::string& text, const Scenario& s) {
  const std::string where = "--observe " + text;
  const std::vector<std::string> part = split(text, ':');
  Observable o;
  o.text = text;
  if (part.size() == 2 && part[0] == "reaction") {
    o.reaction = true;
    bool anyFixed = false;
    for (std::uint8_t f : s.model.fixed) anyFixed = anyFixed || f != 0;
    if (!anyFixed) return Error{where + ": " + s.origin + " fixes no vertex ([[fix]])"};
  } else if (part.size() == 3 && part[0] == "displacement") {
    auto nodes = nodeSet(part[1], s, where);
    if (!nodes) return nodes.error();
    o.nodes = std::move(*nodes);
  } else {
    return Error{where + ": expected displacement:SET:AXIS or reaction:AXIS"};
  }
  auto axis = axisOf(part.back(), s.model, where);
  if (!axis) return axis.error();
  o.axis = *axis;
  return o;
}

double observe(const Observable& o, const Model& model, const State& state) {
  if (!o.reaction) {
    double sum = 0;
    for (std::uint32_t i : o.nodes) sum += state.x[i][o.axis] - model.mesh.positions[i][o.axis];
    return sum / static_cast<double>(o.nodes.size());
  }
  std::vector<Vec3> force(model.vertexCount());
  std::vector<double> scratch(model.family == Family::ThreeElement ? model.edgeCount() : state.q.size());
  if (model.family == Family::ThreeElement) referenceEdgePass(model, state, force, scratch);
  else referenceFamilyEdgePass(model, state, force, scratch);
  accumulateLoads(model, model.timeAt(state.stepIndex), force);
  double r = 0;
  for (std::size_t i = 0; i < model.vertexCount(); ++i)
    if (model.fixed[i]) r -= force[i][o.axis];
  return r;
}

}  // namespace rheo::fit
