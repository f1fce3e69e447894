// The fixed and hybrid engines against the reference engine, determinism
// across thread counts, overflow accounting, configuration errors, traces.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "rheo/engine.hpp"
#include "rheo/fixed/engine.hpp"
#include "rheo/mesh.hpp"
#include "rheo/output.hpp"
#include "rheo/reference_engine.hpp"
#include "rheo/scenario.hpp"

namespace rheo::fixed {
namespace {

Scenario load(const std::string& name) {
  auto s = loadScenario(std::string(RHEO_SCENARIO_DIR) + "/" + name);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
  return std::move(*s);
}

DatapathConfig configFrom(const std::string& tomlLines) {
  ConfigSection s("fixed", "test.toml");
  std::istringstream in(tomlLines);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto eq = line.find('=');
    auto st = s.setFromText(line.substr(0, eq), line.substr(eq + 1));
    EXPECT_TRUE(st.ok()) << line;
  }
  auto c = DatapathConfig::fromSection(&s);
  EXPECT_TRUE(c.ok()) << (c.ok() ? "" : c.error().message);
  return *c;
}

std::unique_ptr<FixedEngine> make(const Model& model, const DatapathConfig& c, int threads = 1) {
  auto e = makeFixedEngine(model, c, FixedEngineOptions{threads, false});
  EXPECT_TRUE(e.ok()) << (e.ok() ? "" : e.error().message);
  return std::move(*e);
}

DatapathConfig explorerLikeConfig() {
  return configFrom("format=[18, 14]\nformats.x=[32, 26]\nformats.v=[32, 30]\nformats.dx=[32, 36]\noptimize_tem=true\n");
}

double maxPositionDifference(const State& a, const State& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.x.size(); ++i) d = std::max(d, norm(a.x[i] - b.x[i]));
  return d;
}

// A wide configuration: every register 28 bits (22 fraction bits); the unit
// vector, the state x and the Euler increments wider, constants 24 bits.
const char* kWide =
    "format=[28, 22]\nformats.e=[28, 26]\nformats.lensq=[32, 24]\nconstant_width=24\noptimize_tem=true\n"
    "formats.x=[32, 24]\nformats.dx=[28, 26]\nformats.dv=[28, 26]\nformats.du=[28, 26]\n";

TEST(FixedEngine, WideFormatsTrackTheReferenceOnTheCube) {
  Scenario s = load("cube9.toml");
  auto fx = make(s.model, configFrom(kWide));
  auto ref = makeReferenceEngine(s.model);
  const std::int64_t steps = 1000;
  fx->advance(steps);
  ref->advance(steps);
  State a, b;
  fx->getState(a);
  ref->getState(b);
  // Worst case of rounding alone: the velocity register (2^-22 m/rs, i.e.
  // 2.4e-6 m/s) rounded the same way in all 1000 steps drifts by 1.2e-3 m/s,
  // which moves a vertex by at most 6e-4 m in 1 s. A wrong stage (sign,
  // order, scaling) is off by centimetres.
  const double diff = maxPositionDifference(a, b);
  EXPECT_LT(diff, 6e-4);
  EXPECT_GT(computeMetrics(s.model, b).maxDisplacement, 0.05);  // it really moved
  EXPECT_EQ(fx->stats().totalOverflows(), 0u);
}

TEST(FixedEngine, HybridWithWideFormatsTracksTheReferenceOnTheSingleElement) {
  Scenario s = load("fig8_single.toml");
  DatapathConfig c = configFrom("format=[28, 18]\nformats.lensq=[32, 16]\nformats.dx=[28, 24]\nconstant_width=24\n");
  c.tem = TemMode::Float;
  auto fx = make(s.model, c);
  auto ref = makeReferenceEngine(s.model);
  for (int chunk = 0; chunk < 20; ++chunk) {
    fx->advance(100);
    ref->advance(100);
    State a, b;
    fx->getState(a);
    ref->getState(b);
    ASSERT_LT(maxPositionDifference(a, b), 2e-3) << "t = " << s.model.timeAt(fx->stepIndex());
  }
  EXPECT_EQ(fx->name(), "hybrid");
}

