// The reference engine against closed-form solutions and physical laws.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "rheo/mesh.hpp"
#include "rheo/reference_engine.hpp"

namespace rheo {
namespace {

using Mat4 = std::array<std::array<double, 4>, 4>;

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 c{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}

// exp(M t) by scaling and squaring with a 24-term Taylor series.
Mat4 expm(Mat4 m, double t) {
  int squarings = 0;
  double scale = t;
  double normM = 0;
  for (auto& row : m)
    for (double v : row) normM = std::max(normM, std::abs(v));
  while (normM * std::abs(scale) > 0.1) { scale /= 2; ++squarings; }
  for (auto& row : m)
    for (double& v : row) v *= scale;
  Mat4 result{}, term{};
  for (int i = 0; i < 4; ++i) result[i][i] = term[i][i] = 1;
  for (int n = 1; n <= 24; ++n) {
    term = multiply(term, m);
    for (auto& row : term)
      for (double& v : row) v /= n;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) result[i][j] += term[i][j];
  }
  for (int s = 0; s < squarings; ++s) result = multiply(result, result);
  return result;
}

// The single element of Fig. 8 as a linear system in z = [u, p, w, 1]:
// u = l - L, p = du/dt (the free end's velocity), w = l_v - L, force F on the end.
//   w' = A w + B p,  f = -c2 (p - w'),  p' = (F + f) / m,  u' = p.
Mat4 singleElementSystem(const Material& mat, double mass, double force) {
  const EdgeCoefficients<double> k = edgeCoefficients(mat);
  Mat4 s{};
  s[0][1] = 1;
  s[1][1] = -k.c2 * (1 - k.b) / mass;
  s[1][2] = k.c2 * k.a / mass;
  s[1][3] = force / mass;
  s[2][1] = k.b;
  s[2][2] = k.a;
  return s;
}

std::array<double, 4> propagate(const Mat4& m, const std::array<double, 4>& z) {
  std::array<double, 4> out{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out[i] += m[i][j] * z[j];
  return out;
}

Model singleElement(double h, double force, double end) {
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}};
  mesh.edges = {{0, 1}};
  Model model = makeModel(mesh, Material{250, 20, 100}, 1.0);
  model.fixed[0] = 1;
  model.step = h;
  model.loads.push_back({{1}, {force, 0, 0}, 0.0, end});
  return model;
}

TEST(ReferenceEngine, SingleElementMatchesExactSolution) {
  // Creep under 3000 N for 1 s, then recovery; exact solution by matrix exponential.
  const double h = 1e-4, force = 3000;
  const Model model = singleElement(h, force, 1.0);
  auto engine = makeReferenceEngine(model);
  const Mat4 loaded = singleElementSystem(model.material[0], 1.0, force);
  const Mat4 unloaded = singleElementSystem(model.material[0], 1.0, 0.0);
  State s;
  for (double t : {0.25, 0.5, 1.0, 1.5, 2.0, 4.0}) {
    const auto target = static_cast<std::int64_t>(std::llround(t / h));
    ASSERT_FALSE(engine->advance(target - engine->stepIndex()));
    engine->getState(s);
    std::array<double, 4> z{0, 0, 0, 1};
    z = propagate(expm(loaded, std::min(t, 1.0)), z);
    if (t > 1.0) z = propagate(expm(unloaded, t - 1.0), z);
    // Explicit Euler is first order: the global error is a few h * |u|.
    EXPECT_NEAR(s.x[1].x - 1.0, z[0], 5e-4 * std::abs(z[0]) + 1e-6) << "extension at t = " << t;
    EXPECT_NEAR(s.lv[0] - 1.0, z[2], 5e-3 * std::abs(z[2]) + 1e-3) << "Voigt extension at t = " << t;
    EXPECT_EQ(s.x[0], (Vec3{0, 0, 0}));
    EXPECT_EQ(s.v[0], (Vec3{0, 0, 0}));
  }
}

