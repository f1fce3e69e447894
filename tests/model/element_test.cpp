// Every element family as a single element against its closed-form creep
// compliance and relaxation modulus (docs/materials.md), through the shared
// law (rheo/element_law.hpp) driven by rheo::driveElement.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "rheo/element_response.hpp"
#include "rheo/stability.hpp"

namespace rheo {
namespace {

constexpr double kF = 2.0;   // N, creep force
constexpr double kX = 0.01;  // m, relaxation step

std::vector<double> sampleTimes(double end) {
  std::vector<double> t;
  for (int i = 1; i <= 40; ++i) t.push_back(end * i / 40.0);
  return t;
}

// Largest |got - want(t)| over the samples, relative to the largest |want|.
double relError(const std::vector<double>& t, const std::vector<double>& got, const std::function<double(double)>& want) {
  double err = 0, scale = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    err = std::max(err, std::abs(got[i] - want(t[i])));
    scale = std::max(scale, std::abs(want(t[i])));
  }
  return err / scale;
}

double creepError(Family f, const ElementParams& p, double end, const std::function<double(double)>& compliance) {
  const auto t = sampleTimes(end);
  const ElementResponse r = driveElement(f, p, [](double, double) { return ElementDrive{true, kF}; }, t, end * 1e-5);
  return relError(t, r.u, [&](double s) { return kF * compliance(s); });
}

double relaxationError(Family f, const ElementParams& p, double end, const std::function<double(double)>& modulus) {
  const auto t = sampleTimes(end);
  const ElementResponse r = driveElement(f, p, [](double s, double) { return ElementDrive{false, s > 0 ? kX : 0.0}; }, t, end * 1e-5);
  return relError(t, r.sigma, [&](double s) { return kX * modulus(s); });
}

constexpr double kTol = 2e-3;

TEST(Element, ThreeElement) {
  const double k1 = 250, c1 = 20, c2 = 100;
  const ElementParams p{k1, c1, c2};
  EXPECT_LT(creepError(Family::ThreeElement, p, 1.0,
                       [&](double t) { return (1 - std::exp(-k1 * t / c1)) / k1 + t / c2; }), kTol);
  EXPECT_LT(relaxationError(Family::ThreeElement, p, 1.0, [&](double t) {
              return k1 * c2 * c2 / ((c1 + c2) * (c1 + c2)) * std::exp(-k1 * t / (c1 + c2));
            }), kTol);
}

TEST(Element, ThreeElementResidualAfterUnloading) {
  const double k1 = 250, c1 = 20, c2 = 100, t1 = 0.5;
  const std::vector<double> t{t1, 5.0};
  const ElementResponse r = driveElement(Family::ThreeElement, {k1, c1, c2},
                                         [&](double s, double) { return ElementDrive{true, s <= t1 ? kF : 0.0}; }, t, 1e-5);
  EXPECT_NEAR(r.u[1], kF * t1 / c2, 1e-3 * kF * t1 / c2);
}

TEST(Element, Maxwell) {
  const double k = 300, c = 60;
  EXPECT_LT(creepError(Family::Maxwell, {k, c}, 1.0, [&](double t) { return 1 / k + t / c; }), kTol);
  EXPECT_LT(relaxationError(Family::Maxwell, {k, c}, 1.0, [&](double t) { return k * std::exp(-k * t / c); }), kTol);
}

TEST(Element, KelvinVoigt) {
  const double k = 300, c = 60;
  EXPECT_LT(creepError(Family::KelvinVoigt, {k, c}, 1.0, [&](double t) { return (1 - std::exp(-k * t / c)) / k; }), kTol);
  EXPECT_LT(relaxationError(Family::KelvinVoigt, {k, c}, 1.0, [&](double) { return k; }), kTol);
}

TEST(Element, StandardLinearSolid) {
  const double k0 = 100, k1 = 300, c1 = 30;
  const double tauC = c1 * (k0 + k1) / (k0 * k1);
  EXPECT_LT(creepError(Family::Sls, {k0, k1, c1}, 2.0, [&](double t) {
              return 1 / k0 - (1 / k0 - 1 / (k0 + k1)) * std::exp(-t / tauC);
            }), kTol);
  EXPECT_LT(relaxationError(Family::Sls, {k0, k1, c1}, 1.0,
                            [&](double t) { return k0 + k1 * std::exp(-k1 * t / c1); }), kTol);
}

TEST(Element, Burgers) {
  const double k1 = 400, c1 = 200, k2 = 150, c2 = 30;
  EXPECT_LT(creepError(Family::Burgers, {k1, c1, k2, c2}, 2.0, [&](double t) {
              return 1 / k1 + t / c1 + (1 - std::exp(-k2 * t / c2)) / k2;
            }), kTol);
  // Relaxation of the Burgers body: p1 s' + p2 s'' + s = q1 u' + q2 u''.
  const double p1 = c1 / k1 + c1 / k2 + c2 / k2, p2 = c1 * c2 / (k1 * k2), q1 = c1, q2 = c1 * c2 / k2;
  const double d = std::sqrt(p1 * p1 - 4 * p2), r1 = (p1 - d) / (2 * p2), r2 = (p1 + d) / (2 * p2);
  EXPECT_LT(relaxationError(Family::Burgers, {k1, c1, k2, c2}, 1.0, [&](double t) {
              return ((q1 - q2 * r1) * std::exp(-r1 * t) - (q1 - q2 * r2) * std::exp(-r2 * t)) / d;
            }), kTol);
}

ElementParams prony(double k0, std::vector<std::pair<double, double>> terms) {
  ElementParams p{};
  p[0] = k0;
  for (int i = 0; i < kMaxPronyTerms; ++i) p[7 + static_cast<std::size_t>(i)] = 1.0;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    p[1 + i] = terms[i].first;
    p[7 + i] = terms[i].second;
  }
  return p;
}

