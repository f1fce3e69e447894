// The stability estimate predicts where explicit Euler blows up.
#include <gtest/gtest.h>

#include <cmath>

#include "rheo/mesh.hpp"
#include "rheo/reference_engine.hpp"
#include "rheo/stability.hpp"

namespace rheo {
namespace {

// Largest |x - rest| after `steps` steps from a perturbed rest state.
double growthAfter(Model model, double h, int steps) {
  model.step = h;
  auto engine = makeReferenceEngine(model);
  State s = restState(model);
  for (std::size_t i = 0; i < s.v.size(); ++i)
    {
      const double q = static_cast<double>(i);
      s.v[i] = Vec3{std::sin(q), std::cos(2.0 * q), std::sin(3.0 * q + 1)} * 1e-3;
    }
  engine->setState(s);
  if (engine->advance(steps)) return INFINITY;
  engine->getState(s);
  double vmax = 0;
  for (const Vec3& v : s.v) vmax = std::max(vmax, norm(v));
  return vmax;
}

TEST(Stability, SingleFreeEdgeMatchesClosedForm) {
  // Two unit masses, one edge: relative coordinate with reduced mass 1/2, so
  // lambda = 2 c_eff / (m/2) ... the damping matrix of one edge has eigenvalue
  // 2 c_eff / m along the edge.
  Mesh mesh;
  mesh.dimension = 3;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}};
  mesh.edges = {{0, 1}};
  const Material mat{250, 20, 100};
  Model model = makeModel(mesh, mat, 1.0);
  const StabilityEstimate est = estimateStability(model);
  const double cEff = 20.0 * 100.0 / 120.0;
  EXPECT_NEAR(est.dampingRate, 2 * cEff, 1e-6 * cEff);
  EXPECT_NEAR(est.maxStep, 2.0 / (2 * cEff + 250.0 / 120.0), 1e-9);
}

TEST(Stability, EstimateSeparatesStableFromUnstable) {
  Model model = makeModel(makeLattice3D(5, 5, 5, 1.0), Material{250, 20, 100}, 1.0);
  const double hMax = estimateStability(model).maxStep;
  ASSERT_GT(hMax, 0.0);
  const double below = growthAfter(model, 0.9 * hMax, 3000);
  const double above = growthAfter(model, 1.15 * hMax, 3000);
  EXPECT_LT(below, 1e-3);         // decays from the initial 1e-3
  EXPECT_GT(above, 1.0);          // grows without bound
}

TEST(Stability, PaperCubeStepIsStable) {
  Model model = makeModel(makeLattice3D(9, 9, 9, 1.0), Material{250, 20, 100}, 1.0);
  EXPECT_GT(estimateStability(model).maxStep, 0.001);
}

}  // namespace
}  // namespace rheo
