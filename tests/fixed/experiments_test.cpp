// The paper's experiments and the explorer, on the real scenarios: the
// issue's acceptance figures are asserted here (Fig. 8 in full, the others
// on shortened runs), plus the files each writes.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "rheo/paper/experiments.hpp"
#include "rheo/scenario.hpp"

namespace rheo::fixed {
namespace {

std::string tempDir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "rheo_fixed_" + name;
  std::filesystem::remove_all(d);
  return d;
}

TEST(Experiments, BuiltInFig8ScenarioEqualsTheShippedFile) {
  auto builtin = parseScenario(fig8ScenarioText(), "<built-in>");
  auto file = loadScenario(std::string(RHEO_SCENARIO_DIR) + "/fig8_single.toml");
  ASSERT_TRUE(builtin.ok() && file.ok());
  EXPECT_EQ(builtin->steps, file->steps);
  EXPECT_EQ(builtin->model.step, file->model.step);
  EXPECT_EQ(builtin->model.mesh.positions, file->model.mesh.positions);
  EXPECT_EQ(builtin->model.mesh.edges, file->model.mesh.edges);
  EXPECT_EQ(builtin->model.fixed, file->model.fixed);
  EXPECT_EQ(builtin->model.mass, file->model.mass);
  ASSERT_EQ(builtin->model.loads.size(), file->model.loads.size());
  EXPECT_EQ(builtin->model.loads[0].force, file->model.loads[0].force);
  EXPECT_EQ(builtin->model.loads[0].end, file->model.loads[0].end);
  EXPECT_EQ(builtin->model.material, file->model.material);
}

TEST(Experiments, Fig8PlainIsTenTimesWorseAndOptimizedUnderOnePercent) {
  auto s = parseScenario(fig8ScenarioText(), "<built-in>");
  ASSERT_TRUE(s.ok());
  auto base = DatapathConfig::fromSection(&s->section("fixed"));
  ASSERT_TRUE(base.ok());
  const std::string dir = tempDir("fig8");
  auto rep = runFig8(*s, *base, dir);
  ASSERT_TRUE(rep.ok()) << rep.error().message;
  ASSERT_EQ(rep->variants.size(), 3u);
  const Fig8Variant& plain = rep->variants[0];
  const Fig8Variant& opt = rep->variants[1];
  const Fig8Variant& w15 = rep->variants[2];
  EXPECT_EQ(plain.h, 0.0078125);
  EXPECT_EQ(opt.w, 16);
  EXPECT_EQ(w15.w, 15);
  EXPECT_LT(opt.errorPct, 1.0);
  EXPECT_LT(w15.errorPct, 1.0);
  EXPECT_GE(plain.errorPct, 10.0 * opt.errorPct);
  EXPECT_GT(rep->peakDisplacement, 40.0);
  EXPECT_TRUE(std::filesystem::file_size(rep->csvPath) > 2000 * 20);
  EXPECT_TRUE(std::filesystem::file_size(rep->pngPath) > 1000);
}

TEST(Experiments, Fig9BestConfigurationBeatsThePapersAndFits18x18) {
  Scenario s = defaultScenario();
  const DatapathConfig best = explorerBestConfig();
  ASSERT_TRUE(best.validate().ok());
  EXPECT_TRUE(datapathCost(best).fits18x18);
  EXPECT_NE(best.formats, DatapathConfig{}.formats);  // the preset really parsed
  const std::string dir = tempDir("fig9");
  auto rep = runFig9(s, {{"paper", DatapathConfig{}}, {"best", best}}, 2000, 2, dir);
  ASSERT_TRUE(rep.ok()) << rep.error().message;
  ASSERT_EQ(rep->runs.size(), 2u);
  EXPECT_EQ(rep->width, 8.0);
  EXPECT_GT(rep->runs[0].errorPctAtEnd, 0.1);
  EXPECT_LT(rep->runs[1].errorPctAtEnd, 0.05);
  EXPECT_EQ(rep->runs[1].overflows, 0u);
  EXPECT_EQ(rep->times.size(), rep->runs[0].errorPct.size());
  EXPECT_TRUE(std::filesystem::exists(rep->pngPath));
  EXPECT_TRUE(std::filesystem::exists(rep->shapePngPath));
}

TEST(Experiments, ExplorerFindsAParetoFrontAndAnEighteenBitConfiguration) {
  Scenario s = defaultScenario();
  ExploreOptions o;
  o.steps = 300;
  o.quick = true;
  const std::string dir = tempDir("explore");
  auto rep = explore(s, DatapathConfig{}, o, dir);
  ASSERT_TRUE(rep.ok()) << rep.error().message;
  ASSERT_GT(rep->candidates.size(), 10u);
  EXPECT_EQ(rep->candidates[0].label, "paper-Q7.8");
  ASSERT_GE(rep->best18, 0);
  const Candidate& best = rep->candidates[static_cast<std::size_t>(rep->best18)];
  EXPECT_TRUE(best.cost.fits18x18);
  EXPECT_LT(best.errorPct, rep->candidates[0].errorPct);
  int front = 0;
  for (const Candidate& c : rep->candidates) {
    front += c.pareto ? 1 : 0;
    if (!c.pareto || std::isnan(c.errorPct)) continue;
    for (const Candidate& o2 : rep->candidates)  // nothing dominates a front member
      EXPECT_FALSE(o2.errorPct < c.errorPct && o2.cost.registerBits < c.cost.registerBits) << c.label;
  }
  EXPECT_GE(front, 2);
  EXPECT_TRUE(std::filesystem::exists(dir + "/best_fixed.toml"));
  EXPECT_TRUE(std::filesystem::exists(rep->pngPath));
}

TEST(Experiments, FractionBitsFromPeaks) {
  // 0.3 at 20 fraction bits needs 0 integer bits below 1: Q0.17 in 18 bits.
  EXPECT_EQ(fracForPeak(18, static_cast<std::int64_t>(0.3 * (1 << 20)), 20, 0), 18 - 1 + 1);
  EXPECT_EQ(fracForPeak(18, static_cast<std::int64_t>(5.99 * (1 << 20)), 20, 1), 18 - 1 - 3 - 1);
  EXPECT_EQ(fracForPeak(16, 1 << 20, 20, 0), 16 - 1 - 1);  // exactly 1.0 needs one integer bit
}

}  // namespace
}  // namespace rheo::fixed
