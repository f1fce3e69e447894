// One massless element under a prescribed elongation or tension
// (rheo/element_response.hpp).
#include "rheo/element_response.hpp"

#include <array>
#include <cmath>

#include "rheo/element_law.hpp"

namespace rheo {
namespace {

using Internal = std::array<double, kMaxElementInternal>;

struct Sample {
  double u = 0, sigma = 0;
};

// Tension at n+1 and the internal variables of n+1 when step n runs at rate w.
double tensionAfter(Family f, const ElementParams& p, const Internal& q, double u, double w, double h, Internal& next) {
  elementStep(f, p.data(), q.data(), u, w, h, next.data());
  Internal unused{};
  return elementStep(f, p.data(), next.data(), u + h * w, w, 0.0, unused.data());
}

}  // namespace

ElementResponse driveElement(Family f, const ElementParams& p, const ElementDriveFn& drive,
                             std::span<const double> times, double h) {
  ElementResponse out;
  if (times.empty()) return out;
  Internal q{}, next{};
  double u = 0.0, w = 0.0;
  ElementDrive now = drive(0.0, 0.0);
  double lastSigma = 0.0;
  if (!now.force) u = now.value;
  Sample prev{u, 0.0};
  std::size_t j = 0;
  for (std::int64_t n = 0; j < times.size(); ++n) {
    const double t = static_cast<double>(n) * h;
    const ElementDrive then = drive(t + h, lastSigma);
    if (then.force) {  // the rate that reaches sigma(t + h); affine in w within a branch
      const double wa = w, wb = w == 0.0 ? 1e-9 : 1.5 * w;
      const double sa = tensionAfter(f, p, q, u, wa, h, next), sb = tensionAfter(f, p, q, u, wb, h, next);
      w = sb != sa ? wa + (then.value - sa) * (wb - wa) / (sb - sa) : 0.0;
    } else {
      w = (then.value - u) / h;
    }
    const double sigma = elementStep(f, p.data(), q.data(), u, w, h, next.data());
    const Sample cur{u, now.force ? now.value : sigma};
    lastSigma = cur.sigma;
    if (n == 0) prev = cur;
    while (j < times.size() && times[j] <= t) {  // samples in (t - h, t]
      const double a = n == 0 ? 1.0 : (times[j] - (t - h)) / h;
      out.u.push_back(prev.u + a * (cur.u - prev.u));
      out.sigma.push_back(prev.sigma + a * (cur.sigma - prev.sigma));
      ++j;
    }
    prev = cur;
    q = next;
    u += h * w;
    now = then;
  }
  return out;
}

}  // namespace rheo
