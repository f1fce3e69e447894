// Tool paths and the grab helpers (rheo/tools.hpp).
#include <algorithm>
#include <cmath>

#include "rheo/tools.hpp"

namespace rheo {
namespace {

/// Index i of the segment [t_i, t_{i+1}) holding t; the path has >= 2 keys.
std::size_t segmentOf(const ToolPath& p, double t) {
  const auto it = std::upper_bound(p.time.begin(), p.time.end(), t);
  const auto i = static_cast<std::size_t>(it - p.time.begin());
  return std::clamp<std::size_t>(i, 1, p.time.size() - 1) - 1;
}

}  // namespace

Vec3 ToolPath::at(double t) const {
  if (time.empty()) return {};
  if (t <= time.front()) return point.front();
  if (t >= time.back()) return point.back();
  const std::size_t i = segmentOf(*this, t);
  const double w = (t - time[i]) / (time[i + 1] - time[i]);
  return point[i] + (point[i + 1] - point[i]) * w;
}

Vec3 ToolPath::velocityAt(double t) const {
  if (time.size() < 2 || t < time.front() || t >= time.back()) return {};
  const std::size_t i = segmentOf(*this, t);
  return (point[i + 1] - point[i]) * (1.0 / (time[i + 1] - time[i]));
}

double pullStiffness(const Model& model, std::uint32_t vertex, double multiple) {
  double k = 0;
  for (std::size_t e = 0; e < model.edgeCount(); ++e) {
    const Edge& edge = model.mesh.edges[e];
    if (edge.a == vertex || edge.b == vertex) k += model.material[e].k1;
  }
  return multiple * k;
}

double criticalDamping(const Model& model, std::uint32_t vertex, double stiffness) {
  return 2.0 * std::sqrt(stiffness * model.mass[vertex]);
}

}  // namespace rheo