TEST(FixedEngine, HybridQ7_8CreepsAndRecoversLikeTheReference) {
  // Fig. 8's circuit: the element stretches by about 42 m under the load and
  // springs back part of the way when released. With the optimized decimal
  // point the MPM follows the float run closely; plain Q7.8 runs 22 % slow.
  Scenario s = load("fig8_single.toml");
  DatapathConfig optimized;
  optimized.tem = TemMode::Float;
  DatapathConfig plain = optimized;
  plain.optimizeMpm = false;
  auto fx = make(s.model, optimized);
  auto slow = make(s.model, plain);
  auto ref = makeReferenceEngine(s.model);
  fx->advance(1000);
  slow->advance(1000);
  ref->advance(1000);
  State a, p, b;
  fx->getState(a);
  slow->getState(p);
  ref->getState(b);
  const double stretch = b.x[1].x - 1.0;
  EXPECT_GT(stretch, 40.0);
  EXPECT_NEAR(a.x[1].x, b.x[1].x, 0.02 * stretch);
  EXPECT_LT(p.x[1].x - 1.0, 0.85 * stretch);
  const double loaded = a.x[1].x;
  fx->advance(1000);
  fx->getState(a);
  EXPECT_LT(a.x[1].x, loaded - 5.0);  // recovery
  EXPECT_GT(a.x[1].x, 20.0);          // residual
}

TEST(FixedEngine, StretchedEdgeContracts) {
  Model model = makeModel(makeLattice2D(2, 2, 1.0), Material{}, 1.0);
  State st = restState(model);
  st.x[3] = st.x[3] + Vec3{0.5, 0.5, 0};  // stretch the diagonal and both sides
  for (std::size_t k = 0; k < model.edgeCount(); ++k) {
    const Edge& e = model.mesh.edges[k];
    st.lv[k] = norm(st.x[e.b] - st.x[e.a]);  // Voigt part stretched with the edge
  }
  model.fixed.assign(4, 0);
  model.fixed[0] = model.fixed[1] = model.fixed[2] = 1;
  auto fx = make(model, DatapathConfig{});
  fx->setState(st);
  fx->advance(200);
  State out;
  fx->getState(out);
  EXPECT_LT(out.x[3].x, st.x[3].x - 0.01);
  EXPECT_LT(out.x[3].y, st.x[3].y - 0.01);
  EXPECT_EQ(out.x[0].x, 0.0);  // fixed vertices stay
}

TEST(FixedEngine, IdenticalWordsForAnyThreadCountAndRun) {
  Scenario s = load("cube9.toml");
  const DatapathConfig c;
  auto one = make(s.model, c, 1);
  auto again = make(s.model, c, 1);
  auto two = make(s.model, c, 2);
  auto three = make(s.model, c, 3);
  for (int n = 0; n < 150; ++n) {
    one->advance(1);
    again->advance(1);
    two->advance(1);
    three->advance(1);
    const std::uint64_t h = one->stateHash();
    ASSERT_EQ(again->stateHash(), h) << n;
    ASSERT_EQ(two->stateHash(), h) << n;
    ASSERT_EQ(three->stateHash(), h) << n;
  }
  EXPECT_NE(one->stateHash(), make(s.model, c, 1)->stateHash());  // the hash sees the state
}

TEST(FixedEngine, SpecialisedKernelsGiveTheWordsOfTheGenericOnes) {
  // The paper's formats run compile-time stores, uniform modes run kernels
  // with the modes as constants; both must equal the run-time-format kernels.
  Scenario s = load("cube9.toml");
  for (const DatapathConfig& c : {DatapathConfig{}, explorerLikeConfig()}) {
    for (int threads : {1, 2}) {
      auto fast = fixed::makeFixedEngine(s.model, c, FixedEngineOptions{threads, false, false});
      auto generic = fixed::makeFixedEngine(s.model, c, FixedEngineOptions{threads, false, true});
      ASSERT_TRUE(fast.ok() && generic.ok());
      for (int n = 0; n < 60; ++n) {
        (*fast)->advance(5);
        (*generic)->advance(5);
        ASSERT_EQ((*fast)->stateHash(), (*generic)->stateHash()) << n;
      }
    }
  }
}

TEST(FixedEngine, PaperConfigurationHashIsPinned) {
  // Integers only: the same words in every build type and on every machine.
  // Recorded from the first run of this engine (Release, gcc 12, x86-64).
  Scenario s = load("cube9.toml");
  auto fx = make(s.model, DatapathConfig{}, 2);
  fx->advance(500);
  EXPECT_EQ(fx->stateHash(), 9087747786472688401ull) << fx->stateHash();
}

TEST(FixedEngine, HybridEngineIsTheFixedEngineWithFloatTem) {
  Scenario s = load("fig8_single.toml");
  EngineConfig ec;
  ec.section = &s.section("fixed");
  auto hybrid = createEngine("hybrid", s.model, ec);
  ASSERT_TRUE(hybrid.ok());
  s.section("fixed").setFromText("tem", "\"float\"");
  auto fixedFloat = createEngine("fixed", s.model, ec);
  ASSERT_TRUE(fixedFloat.ok()) << fixedFloat.error().message;
  (*hybrid)->advance(700);
  (*fixedFloat)->advance(700);
  EXPECT_EQ((*hybrid)->stateHash(), (*fixedFloat)->stateHash());
}

