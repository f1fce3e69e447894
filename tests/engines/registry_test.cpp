// The engine registry: names, errors and which scenario table an engine reads.
#include <gtest/gtest.h>

#include "rheo/engine.hpp"
#include "rheo/mesh.hpp"
#include "rheo/runner.hpp"
#include "rheo/scenario.hpp"

namespace rheo {
namespace {

// Records the tables it was given, then refuses to run.
std::string gSeen;

Result<std::unique_ptr<Engine>> recordingFactory(const Model&, const EngineConfig& c) {
  gSeen = c.section ? c.section->name() : "none";
  if (c.find("fixed")) gSeen += "+fixed";
  return Error{"recording engine does not run"};
}

TEST(Registry, EngineReadsItsRegisteredSection) {
  registerEngine("test_alias", "reads [fast]", recordingFactory, "fast");
  registerEngine("test_plain", "reads its own table", recordingFactory);
  EXPECT_EQ(engineSection("test_alias"), "fast");
  EXPECT_EQ(engineSection("test_plain"), "test_plain");
  auto s = parseScenario(std::string(defaultScenarioText()) + "\n[fast]\nx = 1\n[fixed]\ny = 2\n", "t.toml");
  ASSERT_TRUE(s) << s.error().message;
  RunOptions o;
  o.writeOutput = false;
  o.engine = "test_alias";
  auto r = runScenario(*s, o);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "recording engine does not run");
  EXPECT_EQ(gSeen, "fast+fixed");
  o.engine = "test_plain";
  EXPECT_FALSE(runScenario(*s, o));
  EXPECT_EQ(gSeen, "none+fixed");
}

TEST(Registry, HybridReadsTheFixedTable) {
  EXPECT_EQ(engineSection("hybrid"), "fixed");
  EXPECT_EQ(engineSection("fixed"), "fixed");
  EXPECT_EQ(engineSection("reference"), "reference");
}

TEST(Registry, UnknownEngineListsKnownOnes) {
  const Model model = makeModel(makeLattice3D(2, 2, 2, 1.0), Material{}, 1.0);
  auto e = createEngine("warp", model, EngineConfig{});
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("unknown engine 'warp' (known: "), std::string::npos);
  EXPECT_NE(e.error().message.find("reference"), std::string::npos);
}

}  // namespace
}  // namespace rheo
