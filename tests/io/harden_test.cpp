// Hostile inputs refused at their one place (issue 12, docs/hardening.md).
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <cmath>

#include <unistd.h>

#include "rheo/config.hpp"
#include "rheo/engine.hpp"
#include "rheo/input_file.hpp"
#include "rheo/memory.hpp"
#include "rheo/mesh.hpp"
#include "rheo/runner.hpp"
#include "rheo/scenario.hpp"
#include "rheo/stability.hpp"

namespace rheo {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("rheo_harden_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

const char* kCube =
    "[object]\nlattice = [3, 3, 3]\n[material]\nk1 = 250.0\nc1 = 20.0\nc2 = 100.0\nmass = 1.0\n"
    "[time]\nstep = 0.001\nsteps = 20\n";

Result<Scenario> parse(const std::string& extra, const std::string& head = "") {
  return parseScenario(head + kCube + extra, "h.toml");
}

TEST(InputFile, RefusesDirectoriesAndMissingFilesInOneLine) {
  const fs::path dir = scratch("dir");
  fs::create_directories(dir);
  auto r = readInputFile(dir.string(), "mesh file");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, dir.string() + ": cannot open mesh file (is a directory)");
  EXPECT_FALSE(readGmsh(dir.string()).ok());
  EXPECT_FALSE(loadScenario(dir.string()).ok());
  EXPECT_FALSE(loadConfigFile(dir.string(), "hw").ok());
  auto missing = readInputFile((dir / "nope.toml").string(), "scenario file");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("No such file"), std::string::npos);
  std::ofstream((dir / "a.txt").string()) << "abc";
  auto ok = readInputFile((dir / "a.txt").string(), "x");
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(*ok, "abc");
  EXPECT_FALSE(checkOutputFile(dir.string(), "--dump-final").ok());
  EXPECT_FALSE(checkOutputFile((dir / "no" / "f.csv").string(), "--dump-final").ok());
  EXPECT_TRUE(checkOutputFile((dir / "f.csv").string(), "--dump-final").ok());
  fs::remove_all(dir);
}

TEST(Memory, LatticeEstimateRefusesWhatCannotFit) {
  const std::vector<int> huge{1000, 1000, 1000};
  EXPECT_GT(latticeMemoryEstimate(huge), 5e11);  // about 700 bytes per vertex
  if (static_cast<double>(availableMemoryBytes()) < latticeMemoryEstimate(huge)) {
    auto m = makeLattice(huge, 1.0);
    ASSERT_FALSE(m.ok());
    EXPECT_NE(m.error().message.find("needs about"), std::string::npos) << m.error().message;
    EXPECT_NE(m.error().message.find("available"), std::string::npos);
  }
  EXPECT_TRUE(checkMemory(1e3, "a little").ok());
  EXPECT_EQ(formatBytes(701e9), "701 GB");
}

TEST(Memory, AHostsCapRefusesWhatTheMachineWouldTake) {
  const std::vector<int> cube{20, 20, 20};
  ASSERT_TRUE(makeLattice(cube, 1.0).ok());
  limitMemory(1'000'000);
  EXPECT_EQ(availableMemoryBytes(), 1'000'000u);
  auto m = makeLattice(cube, 1.0);
  limitMemory(0);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("1 MB available"), std::string::npos) << m.error().message;
  EXPECT_GT(availableMemoryBytes(), 1'000'000u);
}

TEST(Stability, TinyMassGivesARefusingEstimateNotAnOverflow) {
  auto s = parseScenario(std::string(kCube).replace(std::string(kCube).find("mass = 1.0"), 10, "mass = 1e-160"), "t.toml");
  ASSERT_TRUE(s.ok()) << s.error().message;
  const StabilityEstimate e = estimateStability(s->model);
  EXPECT_LT(e.maxStep, 1e-70);  // rate ~ c / m = 1e160 1/s: h = 1 ms must be refused
  EXPECT_GE(e.maxStep, 0.0);
}

