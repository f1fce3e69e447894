// rheo fit: synthetic noisy curves of a known element are recovered within
// stated tolerances; bad data and bad requests are refused (docs/materials.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

#include "rheo/fit.hpp"

namespace rheo {
namespace {

// The test's curve for p at `samples` times over `duration`, with Gaussian
// noise of `noise` times each quantity's largest value.
FitData synthetic(const FitRequest& r, const ElementParams& p, double duration, double noise, unsigned seed = 7) {
  FitData d;
  d.origin = "<synthetic>";
  for (int i = 0; i < 300; ++i) d.t.push_back(duration * i / 299.0);
  std::vector<double> y = predictTest(d, r, p);
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const std::size_t n = d.t.size();
  for (std::size_t part = 0; part < y.size() / n; ++part) {
    double range = 0;
    for (std::size_t i = 0; i < n; ++i) range = std::max(range, std::abs(y[part * n + i]));
    for (std::size_t i = 0; i < n; ++i) y[part * n + i] += noise * range * gauss(rng);
  }
  const bool forceFirst = r.test != FitTest::Creep;
  const double area = std::isnan(r.area) ? 1.0 : r.area, length = std::isnan(r.length) ? 1.0 : r.length;
  for (std::size_t i = 0; i < n; ++i) {  // stress and strain back to N and m
    if (forceFirst) d.force.push_back(y[i] * area);
    if (!forceFirst) d.displacement.push_back(y[i] * length);
    if (y.size() == 2 * n) d.displacement.push_back(y[n + i] * length);
  }
  return d;
}

// Fits and checks every parameter within `tol` (relative) of the truth.
void expectRecovered(const FitRequest& r, const ElementParams& truth, double duration, double noise, double tol) {
  const FitData d = synthetic(r, truth, duration, noise);
  auto fit = fitElement(d, r);
  ASSERT_TRUE(fit.ok()) << fit.error().message;
  EXPECT_TRUE(fit->converged);
  EXPECT_GT(fit->r2, 0.99);
  const FamilyInfo& info = familyInfo(r.family);
  for (std::size_t i = 0; i < fit->names.size(); ++i) {
    std::size_t j = 0;
    while (info.param[j] != fit->names[i]) ++j;
    EXPECT_NEAR(fit->value[i], truth[j], tol * truth[j]) << info.name << " " << fit->names[i];
    EXPECT_TRUE(std::isfinite(fit->stdError[i])) << fit->names[i];
  }
}

TEST(Fit, ThreeElementRampWithOnePercentNoise) {
  FitRequest r;
  r.test = FitTest::Ramp;
  r.speed = 0.01;
  expectRecovered(r, {250, 20, 100}, 2.0, 0.01, 0.05);
}

TEST(Fit, ThreeElementRampInStressAndStrain) {
  FitRequest r;
  r.test = FitTest::Ramp;
  r.speed = 0.001;
  r.area = 4e-4;
  r.length = 0.02;
  expectRecovered(r, {5e4, 4e3, 2e4}, 3.0, 0.01, 0.05);
}

TEST(Fit, MaxwellRelaxation) {
  FitRequest r;
  r.family = Family::Maxwell;
  r.test = FitTest::Relaxation;
  r.displacement = 0.01;
  expectRecovered(r, {300, 60}, 1.0, 0.01, 0.03);
}

TEST(Fit, StandardLinearSolidCreep) {
  FitRequest r;
  r.family = Family::Sls;
  r.test = FitTest::Creep;
  r.force = 2.0;
  expectRecovered(r, {100, 300, 30}, 2.0, 0.005, 0.05);
}

TEST(Fit, BurgersCreep) {
  FitRequest r;
  r.family = Family::Burgers;
  r.test = FitTest::Creep;
  r.force = 2.0;
  expectRecovered(r, {400, 200, 150, 30}, 2.0, 0.003, 0.08);
}

TEST(Fit, PronyTwoTermRelaxation) {
  FitRequest r;
  r.family = Family::Prony;
  r.terms = 2;
  r.test = FitTest::Relaxation;
  r.displacement = 0.01;
  ElementParams p{};
  p = {50, 200, 100, 0, 0, 0, 0, 0.05, 0.5, 1, 1, 1, 1};
  expectRecovered(r, p, 3.0, 0.003, 0.08);
}

TEST(Fit, FiveElementLoadUnload) {
  FitRequest r;
  r.family = Family::FiveElement;
  r.test = FitTest::LoadUnload;
  r.speed = 0.01;
  r.displacement = 0.01;
  expectRecovered(r, {250, 20, 100, 80, 40, 400, 160}, 4.0, 0.003, 0.15);
}

TEST(Fit, RefusesBadRequests) {
  FitRequest r;
  r.test = FitTest::Ramp;
  r.speed = 0.01;
  FitData d = synthetic(r, {250, 20, 100}, 2.0, 0.0);
  r.speed = NAN;
  EXPECT_NE(fitElement(d, r).error().message.find("needs --speed"), std::string::npos);
  r.speed = 0.01;
  r.family = Family::FiveElement;
  EXPECT_NE(fitElement(d, r).error().message.find("load-unload"), std::string::npos);
  r.family = Family::ThreeElement;
  r.test = FitTest::Creep;
  r.force = 1;
  EXPECT_NE(fitElement(d, r).error().message.find("missing column 'displacement'"), std::string::npos);
  r.test = FitTest::Ramp;
  d.t.resize(4);
  d.force.resize(4);
  EXPECT_NE(fitElement(d, r).error().message.find("needs at least 5"), std::string::npos);
}

std::string csvError(const std::string& text) {
  const std::string path = testing::TempDir() + "/fit_bad.csv";
  std::ofstream(path) << text;
  auto d = readFitCsv(path);
  std::remove(path.c_str());
  return d.ok() ? "accepted" : d.error().message;
}

TEST(Fit, RefusesBadData) {
  EXPECT_NE(csvError("time,force\n0,1\n").find(":1: missing column 't'"), std::string::npos);
  EXPECT_NE(csvError("t,stress\n0,1\n").find("missing column 'force' or 'displacement'"), std::string::npos);
  EXPECT_NE(csvError("t,force\n0,1\n0.1,nan\n").find(":3: column 'force': not a finite number"), std::string::npos);
  EXPECT_NE(csvError("t,force\n0,1\n0.2,1\n0.1,2\n").find(":4: column 't': time must increase"), std::string::npos);
  EXPECT_NE(csvError("t,force\n0,1\n0.2\n").find(":3: column 'force': missing value"), std::string::npos);
  EXPECT_EQ(csvError("t,force,extra\n0,1,x\n0.1,2,y\n"), "accepted");
}

}  // namespace
}  // namespace rheo