TEST(FixedEngine, AWrappedPositionWordEndsTheRunCounted) {
  Scenario s = load("fig8_single.toml");
  DatapathConfig narrow = configFrom("format=[10, 4]\n");  // range +-32 m: the element stretches to 43 m
  auto fx = make(s.model, narrow);
  auto blow = fx->advance(1000);
  ASSERT_TRUE(blow.has_value()) << "the end vertex's x word wrapped from +32 m to -32 m";
  EXPECT_NE(blow->what.find("a position word wrapped"), std::string::npos) << blow->what;
  EXPECT_EQ(blow->vertex, 1u);  // the loaded end, not the fixed start
  EXPECT_GT(blow->step, 100);
  EXPECT_EQ(fx->stepIndex(), blow->step + 1);
  const RegisterStats& st = fx->stats();
  EXPECT_GT(st.overflows[static_cast<int>(Reg::X)], 0u);
  EXPECT_EQ(st.firstOverflowStep[static_cast<int>(Reg::X)], blow->step);
  EXPECT_EQ(st.overflows[static_cast<int>(Reg::Acc)], 0u);
  bool reported = false;
  for (const std::string& line : fx->report()) reported = reported || line.find("x=") != std::string::npos;
  EXPECT_TRUE(reported);

  narrow.fatalOverflow = true;
  auto fatal = make(s.model, narrow);
  auto first = fatal->advance(1000);
  ASSERT_TRUE(first.has_value());
  EXPECT_NE(first->what.find("overflow in register"), std::string::npos);
  EXPECT_EQ(fatal->stepIndex(), first->step + 1);
}

TEST(FixedEngine, EveryVertexPinnedAtTheWordsLimitEndsTheRun) {
  Scenario s = load("fig8_single.toml");
  auto fx = make(s.model, configFrom("format=[10, 4]\noverflow=\"saturate\"\n"));
  auto blow = fx->advance(1000);
  ASSERT_TRUE(blow.has_value()) << "the one free vertex saturates at +32 m";
  EXPECT_NE(blow->what.find("every free vertex is pinned"), std::string::npos) << blow->what;
  EXPECT_EQ(blow->vertex, 1u);
  EXPECT_EQ(fx->positionWord(1, 0), fx->config().format(Reg::X).maxRaw());
}

TEST(FixedEngine, OverflowsBeyondTheUsersBoundEndTheRun) {
  // The cube with a force sum of range +-0.12 (the corner loads scale to 0.3): overflows every step that never
  // reach x (the Q7.8 cube does not move, docs/fixed-point.md 7.2).
  Scenario s = load("cube9.toml");
  const std::string narrowSum = "overflow=\"saturate\"\nformats.fsum=[6, 8]\n";
  auto counted = make(s.model, configFrom(narrowSum));
  EXPECT_FALSE(counted->advance(200).has_value()) << "no bound: counted, not fatal";
  const std::uint64_t events = counted->stats().totalOverflows();
  ASSERT_GT(events, 10u);
  EXPECT_EQ(counted->stats().overflows[static_cast<int>(Reg::X)], 0u);
  const std::string verdict = counted->report().back();
  EXPECT_NE(verdict.find("overflow verdict: " + std::to_string(events) + " overflow(s) in 1 of"), std::string::npos)
      << verdict;

  auto bounded = make(s.model, configFrom(narrowSum + "max_overflows=10\n"));
  auto blow = bounded->advance(200);
  ASSERT_TRUE(blow.has_value());
  EXPECT_NE(blow->what.find("beyond the bound 10 ([fixed] max_overflows"), std::string::npos) << blow->what;
  EXPECT_GT(bounded->stats().totalOverflows(), 10u);
  EXPECT_LT(bounded->stepIndex(), 200);

  ConfigSection bad("fixed", "test.toml");
  ASSERT_TRUE(bad.setFromText("max_overflows", "-5").ok());
  auto refused = DatapathConfig::fromSection(&bad);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("max_overflows"), std::string::npos);
}

TEST(FixedEngine, StateRoundTripsThroughWords) {
  Scenario s = load("cube9.toml");
  auto fx = make(s.model, DatapathConfig{});
  fx->advance(50);
  State a;
  fx->getState(a);
  auto other = make(s.model, DatapathConfig{});
  other->setState(a);
  EXPECT_EQ(other->stateHash(), fx->stateHash());
  other->advance(10);
  fx->advance(10);
  EXPECT_EQ(other->stateHash(), fx->stateHash());
}