TEST(Scenario, DimensionMismatchesAreRefused) {
  auto box = parse("[[fix]]\nbox = [[-0.1, -0.1], [2.1, 0.1]]\n");
  ASSERT_FALSE(box.ok());
  EXPECT_NE(box.error().message.find("the object is 3D"), std::string::npos) << box.error().message;
  auto force = parse("[[load]]\nnodes = [26]\nforce = [1.0, 2.0]\n");
  ASSERT_FALSE(force.ok());
  EXPECT_NE(force.error().message.find("expected 3 components, got 2"), std::string::npos);
  const std::string sheet =
      "[object]\nlattice = [4, 4]\n[material]\nk1 = 1.0\nc1 = 1.0\nc2 = 1.0\nmass = 1.0\n[time]\nstep = 0.001\nsteps = 1\n";
  EXPECT_FALSE(parseScenario(sheet + "[[load]]\nnodes = [15]\nforce = [1.0, 0.0, 5.0]\n", "s.toml").ok());
  EXPECT_TRUE(parseScenario(sheet + "[[load]]\nnodes = [15]\nforce = [1.0, 0.0, 0.0]\n", "s.toml").ok());
  EXPECT_TRUE(parseScenario(sheet + "[[load]]\nnodes = [15]\nforce = [1.0, 0.0]\n", "s.toml").ok());
}

TEST(Scenario, NamesThatWouldEscapeTheOutputFolderAreRefused) {
  for (const char* name : {"../up", "a/b", "", ".hidden", "tab\there"}) {
    auto s = parse("", std::string("[scenario]\nname = \"") + name + "\"\n");
    ASSERT_FALSE(s.ok()) << name;
    EXPECT_NE(s.error().message.find("h.toml:2: key 'scenario.name'"), std::string::npos) << s.error().message;
  }
  EXPECT_TRUE(parse("", "[scenario]\nname = \"cube-3_b.v2\"\n").ok());
  EXPECT_FALSE(parseScenario(kCube, "dir/.toml").ok());  // the name from the file name
}

TEST(Scenario, HugeDurationAndNonFiniteGeometryAreRefused) {
  auto d = parseScenario(std::string(kCube).replace(std::string(kCube).find("steps = 20"), 10, "duration = 1e300"), "d.toml");
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().message.find("key 'time.duration'"), std::string::npos) << d.error().message;
  auto spaced = parseScenario(std::string(kCube).replace(std::string(kCube).find("[material]"), 10, "spacing = 1e300\n[material]"), "p.toml");
  ASSERT_FALSE(spaced.ok());
  EXPECT_NE(spaced.error().message.find("rest length not finite"), std::string::npos) << spaced.error().message;
  auto truss = parseScenario(
      "[object]\npoints = [[0.0, 0.0, 0.0], [nan, 0.0, 0.0]]\nedges = [[0, 1]]\n[material]\nk1 = 1.0\nc1 = 1.0\n"
      "c2 = 1.0\nmass = 1.0\n[time]\nstep = 0.001\nsteps = 1\n",
      "t.toml");
  ASSERT_FALSE(truss.ok());
  EXPECT_NE(truss.error().message.find("non-finite coordinate"), std::string::npos) << truss.error().message;
}

TEST(Config, SetValuesAreBlamedOnSetAndBareWordsAreStrings) {
  ConfigSection s("fixed", "cube.toml");
  ASSERT_TRUE(s.setFromText("rounding", "half_even").ok());
  auto v = s.string("rounding", "");
  ASSERT_TRUE(v.ok());
  EXPECT_EQ(*v, "half_even");
  EXPECT_EQ(s.where("rounding"), "--set fixed.rounding");
  ASSERT_TRUE(s.setFromText("sqrt", "approx", "--engine").ok());
  EXPECT_EQ(s.where("sqrt"), "--engine fixed.sqrt");
  EXPECT_FALSE(s.setFromText("x", "[1, ").ok());
}

