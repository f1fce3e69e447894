// The float32 error bound of the fast engine (docs/fast-engine.md "Error
// bound"). u = 2^-24 is the unit roundoff of float32 round-to-nearest.
//
// Per step, with the run's scales X, V, A, Lambda, D, S, d, m_min:
//   position  x' = fl(x + fl(h v)):          local error <= u (X + 2 h V)
//   velocity  v' = fl(v + fl(fl(h/m) F^)):   local error <= u (V + h (c_e + d + 3) A)
//             (each edge term f e carries <= c_e u of its size, c_e = 16 rounded
//              operations on its longest chain, + 8 for the approximate
//              reciprocal square root of [fast] sqrt = "approx"; the vertex sum of d terms and a
//              load adds (d + 1) u of the sum of sizes; h/m and the product 2 u)
//   Voigt     l' = fl(l + fl(h dl/dt)):      local error <= u (Lambda + 2 h D)
// An error of l_v decays by (1 - h / tau) per step (eq. (4) with fixed dl/dt),
// so it stays below dL = u (Lambda + 2 h D) min(N, tau / h); it feeds the
// force with S per metre at each of d edges. Assuming the rest of the error
// dynamics non-expansive (no damping credited to velocity errors, no
// restoring force to position errors), the errors add up:
//   dv_n <= n [u (V + h (c_e + d + 3) A) + h d S dL / m_min]
//   dx_N <= u X + N u (X + 2 h V) + h sum_{n<N} dv_n
#include <algorithm>
#include <cmath>

#include "rheo/fast_engine.hpp"
#include "rheo/three_element.hpp"

namespace rheo {
namespace {
constexpr double kUnitRoundoff = 0x1p-24;
constexpr double kEdgeChainOps = 16.0 + 8.0;
}  // namespace

FastErrorScales fastErrorScales(const Model& model, const State& state) {
  FastErrorScales s;
  const std::size_t nv = model.vertexCount();
  std::vector<double> sizes(nv, 0.0);
  std::vector<int> degree(nv, 0);
  for (std::size_t k = 0; k < model.edgeCount(); ++k) {
    const Edge& edge = model.mesh.edges[k];
    const Vec3 d = state.x[edge.b] - state.x[edge.a];
    const Vec3 e = d * (1.0 / norm(d));
    const double dldt = dot(e, state.v[edge.b] - state.v[edge.a]);
    const EdgeCoefficients<double> c = edgeCoefficients(model.material[k]);
    const EdgeRates<double> r = threeElementRates(state.lv[k], model.restLength[k], dldt, c);
    sizes[edge.a] += std::abs(r.force);
    sizes[edge.b] += std::abs(r.force);
    ++degree[edge.a];
    ++degree[edge.b];
    s.voigtLength = std::max(s.voigtLength, std::abs(state.lv[k]));
    s.voigtRate = std::max(s.voigtRate, std::abs(r.dlv));
    s.voigtStiffness = std::max(s.voigtStiffness, std::abs(c.c2 * c.a));
    s.voigtTime = std::max(s.voigtTime, 1.0 / std::abs(c.a));
  }
  std::vector<Vec3> loads(nv);
  accumulateLoads(model, model.timeAt(state.stepIndex), loads);
  s.minMass = nv ? model.mass[0] : 0.0;
  for (std::size_t i = 0; i < nv; ++i) {
    for (std::size_t c = 0; c < 3; ++c) {
      s.position = std::max(s.position, std::abs(state.x[i][c]));
      s.velocity = std::max(s.velocity, std::abs(state.v[i][c]));
    }
    s.acceleration = std::max(s.acceleration, (sizes[i] + norm(loads[i])) / model.mass[i]);
    s.minMass = std::min(s.minMass, model.mass[i]);
    s.degree = std::max(s.degree, degree[i]);
  }
  return s;
}

FastErrorScales maxScales(const FastErrorScales& a, const FastErrorScales& b) {
  FastErrorScales m;
  m.position = std::max(a.position, b.position);
  m.velocity = std::max(a.velocity, b.velocity);
  m.acceleration = std::max(a.acceleration, b.acceleration);
  m.voigtLength = std::max(a.voigtLength, b.voigtLength);
  m.voigtRate = std::max(a.voigtRate, b.voigtRate);
  m.voigtStiffness = std::max(a.voigtStiffness, b.voigtStiffness);
  m.voigtTime = std::max(a.voigtTime, b.voigtTime);
  m.minMass = a.minMass == 0.0 ? b.minMass : (b.minMass == 0.0 ? a.minMass : std::min(a.minMass, b.minMass));
  m.degree = std::max(a.degree, b.degree);
  return m;
}

double fastPositionErrorBound(const Model& model, std::int64_t steps, const FastErrorScales& s) {
  const double u = kUnitRoundoff, h = model.step, n = static_cast<double>(steps), d = s.degree;
  const double dx = u * (s.position + 2.0 * h * s.velocity);
  const double dv = u * (s.velocity + h * (kEdgeChainOps + d + 3.0) * s.acceleration);
  const double dl = u * (s.voigtLength + 2.0 * h * s.voigtRate) * std::min(n, s.voigtTime / h);
  const double feed = s.minMass > 0.0 ? h * d * s.voigtStiffness * dl / s.minMass : 0.0;
  // sum_{n<N} n (dv + feed) <= (dv + feed) N^2 / 2.
  return u * s.position + n * dx + h * (dv + feed) * n * n / 2.0;
}

}  // namespace rheo