TEST(FixedConfig, RejectsUnknownKeysAndBadValuesNamingTheKey) {
  ConfigSection s("fixed", "cube.toml");
  ASSERT_TRUE(s.setFromText("formatz", "[16, 8]").ok());
  auto c = DatapathConfig::fromSection(&s);
  ASSERT_FALSE(c.ok());
  // A value from --set is blamed on --set and its key, not on the file.
  EXPECT_EQ(c.error().message.rfind("--set fixed.formatz", 0), 0u) << c.error().message;

  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"rounding", "\"up\""}, {"formats.nothing", "[16, 8]"}, {"formats.x", "[40, 8]"},
           {"formats.x", "[16]"}, {"r", "0"}, {"class.speed", "[16, 8]"}, {"tem", "\"gpu\""},
           {"formats.len", "[16, 4]"}}) {
    ConfigSection bad("fixed", "f.toml");
    ASSERT_TRUE(bad.setFromText(key, value).ok());
    auto r = DatapathConfig::fromSection(&bad);
    EXPECT_FALSE(r.ok()) << key << "=" << value;
  }
}

TEST(FixedConfig, PrecedenceIsDefaultThenClassThenRegister) {
  const DatapathConfig c = configFrom("format=[18, 10]\nclass.velocity=[18, 12]\nformats.dv=[20, 16]\n");
  EXPECT_EQ(c.format(Reg::X), (Format{18, 10}));
  EXPECT_EQ(c.format(Reg::V), (Format{18, 12}));
  EXPECT_EQ(c.format(Reg::Slip), (Format{18, 12}));
  EXPECT_EQ(c.format(Reg::Dv), (Format{20, 16}));
  EXPECT_EQ(c.format(Reg::Lensq), (Format{32, 20}));
  // toToml() reproduces the configuration.
  ConfigSection back("fixed", "x");
  std::istringstream in(c.toToml());
  std::string line;
  std::getline(in, line);  // [fixed]
  while (std::getline(in, line)) {
    const auto eq = line.find(" = ");
    ASSERT_TRUE(back.setFromText(line.substr(0, eq), line.substr(eq + 3)).ok()) << line;
  }
  auto again = DatapathConfig::fromSection(&back);
  ASSERT_TRUE(again.ok()) << again.error().message;
  EXPECT_EQ(again->formats, c.formats);
}

TEST(FixedTrace, RecordsEveryWordOfEveryStep) {
  Scenario s = load("fig8_single.toml");
  const std::string path = ::testing::TempDir() + "fig8.trace";
  DatapathConfig c;
  c.tracePath = path;
  {
    auto fx = make(s.model, c);
    fx->advance(5);
  }  // the trace is complete when the engine is gone
  std::ifstream in(path);
  ASSERT_TRUE(in.good());
  std::string line;
  int steps = 0, tem = 0, mpm = 0;
  bool ended = false;
  std::vector<std::string> finalX;
  std::getline(in, line);
  EXPECT_EQ(line, "rheo-fixed-trace 1");
  while (std::getline(in, line)) {
    if (line.rfind("step ", 0) == 0) ++steps;
    if (line.rfind("tem ", 0) == 0) ++tem;
    if (line.rfind("mpm ", 0) == 0) ++mpm;
    if (line == "end 5") ended = true;
    if (ended && line.rfind("x 1 ", 0) == 0) finalX.push_back(line);
  }
  EXPECT_EQ(steps, 5);
  EXPECT_EQ(tem, 5);      // one edge
  EXPECT_EQ(mpm, 10);     // two vertices
  ASSERT_TRUE(ended);
  ASSERT_EQ(finalX.size(), 1u);
  // The final words in the trace are the engine's words.
  auto fx = make(s.model, DatapathConfig{});
  fx->advance(5);
  char expected[64];
  std::snprintf(expected, sizeof expected, "x 1 %04llx %04llx %04llx",
                static_cast<unsigned long long>(fx->positionWord(1, 0) & 0xFFFF),
                static_cast<unsigned long long>(fx->positionWord(1, 1) & 0xFFFF),
                static_cast<unsigned long long>(fx->positionWord(1, 2) & 0xFFFF));
  EXPECT_EQ(finalX[0], expected);
}

TEST(FixedTrace, UnwritablePathIsAnError) {
  Scenario s = load("fig8_single.toml");
  DatapathConfig c;
  c.tracePath = "/nonexistent-dir/x.trace";
  auto e = makeFixedEngine(s.model, c);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find("/nonexistent-dir/x.trace"), std::string::npos);
}

}  // namespace
}  // namespace rheo::fixed
