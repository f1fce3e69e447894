// The divergence test shared by the stepping loops (rheo/divergence.hpp):
// its default bound, the vertex it names, and poll()'s cadence, also across
// a reset to an earlier step.
#include <gtest/gtest.h>

#include <cmath>

#include "rheo/divergence.hpp"
#include "rheo/mesh.hpp"
#include "rheo/scenario.hpp"

namespace rheo {
namespace {

/// A 3x3x3 lattice of spacing 1 m (diagonal sqrt(12) m), unloaded.
Model cube() {
  auto s = parseScenario(
      "[object]\nlattice = [3, 3, 3]\n[material]\nk1 = 250.0\nc1 = 20.0\nc2 = 100.0\nmass = 1.0\n"
      "[time]\nstep = 0.001\nsteps = 10\n",
      "cube.toml");
  EXPECT_TRUE(s.ok()) << s.error().message;
  return s->model;
}

TEST(Divergence, TheDefaultBoundIsAThousandDiagonals) {
  const Model m = cube();
  EXPECT_NEAR(divergenceBound(m, 0.0), 1000 * std::sqrt(12.0), 1e-9);
  EXPECT_EQ(divergenceBound(m, 0.25), 0.25);
}

TEST(Divergence, NamesTheFirstVertexBeyondTheBoundAndKeepsTheLargest) {
  const Model m = cube();
  DivergenceWatch watch(m, 0.5);
  State s = restState(m);
  s.stepIndex = 40;
  s.x[3].z += 0.3;
  EXPECT_FALSE(watch.check(s));
  EXPECT_NEAR(watch.largest(), 0.3, 1e-12);
  EXPECT_NE(watch.verdict().find("max displacement 0.3 m within the bound 0.5 m (--max-displacement)"),
            std::string::npos)
      << watch.verdict();
  s.x[7].x -= 0.6;
  s.x[9].y += 2.0;
  auto b = watch.check(s);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->vertex, 7u);
  EXPECT_EQ(b->step, 40);
  EXPECT_NE(b->what.find("displacement 0.6 m beyond the divergence bound 0.5 m"), std::string::npos) << b->what;
}

TEST(Divergence, PollTestsEveryNStepsAndAfterAReset) {
  const Model m = cube();
  auto engine = createEngine("reference", m, EngineConfig{});
  ASSERT_TRUE(engine.ok());
  (*engine)->setState(restState(m));
  DivergenceWatch watch(m, 0.5, 10);
  State far = restState(m);
  far.x[13].x += 1.0;  // beyond the bound, seen only when poll() tests
  far.stepIndex = 5;
  (*engine)->setState(far);
  EXPECT_FALSE(watch.poll(**engine)) << "step 5: before the first test at step 10";
  EXPECT_TRUE(watch.poll(**engine, true)) << "now: tested whatever the step";
  far.stepIndex = 14;
  (*engine)->setState(far);
  EXPECT_FALSE(watch.poll(**engine)) << "tested at step 5; next at 15";
  far.stepIndex = 15;
  (*engine)->setState(far);
  EXPECT_TRUE(watch.poll(**engine));
  far.stepIndex = 2;  // a reset to an earlier step: tested at once
  (*engine)->setState(far);
  EXPECT_TRUE(watch.poll(**engine));
}

}  // namespace
}  // namespace rheo
