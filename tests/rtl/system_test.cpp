// System bench: whole scenarios on the Verilated circuit against the fixed
// engine, every stored word (x, v, u) of every step, and the measured clocks
// per step against the planner's eq. (14)-(16).
#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "rheo/fixed/engine.hpp"
#include "rheo/scenario.hpp"
#include "rtl_engine/rtl_engine.hpp"

namespace {

struct Outcome {
  std::uint64_t words = 0, mismatches = 0, moved = 0;
  std::int64_t firstBadStep = -1;
  std::int64_t cycles = 0;
};

Outcome runBoth(const rheo::Model& model, std::int64_t steps) {
  const rheo::fixed::DatapathConfig config;
  auto fx = rheo::fixed::makeFixedEngine(model, config, rheo::fixed::FixedEngineOptions{1, false});
  auto rt = rheo::rtl::makeRtlEngine(model, config);
  EXPECT_TRUE(fx.ok());
  EXPECT_TRUE(rt.ok());
  Outcome o;
  if (!fx || !rt) return o;
  auto& f = **fx;
  auto& r = **rt;
  std::vector<std::int64_t> x0(model.vertexCount() * 3);
  for (std::size_t i = 0; i < model.vertexCount(); ++i)
    for (int c = 0; c < 3; ++c) x0[3 * i + c] = f.positionWord(i, c);
  for (std::int64_t s = 0; s < steps; ++s) {
    f.advance(1);
    r.advance(1);
    std::uint64_t bad = 0;
    for (std::size_t i = 0; i < model.vertexCount(); ++i) {
      for (int c = 0; c < 3; ++c) {
        bad += f.positionWord(i, c) != r.positionWord(i, c) ? 1 : 0;
        bad += f.velocityWord(i, c) != r.velocityWord(i, c) ? 1 : 0;
        o.words += 2;
      }
    }
    for (std::size_t k = 0; k < model.edgeCount(); ++k) {
      bad += f.voigtWord(k) != r.voigtWord(k) ? 1 : 0;
      ++o.words;
    }
    if (bad != 0 && o.firstBadStep < 0) o.firstBadStep = s;
    o.mismatches += bad;
    if (s == 0) o.cycles = r.cyclesLastStep();
    EXPECT_EQ(r.cyclesLastStep(), o.cycles) << "clocks per step vary at step " << s;
  }
  EXPECT_EQ(f.stateHash(), r.stateHash());
  for (std::size_t i = 0; i < model.vertexCount(); ++i)
    for (int c = 0; c < 3; ++c)
      o.moved += (x0[3 * i + c] != f.positionWord(i, c) || f.velocityWord(i, c) != 0) ? 1 : 0;
  return o;
}

// The constant by which the circuit's measured clocks exceed n_e + n_m: the
// TEM drains in its real latency (docs/rtl.md "Cycles"), not the planner's
// d_te = 90, d_mm = 8.
constexpr std::int64_t kMeasuredPipelineClocks = 56;  // TEM 49 + MPM 7

TEST(RtlSystem, Cube9ThousandStepsEveryWordEqualsFixedEngine) {
  auto sc = rheo::loadScenario(std::string(RHEO_SCENARIO_DIR) + "/cube9.toml");
  ASSERT_TRUE(sc.ok()) << sc.error().message;
  ASSERT_EQ(sc->model.vertexCount(), 729u);
  ASSERT_EQ(sc->model.edgeCount(), 3672u);
  const Outcome o = runBoth(sc->model, 1000);
  EXPECT_EQ(o.words, 1000u * (729u * 6u + 3672u));
  EXPECT_EQ(o.mismatches, 0u) << "first mismatch at step " << o.firstBadStep;
  // The loads set the object in motion (in Q7.8 at h = 0.01 rs the velocity
  // words move; x stays below one LSB per step): not a resting state.
  EXPECT_GT(o.moved, 0u);
  // Planner (include/rheo/hw/): n_e + d_te + n_m + d_mm = 3672 + 90 + 729 + 8 = 4499.
  EXPECT_EQ(o.cycles, 3672 + 729 + kMeasuredPipelineClocks);
  EXPECT_EQ(4499 - o.cycles, 90 + 8 - kMeasuredPipelineClocks);
}

TEST(RtlSystem, Sheet2dEveryWordEqualsFixedEngine) {
  auto sc = rheo::loadScenario(std::string(RHEO_SCENARIO_DIR) + "/sheet2d.toml");
  ASSERT_TRUE(sc.ok()) << sc.error().message;
  const auto& m = sc->model;
  const Outcome o = runBoth(m, 1000);
  EXPECT_EQ(o.mismatches, 0u) << "first mismatch at step " << o.firstBadStep;
  EXPECT_GT(o.moved, 0u);
  EXPECT_EQ(o.cycles, static_cast<std::int64_t>(m.edgeCount() + m.vertexCount()) + kMeasuredPipelineClocks);
}

TEST(RtlSystem, RejectsFormatsTheBuildDoesNotHave) {
  auto sc = rheo::loadScenario(std::string(RHEO_SCENARIO_DIR) + "/cube9.toml");
  ASSERT_TRUE(sc.ok());
  rheo::fixed::DatapathConfig config;
  config.format(rheo::fixed::Reg::E) = rheo::fixed::Format{18, 10};
  auto rt = rheo::rtl::makeRtlEngine(sc->model, config);
  ASSERT_FALSE(rt.ok());
  EXPECT_NE(rt.error().message.find("register e"), std::string::npos) << rt.error().message;
}

}  // namespace