TEST(Element, PronyRelaxationAndOneTermCreep) {
  const ElementParams p = prony(50, {{200, 0.05}, {100, 0.5}, {30, 2.0}});
  EXPECT_LT(relaxationError(Family::Prony, p, 3.0, [&](double t) {
              return 50 + 200 * std::exp(-t / 0.05) + 100 * std::exp(-t / 0.5) + 30 * std::exp(-t / 2.0);
            }), kTol);
  const double k0 = 100, k1 = 300, tau = 0.1;  // one term is the SLS with c1 = k1 tau
  const double tauC = k1 * tau * (k0 + k1) / (k0 * k1);
  EXPECT_LT(creepError(Family::Prony, prony(k0, {{k1, tau}}), 2.0, [&](double t) {
              return 1 / k0 - (1 / k0 - 1 / (k0 + k1)) * std::exp(-t / tauC);
            }), kTol);
}

TEST(Element, PronyStepIsStableForAnyStep) {
  // The arm update is exact for a constant rate: a step far above tau still decays.
  const ElementParams p = prony(0, {{200, 1e-3}});
  const std::vector<double> t{1.0, 10.0};
  const ElementResponse r = driveElement(Family::Prony, p, [](double s, double) { return ElementDrive{false, s > 0 ? kX : 0.0}; }, t, 0.5);
  EXPECT_TRUE(std::isfinite(r.sigma[1]));
  EXPECT_LT(std::abs(r.sigma[1]), 1e-9);
}

TEST(Element, FiveElementLoadingIsThreeElementParallelMaxwell) {
  const double k1 = 250, c1 = 20, c2 = 100, k3 = 80, c3 = 40;
  const ElementParams p{k1, c1, c2, k3, c3, 5 * c2, 5 * c3};
  EXPECT_LT(relaxationError(Family::FiveElement, p, 1.0, [&](double t) {
              return k1 * c2 * c2 / ((c1 + c2) * (c1 + c2)) * std::exp(-k1 * t / (c1 + c2)) + k3 * std::exp(-k3 * t / c3);
            }), kTol);
  // Without the Maxwell arm, creep is the three-element's (loading viscosity c2).
  const ElementParams noArm{k1, c1, c2, 0, c3, 5 * c2, 5 * c3};
  EXPECT_LT(creepError(Family::FiveElement, noArm, 1.0,
                       [&](double t) { return (1 - std::exp(-k1 * t / c1)) / k1 + t / c2; }), kTol);
}

TEST(Element, FiveElementUnloadingUsesItsOwnViscosities) {
  // Pull to u = X at speed v, then back to 0: on the way back u w < 0, so the
  // series damper is c2u. With c2u = c2 the response is the three-element's.
  const double k1 = 250, c1 = 200, c2 = 100, v = 0.02, t1 = 0.5;
  auto ramp = [&](double s, double) { return ElementDrive{false, s <= t1 ? v * s : std::max(0.0, v * (2 * t1 - s))}; };
  const std::vector<double> t{0.9};
  const double same = driveElement(Family::FiveElement, {k1, c1, c2, 0, 1, c2, 1}, ramp, t, 1e-5).sigma[0];
  const double three = driveElement(Family::ThreeElement, {k1, c1, c2}, ramp, t, 1e-5).sigma[0];
  const double stiffer = driveElement(Family::FiveElement, {k1, c1, c2, 0, 1, 4 * c2, 1}, ramp, t, 1e-5).sigma[0];
  EXPECT_NEAR(same, three, 1e-9 * std::abs(three));
  EXPECT_GT(std::abs(stiffer - three), 0.05 * std::abs(three));
}

TEST(Element, StepLimitOfKelvinVoigtMatchesClosedForm) {
  // m u'' = -k u - c u': Euler is stable while h <= 2 zeta / omega = c / k for
  // an underdamped mode, and h <= 2 / |s_fast| for an overdamped one.
  const double k = 400, c = 2, g = 1.0;  // underdamped: c^2 < 4 k m
  EXPECT_NEAR(elementModeMaxStep(Family::KelvinVoigt, {k, c}, g, Integrator::Euler), c / k, 1e-6 * c / k);
  const double c2 = 100;  // overdamped: s_fast = -(c + sqrt(c^2 - 4 k)) / 2
  const double sFast = (c2 + std::sqrt(c2 * c2 - 4 * k)) / 2;
  EXPECT_NEAR(elementModeMaxStep(Family::KelvinVoigt, {k, c2}, g, Integrator::Euler), 2 / sFast, 1e-6 * 2 / sFast);
}

}  // namespace
}  // namespace rheo