TEST(ReferenceEngine, CreepTendsToVoigtFOverK1AndDamperFlowFOverC2) {
  const double h = 1e-3, force = 30;
  const Model model = singleElement(h, force, 1e9);
  auto engine = makeReferenceEngine(model);
  ASSERT_FALSE(engine->advance(10000));  // 10 s: many Voigt time constants (c1+c2)/k1 = 0.48 s
  State a, b;
  engine->getState(a);
  ASSERT_FALSE(engine->advance(1000));
  engine->getState(b);
  EXPECT_NEAR(b.lv[0] - 1.0, force / 250.0, 1e-6);                       // Voigt part -> F/k1
  const double damperRate = ((b.x[1].x - b.lv[0]) - (a.x[1].x - a.lv[0])) / 1.0;
  EXPECT_NEAR(damperRate, force / 100.0, 1e-6);                          // damper flows at F/c2
}

TEST(ReferenceEngine, ReleaseLeavesResidualEqualToDamperExtension) {
  const double h = 1e-3, force = 30;
  const Model model = singleElement(h, force, 2.0);
  auto engine = makeReferenceEngine(model);
  State atRelease, end;
  ASSERT_FALSE(engine->advance(2000));
  engine->getState(atRelease);
  ASSERT_FALSE(engine->advance(20000));
  engine->getState(end);
  const double residual = end.x[1].x - 1.0;
  const double damper = end.x[1].x - end.lv[0];
  EXPECT_NEAR(end.lv[0], 1.0, 1e-9);                 // the Voigt part recovers fully
  EXPECT_NEAR(residual, damper, 1e-9);               // what stays is the damper's extension
  EXPECT_LT(residual, atRelease.x[1].x - 1.0);       // it sprang back part of the way
  EXPECT_GT(residual, 0.5 * force / 100.0 * 2.0);    // and kept a dent of the order of F t / c2
}

TEST(ReferenceEngine, StretchedFreeEdgeContracts) {
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}};
  mesh.edges = {{0, 1}};
  Model model = makeModel(mesh, Material{250, 20, 100}, 1.0);
  State s = restState(model);
  s.x[1] = {1.2, 0, 0};
  s.lv[0] = 1.2;  // the Voigt spring is loaded: a stretched edge
  auto engine = makeReferenceEngine(model);
  engine->setState(s);
  ASSERT_FALSE(engine->advance(1));
  engine->getState(s);
  EXPECT_GT(s.v[0].x, 0.0);  // start vertex pulled towards the end vertex
  EXPECT_LT(s.v[1].x, 0.0);  // end vertex pulled back
  ASSERT_FALSE(engine->advance(2000));
  engine->getState(s);
  EXPECT_LT(s.x[1].x - s.x[0].x, 1.2);
  EXPECT_NEAR(s.x[0].x + s.x[1].x, 1.2, 1e-12);  // symmetric: the centre stays
}

double energy(const Model& m, const State& s) {
  double e = 0;
  for (std::size_t i = 0; i < s.v.size(); ++i) e += 0.5 * m.mass[i] * dot(s.v[i], s.v[i]);
  for (std::size_t k = 0; k < s.lv.size(); ++k) e += 0.5 * m.material[k].k1 * std::pow(s.lv[k] - m.restLength[k], 2);
  return e;
}

State perturbed(const Model& model) {
  State s = restState(model);
  for (std::size_t i = 0; i < s.v.size(); ++i) {
    const double q = static_cast<double>(i);
    s.v[i] = Vec3{std::sin(1.3 * q), std::cos(0.7 * q), std::sin(2.1 * q + 0.4)} * 0.1;
  }
  return s;
}

TEST(ReferenceEngine, EnergyDecaysWithoutLoad) {
  // The base is fixed so that no rigid-body motion (which no edge damps) remains.
  Model model = makeModel(makeLattice3D(5, 4, 3, 1.0), Material{250, 20, 100}, 1.0);
  for (std::size_t i = 0; i < 20; ++i) model.fixed[i] = 1;
  auto engine = makeReferenceEngine(model);
  State s = perturbed(model);
  engine->setState(s);
  double previous = energy(model, s);
  const double initial = previous;
  for (int chunk = 0; chunk < 20; ++chunk) {
    ASSERT_FALSE(engine->advance(100));
    engine->getState(s);
    const double e = energy(model, s);
    EXPECT_LT(e, previous) << "chunk " << chunk;
    previous = e;
  }
  EXPECT_LT(previous, 1e-3 * initial);
}

