// The stability limit of one element with a mass, for every family
// (rheo/stability.hpp, docs/materials.md). The step map of the state
// z = (u, w, q) is linear (the five-element's within a branch), so its matrix
// is built column by column from the family's own law; the step is stable
// while the spectral radius is at most 1.
#include <algorithm>
#include <cmath>
#include <vector>

#include "rheo/element_law.hpp"
#include "rheo/stability.hpp"

namespace rheo {
namespace {

using Matrix = std::vector<std::vector<double>>;

// One step of z = (u, w, q...) for an element with inverse mass g.
std::vector<double> stepOnce(Family f, const ElementParams& p, double g, Integrator integrator, double h,
                             const std::vector<double>& z) {
  std::vector<double> out(z.size());
  const double sigma = elementStep(f, p.data(), z.data() + 2, z[0], z[1], h, out.data() + 2);
  const double a = -g * sigma;
  out[1] = z[1] + h * a;
  out[0] = z[0] + h * (integrator == Integrator::Euler ? z[1] : out[1]);
  return out;
}

// log of the spectral radius of m: log(||m^(2^40)||) / 2^40 by scaled squaring.
double logSpectralRadius(Matrix m) {
  const std::size_t n = m.size();
  double logScale = 0.0;
  constexpr int kSquarings = 40;
  for (int s = 0; s < kSquarings; ++s) {
    Matrix sq(n, std::vector<double>(n, 0.0));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < n; ++k)
        for (std::size_t j = 0; j < n; ++j) sq[i][j] += m[i][k] * m[k][j];
    double big = 0.0;
    for (const auto& row : sq)
      for (double v : row) big = std::max(big, std::abs(v));
    if (!(big > 0) || !std::isfinite(big)) return big > 0 ? INFINITY : -INFINITY;
    for (auto& row : sq)
      for (double& v : row) v /= big;
    logScale = 2.0 * logScale + std::log(big);
    m = std::move(sq);
  }
  return logScale / std::ldexp(1.0, kSquarings);
}

bool stableAt(Family f, const ElementParams& p, double g, Integrator integrator, double h) {
  const std::size_t n = 2 + static_cast<std::size_t>(familyInfo(f).internal);
  Matrix m(n, std::vector<double>(n));
  for (std::size_t j = 0; j < n; ++j) {
    std::vector<double> e(n, 0.0);
    e[j] = 1.0;
    const std::vector<double> col = stepOnce(f, p, g, integrator, h, e);
    for (std::size_t i = 0; i < n; ++i) m[i][j] = col[i];
  }
  return logSpectralRadius(std::move(m)) <= 1e-9;
}

double branchMaxStep(Family f, const ElementParams& p, double g, Integrator integrator) {
  constexpr double kCap = 1e6;
  double lo = 1.0;
  if (stableAt(f, p, g, integrator, lo)) {
    while (lo < kCap && stableAt(f, p, g, integrator, 2 * lo)) lo *= 2;
    if (lo >= kCap) return kCap;
  } else {
    while (lo > 1e-15 && !stableAt(f, p, g, integrator, lo)) lo *= 0.5;
  }
  double hi = 2 * lo;
  for (int it = 0; it < 50; ++it) {
    const double mid = std::sqrt(lo * hi);
    (stableAt(f, p, g, integrator, mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

double elementModeMaxStep(Family f, const ElementParams& p, double g, Integrator integrator) {
  const double loading = branchMaxStep(f, p, g, integrator);
  if (f != Family::FiveElement) return loading;
  ElementParams unloading = p;  // the loading law with the unloading viscosities
  unloading[2] = p[5];
  unloading[4] = p[6];
  return std::min(loading, branchMaxStep(f, unloading, g, integrator));
}

}  // namespace rheo