TEST(Engines, EveryEngineTableIsCheckedWhicheverEngineRuns) {
  auto s = parse("[fast]\nsqrtt = \"approx\"\n");
  ASSERT_TRUE(s.ok()) << s.error().message;
  auto st = checkEngineSections(s->sections);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("h.toml:12: key 'fast.sqrtt': unknown key"), std::string::npos)
      << st.error().message;
  auto fixed = parse("[fixed]\nrounding = \"sideways\"\n");
  ASSERT_TRUE(fixed.ok());
  EXPECT_FALSE(checkEngineSections(fixed->sections).ok());
  auto good = parse("[fixed]\nrounding = \"half-even\"\n[fast]\nsqrt = \"approx\"\n");
  ASSERT_TRUE(good.ok());
  EXPECT_TRUE(checkEngineSections(good->sections).ok());
}

TEST(Runner, DivergenceBeyondTheBoundEndsTheRun) {
  auto s = parseScenario(
      "[object]\nlattice = [3, 3, 3]\n[material]\nk1 = 250.0\nc1 = 20.0\nc2 = 100.0\nmass = 1.0\n[time]\nstep = 0.1\n"
      "steps = 60\n[[load]]\nnodes = [26]\nforce = [10.0, 0, 0]\n",
      "dv.toml");
  ASSERT_TRUE(s.ok()) << s.error().message;
  RunOptions o;
  o.writeOutput = false;
  auto r = runScenario(*s, o);
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_TRUE(r->blowUp.has_value()) << "h = 0.1 s grows past 1e70 m without reaching inf";
  EXPECT_NE(r->blowUp->what.find("beyond the divergence bound"), std::string::npos) << r->blowUp->what;
  EXPECT_NEAR(r->divergenceBound, 1000 * std::sqrt(12.0), 1e-9);  // 1000 x the 2 m cube's diagonal

  auto poke = parseScenario(kCube + std::string("[[load]]\nnodes = [26]\nforce = [10.0, 0, 0]\n"), "p.toml");
  ASSERT_TRUE(poke.ok());
  o.maxDisplacement = 1e-9;
  auto small = runScenario(*poke, o);
  ASSERT_TRUE(small.ok());
  EXPECT_TRUE(small->blowUp.has_value()) << "a user bound of 1 nm is exceeded by any load";
}

TEST(Runner, AStopRequestIsSeenWithinTheFrameInterval) {
  auto s = parseScenario(std::string(kCube).replace(std::string(kCube).find("steps = 20"), 10, "steps = 100000000"), "s.toml");
  ASSERT_TRUE(s.ok());
  std::atomic<bool> stop{true};  // already set: the run must not step a whole frame interval first
  RunOptions o;
  o.writeOutput = false;
  o.stop = &stop;
  auto r = runScenario(*s, o);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->interrupted);
  EXPECT_LT(r->stepsDone, 1000000);  // the frame interval is 1,000,000 steps
}

TEST(Runner, ForeignOutputFoldersAreRefusedAndStaleTemporariesRemoved) {
  const fs::path dir = scratch("out");
  auto a = parse("", "[scenario]\nname = \"a\"\n");
  auto b = parse("", "[scenario]\nname = \"b\"\n");
  ASSERT_TRUE(a.ok() && b.ok());
  RunOptions o;
  o.outDir = dir.string();
  ASSERT_TRUE(runScenario(*a, o).ok());
  std::ofstream((dir / "frame_000001.vtu.tmp.999.1").string()) << "partial";
  ASSERT_TRUE(runScenario(*a, o).ok()) << "the scenario's own folder is reused";
  EXPECT_FALSE(fs::exists(dir / "frame_000001.vtu.tmp.999.1"));
  auto other = runScenario(*b, o);
  ASSERT_FALSE(other.ok());
  EXPECT_NE(other.error().message.find("holds other files"), std::string::npos) << other.error().message;
  o.dumpFinal = (dir / "missing" / "final.csv").string();
  o.outDir = (dir / "fresh").string();
  auto dump = runScenario(*b, o);
  ASSERT_FALSE(dump.ok());
  EXPECT_FALSE(fs::exists(dir / "fresh")) << "--dump-final is checked before any output is written";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rheo