TEST(ReferenceEngine, MomentumConservedWithoutLoadOrFixedVertex) {
  for (Integrator integrator : {Integrator::Euler, Integrator::Symplectic}) {
    Model model = makeModel(makeLattice3D(4, 4, 4, 0.5), Material{300, 10, 50}, 0.7);
    model.integrator = integrator;
    auto engine = makeReferenceEngine(model);
    State s = perturbed(model);
    for (Vec3& v : s.v) v += Vec3{0.3, -0.2, 0.1};
    engine->setState(s);
    auto momentum = [&](const State& st) {
      Vec3 p;
      for (std::size_t i = 0; i < st.v.size(); ++i) p += st.v[i] * model.mass[i];
      return p;
    };
    const Vec3 p0 = momentum(s);
    ASSERT_GT(norm(p0), 0.1);
    ASSERT_FALSE(engine->advance(3000));
    engine->getState(s);
    const Vec3 p1 = momentum(s);
    EXPECT_NEAR(p1.x, p0.x, 1e-11);
    EXPECT_NEAR(p1.y, p0.y, 1e-11);
    EXPECT_NEAR(p1.z, p0.z, 1e-11);
  }
}

TEST(ReferenceEngine, LoadActiveForStartLeTLessThanEnd) {
  // A load with window [2h, 3h) acts in exactly one step: step n = 2.
  const double h = 0.01;
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}};
  mesh.edges = {{0, 1}};
  Model model = makeModel(mesh, Material{250, 20, 100}, 2.0);
  model.fixed[0] = 1;
  model.step = h;
  model.loads.push_back({{1}, {0, 0, 4.0}, 2 * h, 3 * h});
  auto engine = makeReferenceEngine(model);
  State s;
  ASSERT_FALSE(engine->advance(2));
  engine->getState(s);
  EXPECT_EQ(s.v[1].z, 0.0);
  ASSERT_FALSE(engine->advance(1));
  engine->getState(s);
  EXPECT_DOUBLE_EQ(s.v[1].z, h * 4.0 / 2.0);  // one impulse h F / m
  EXPECT_EQ(s.x[1].z, 0.0);                   // explicit Euler: x moves one step later
  ASSERT_FALSE(engine->advance(1));
  engine->getState(s);
  EXPECT_DOUBLE_EQ(s.x[1].z, h * h * 4.0 / 2.0);
}

TEST(ReferenceEngine, SymplecticMovesPositionInTheSameStep) {
  Model model = singleElement(0.01, 100.0, 1.0);
  model.integrator = Integrator::Symplectic;
  auto engine = makeReferenceEngine(model);
  State s;
  ASSERT_FALSE(engine->advance(1));
  engine->getState(s);
  EXPECT_DOUBLE_EQ(s.v[1].x, 0.01 * 100.0);
  EXPECT_DOUBLE_EQ(s.x[1].x, 1.0 + 0.01 * 0.01 * 100.0);
}

TEST(ReferenceEngine, BlowUpNamesStepAndVertex) {
  Model model = makeModel(makeLattice3D(3, 3, 3, 1.0), Material{250, 20, 100}, 1.0);
  model.step = 0.5;  // far above the stability limit
  model.loads.push_back({{26}, {10, 0, 0}, 0.0, 1e9});
  auto engine = makeReferenceEngine(model);
  const auto bad = engine->advance(100000);
  ASSERT_TRUE(bad);
  EXPECT_GT(bad->step, 1);
  EXPECT_LT(bad->step, 100000);
  EXPECT_EQ(engine->stepIndex(), bad->step);
  EXPECT_FALSE(bad->what.empty());
}

TEST(ReferenceEngine, HashIsRepeatableAndSensitive) {
  const Model model = makeModel(makeLattice3D(4, 3, 3, 1.0), Material{250, 20, 100}, 1.0);
  auto a = makeReferenceEngine(model), b = makeReferenceEngine(model);
  a->setState(perturbed(model));
  b->setState(perturbed(model));
  ASSERT_FALSE(a->advance(50));
  ASSERT_FALSE(b->advance(50));
  EXPECT_EQ(a->stateHash(), b->stateHash());
  ASSERT_FALSE(b->advance(1));
  EXPECT_NE(a->stateHash(), b->stateHash());
}

}  // namespace
}  // namespace rheo
