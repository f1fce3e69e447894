// P_M parallel Main modules (rtl/rheo_multi_top.v, docs/rtl.md "Parallel Main
// modules"): the host's slot programs (src/rtl_engine/schedule.cpp) checked
// against the partition's counts, and whole runs of the partitioned circuit
// compared word for word with the (unpartitioned) fixed engine, with the
// measured clocks per step against the planner's slowest module
// (hw::makePlan(...).bottleneck) for the same partition.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "rheo/fixed/engine.hpp"
#include "rheo/hw/device.hpp"
#include "rheo/hw/model.hpp"
#include "rheo/partition.hpp"
#include "rheo/scenario.hpp"
#include "rtl_engine/rtl_engine.hpp"
#include "rtl_engine/schedule.hpp"

namespace {

using rheo::rtl::Schedule;
using rheo::rtl::SlotKind;

rheo::Scenario load(const std::string& file) {
  auto sc = rheo::loadScenario(std::string(RHEO_SCENARIO_DIR) + "/" + file);
  EXPECT_TRUE(sc.ok()) << sc.error().message;
  return std::move(*sc);
}

rheo::Partition partition(const rheo::Model& m, int parts, rheo::PartitionMethod method, int axis,
                          std::array<int, 3> grid = {0, 0, 0}) {
  rheo::PartitionOptions o;
  o.method = method;
  o.parts = parts;
  o.axis = axis;
  o.grid = grid;
  auto p = rheo::partitionMesh(m.mesh, o);
  EXPECT_TRUE(p.ok()) << p.error().message;
  return std::move(*p);
}

rheo::Partition zSlabs(const rheo::Model& m, int parts) { return partition(m, parts, rheo::PartitionMethod::Slab, 2); }

// The planner's slowest-module clocks per step for this partition (paper's circuit).
std::int64_t plannerBottleneck(const rheo::Partition& p) {
  auto plan = rheo::hw::makePlan(p, rheo::hw::paperHardware());
  EXPECT_TRUE(plan.ok()) << plan.error().message;
  return static_cast<std::int64_t>(plan->bottleneck.cyclesTotal);
}

// Every edge is computed exactly once, by its start vertex's module; each
// crossing edge's Cross slot meets a Serve slot of the same edge in the same
// slot of the end vertex's module; each module is busy n_es,g + n_et,g slots.
void checkSchedule(const rheo::Model& m, const rheo::Partition& p, const Schedule& s) {
  const auto& edges = m.mesh.edges;
  std::vector<int> computed(edges.size(), 0), served(edges.size(), 0);
  ASSERT_EQ(s.slots.size(), static_cast<std::size_t>(p.parts));
  for (int g = 0; g < p.parts; ++g) {
    ASSERT_EQ(s.slots[g].size(), s.slotsPerStep);
    std::uint32_t busy = 0;
    for (std::size_t t = 0; t < s.slotsPerStep; ++t) {
      const auto& sl = s.slots[g][t];
      if (sl.kind == SlotKind::Idle) continue;
      ++busy;
      const auto& e = edges[static_cast<std::size_t>(sl.edge)];
      if (sl.kind == SlotKind::Edge || sl.kind == SlotKind::Cross) {
        ++computed[sl.edge];
        EXPECT_EQ(p.group[e.a], static_cast<std::uint32_t>(g));
        EXPECT_EQ(s.address[e.a], sl.a);
        EXPECT_EQ(s.edgeModule[sl.edge], static_cast<std::uint32_t>(g));
        EXPECT_EQ(s.edgeSlot[sl.edge], t);
      }
      if (sl.kind == SlotKind::Edge) {
        EXPECT_EQ(p.group[e.b], static_cast<std::uint32_t>(g));
      }
      if (sl.kind == SlotKind::Cross) {
        EXPECT_EQ(p.group[e.b], sl.src);
        const auto& other = s.slots[sl.src][t];
        EXPECT_EQ(other.kind, SlotKind::Serve);
        EXPECT_EQ(other.edge, sl.edge);
        EXPECT_EQ(other.src, static_cast<std::uint32_t>(g));
      }
      if (sl.kind == SlotKind::Serve) {
        ++served[sl.edge];
        EXPECT_EQ(p.group[e.b], static_cast<std::uint32_t>(g));
        EXPECT_EQ(s.address[e.b], sl.b);
      }
    }
    EXPECT_EQ(busy, s.busy[g]);
    EXPECT_EQ(busy, p.groups[g].edgesInternal + p.groups[g].edgesCrossing) << "module " << g;
    EXPECT_EQ(s.masses[g], p.groups[g].masses);
  }
  for (std::size_t k = 0; k < edges.size(); ++k) {
    EXPECT_EQ(computed[k], 1) << "edge " << k;
    EXPECT_EQ(served[k], p.group[edges[k].a] != p.group[edges[k].b] ? 1 : 0) << "edge " << k;
  }
  EXPECT_GE(s.slotsPerStep, s.lowerBound);
}

TEST(RtlMultiSchedule, ZSlabsOfCube9MeetTheSlowestModule) {
  const rheo::Scenario sc = load("cube9.toml");
  for (int parts : {1, 2, 3, 4, 9}) {
    const rheo::Partition p = zSlabs(sc.model, parts);
    const Schedule s = rheo::rtl::makeSchedule(sc.model.mesh.edges, p);
    checkSchedule(sc.model, p, s);
    EXPECT_EQ(s.slotsPerStep, s.lowerBound) << parts << " slabs";
    // slots + d_te + largest group + d_mm is the planner's slowest module.
    const rheo::hw::Circuit c = rheo::hw::paperHardware().circuit;
    EXPECT_EQ(static_cast<std::int64_t>(s.slotsPerStep + s.largestGroup) + c.dTe + c.dMm, plannerBottleneck(p))
        << parts << " slabs";
  }
}

TEST(RtlMultiSchedule, BlocksAndMetisAreValidPrograms) {
  const rheo::Scenario sc = load("cube9.toml");
  std::vector<rheo::Partition> ps;
  ps.push_back(partition(sc.model, 4, rheo::PartitionMethod::Block, -1, {2, 2, 1}));
  ps.push_back(partition(sc.model, 8, rheo::PartitionMethod::Block, -1, {2, 2, 2}));
  if (rheo::metisAvailable()) ps.push_back(partition(sc.model, 4, rheo::PartitionMethod::Metis, -1));
  for (const auto& p : ps) {
    const Schedule s = rheo::rtl::makeSchedule(sc.model.mesh.edges, p);
    checkSchedule(sc.model, p, s);
    std::printf("  %s: slots %u, lower bound %u\n", p.description.c_str(), s.slotsPerStep, s.lowerBound);
  }
}

struct Outcome {
  std::uint64_t words = 0, mismatches = 0;
  std::int64_t firstBadStep = -1, cycles = 0, maxDeltaX = 0, maxDeltaV = 0;
  std::uint64_t xMoved = 0;
};

// The fixed engine (one thread, unpartitioned) against the circuit with the
// partition's P_M modules: every x, v, u word after every step.
Outcome runPartitioned(const rheo::Model& model, const rheo::Partition& p, std::int64_t steps) {
  const rheo::fixed::DatapathConfig config;
  auto fx = rheo::fixed::makeFixedEngine(model, config, rheo::fixed::FixedEngineOptions{1, false});
  auto rt = rheo::rtl::makeRtlMultiEngine(model, config, p);
  EXPECT_TRUE(fx.ok()) << (fx ? "" : fx.error().message);
  EXPECT_TRUE(rt.ok()) << (rt ? "" : rt.error().message);
  Outcome o;
  if (!fx || !rt) return o;
  auto& f = **fx;
  auto& r = **rt;
  EXPECT_EQ(r.build().modules, p.parts);
  const std::size_t nm = model.vertexCount(), ne = model.edgeCount();
  std::vector<std::int64_t> x0(nm * 3);
  for (std::size_t i = 0; i < nm; ++i)
    for (int c = 0; c < 3; ++c) x0[3 * i + c] = f.positionWord(i, c);
  for (std::int64_t s = 0; s < steps; ++s) {
    f.advance(1);
    r.advance(1);
    std::uint64_t bad = 0;
    for (std::size_t i = 0; i < nm; ++i) {
      for (int c = 0; c < 3; ++c) {
        const std::int64_t x = f.positionWord(i, c), v = f.velocityWord(i, c);
        bad += x != r.positionWord(i, c) ? 1 : 0;
        bad += v != r.velocityWord(i, c) ? 1 : 0;
        o.words += 2;
        o.maxDeltaX = std::max(o.maxDeltaX, std::abs(x - x0[3 * i + c]));
        o.maxDeltaV = std::max(o.maxDeltaV, std::abs(v));
      }
    }
    for (std::size_t k = 0; k < ne; ++k) bad += f.voigtWord(k) != r.voigtWord(k) ? 1 : 0;
    o.words += ne;
    if (bad != 0 && o.firstBadStep < 0) o.firstBadStep = s;
    o.mismatches += bad;
    if (s == 0) o.cycles = r.cyclesLastStep();
    EXPECT_EQ(r.cyclesLastStep(), o.cycles) << "clocks per step vary at step " << s;
  }
  EXPECT_EQ(f.stateHash(), r.stateHash());
  for (std::size_t i = 0; i < nm; ++i)
    for (int c = 0; c < 3; ++c) o.xMoved += x0[3 * i + c] != f.positionWord(i, c) ? 1 : 0;
  const Schedule* sch = r.schedule();
  EXPECT_NE(sch, nullptr);
  if (sch != nullptr) {
    // The controller's count: slots + d_te + largest group + d_mm, which for
    // these partitions is the planner's slowest module.
    EXPECT_EQ(o.cycles,
              static_cast<std::int64_t>(sch->slotsPerStep + sch->largestGroup) + r.build().dTe + r.build().dMm);
    EXPECT_EQ(o.cycles, plannerBottleneck(p));
  }
  auto plan = rheo::hw::makePlan(p, rheo::hw::paperHardware());
  std::printf(
      "  P_M %d, %s, %llu crossing edges: %llu words, %llu mismatches, %lld clocks/step (planner slowest "
      "module %g, eq. (14)-(16) %g), x words moved %llu, max |dx| %lld LSB, max |v| %lld LSB\n",
      p.parts, p.description.c_str(), static_cast<unsigned long long>(p.edgesCrossing),
      static_cast<unsigned long long>(o.words), static_cast<unsigned long long>(o.mismatches),
      static_cast<long long>(o.cycles), plan ? plan->bottleneck.cyclesTotal : -1.0,
      plan ? plan->model.cyclesTotal : -1.0, static_cast<unsigned long long>(o.xMoved),
      static_cast<long long>(o.maxDeltaX), static_cast<long long>(o.maxDeltaV));
  return o;
}

rheo::Scenario pokeScaled(const std::string& force) {
  std::ifstream in(std::string(RHEO_SCENARIO_DIR) + "/poke.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string t = text.str();
  const std::string key = "total_force = [0.0, 0.0, -270.0]";
  const auto at = t.find(key);
  EXPECT_NE(at, std::string::npos);
  if (at != std::string::npos) t.replace(at, key.size(), "total_force = [0.0, 0.0, " + force + "]");
  const std::string path = ::testing::TempDir() + "/rheo_rtl_multi_poke_" + force + ".toml";
  std::ofstream(path) << t;
  auto sc = rheo::loadScenario(path);
  EXPECT_TRUE(sc.ok()) << sc.error().message;
  std::filesystem::remove(path);
  return std::move(*sc);
}

// rheo_multi_top at its default P_M = 1 is rheo_top's circuit: the same
// words and the same 4,499 clocks per step on cube9.
TEST(RtlMultiSingle, OneModuleIsRheoTop) {
  const rheo::Scenario sc = load("cube9.toml");
  const rheo::Partition p = zSlabs(sc.model, 1);
  ASSERT_EQ(p.edgesCrossing, 0u);
  const Outcome o = runPartitioned(sc.model, p, 200);
  EXPECT_EQ(o.mismatches, 0u) << "first mismatch at step " << o.firstBadStep;
  EXPECT_GT(o.maxDeltaV, 0);
  EXPECT_EQ(o.cycles, 4499);
}

class RtlMulti : public ::testing::TestWithParam<int> {};

TEST_P(RtlMulti, Cube9ZSlabsEveryWordEqualsFixedEngine) {
  const rheo::Scenario sc = load("cube9.toml");
  const rheo::Partition p = zSlabs(sc.model, GetParam());
  ASSERT_GT(p.edgesCrossing, 0u);
  const Outcome o = runPartitioned(sc.model, p, 200);
  EXPECT_EQ(o.mismatches, 0u) << "first mismatch at step " << o.firstBadStep;
  EXPECT_GT(o.maxDeltaV, 0);
}

TEST_P(RtlMulti, HardPokeZSlabsMovesEveryLayerAndEqualsFixedEngine) {
  const rheo::Scenario sc = pokeScaled("-27000.0");
  const rheo::Partition p = zSlabs(sc.model, GetParam());
  ASSERT_GT(p.edgesCrossing, 0u);
  // P_M = 2 for the bench's 1,200 steps; P_M = 4 (four modules make each
  // simulated clock dearer) for 600, when 866 position words have moved.
  const Outcome o = runPartitioned(sc.model, p, GetParam() == 2 ? 1200 : 600);
  EXPECT_EQ(o.mismatches, 0u) << "first mismatch at step " << o.firstBadStep;
  EXPECT_GT(o.maxDeltaX, 256);  // more than 1 m
  EXPECT_GT(o.xMoved, sc.model.vertexCount() / 4);
}

INSTANTIATE_TEST_SUITE_P(Modules, RtlMulti, ::testing::Values(2, 4),
                         [](const ::testing::TestParamInfo<int>& i) { return "P" + std::to_string(i.param); });

// The paper's four-module object (Sec. 6): the 15x15x16 lattice of cube9's
// material, on 4 z slabs of 900 masses. docs/hardware-planner.md gives its
// slowest module as c_te 5,779 + c_mm 908 (0.1013 ms at 66 MHz).
TEST(RtlMultiPaper, Box15x15x16OnFourZSlabsEqualsFixedEngine) {
  std::ifstream in(std::string(RHEO_SCENARIO_DIR) + "/cube9.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string t = text.str();
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"lattice = [9, 9, 9]", "lattice = [15, 15, 16]"},
                                 {"[8.1, 8.1, 0.1]", "[14.1, 14.1, 0.1]"}}) {
    const auto at = t.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    t.replace(at, from.size(), to);
  }
  const std::string path = ::testing::TempDir() + "/rheo_rtl_multi_box15.toml";
  std::ofstream(path) << t;
  auto sc = rheo::loadScenario(path);
  std::filesystem::remove(path);
  ASSERT_TRUE(sc.ok()) << sc.error().message;
  ASSERT_EQ(sc->model.vertexCount(), 3600u);
  ASSERT_EQ(sc->model.edgeCount(), 19531u);
  const rheo::Partition p = zSlabs(sc->model, 4);
  EXPECT_EQ(p.edgesCrossing, 1935u);
  const Outcome o = runPartitioned(sc->model, p, 10);
  EXPECT_EQ(o.mismatches, 0u) << "first mismatch at step " << o.firstBadStep;
  EXPECT_GT(o.maxDeltaV, 0);
  EXPECT_EQ(o.cycles, 5779 + 908);
}

// Other partitions, where modules have up to three neighbours: the final
// state (every x, v, u word, hashed) equals the fixed engine's after 600
// steps of the hard poke, and the clocks are the planner's slowest module.
void checkByHash(const rheo::Model& model, const rheo::Partition& p) {
  const rheo::fixed::DatapathConfig config;
  auto fx = rheo::fixed::makeFixedEngine(model, config, rheo::fixed::FixedEngineOptions{1, false});
  auto rt = rheo::rtl::makeRtlMultiEngine(model, config, p);
  ASSERT_TRUE(fx.ok() && rt.ok());
  (*fx)->advance(600);
  (*rt)->advance(600);
  EXPECT_EQ((*fx)->stateHash(), (*rt)->stateHash());
  std::uint64_t moved = 0;
  const auto xf = config.format(rheo::fixed::Reg::X);
  for (std::size_t i = 0; i < model.vertexCount(); ++i)
    moved += (*rt)->positionWord(i, 2) != rheo::fixed::fromDouble(model.mesh.positions[i][2], xf, config.inputRounding)
                 ? 1
                 : 0;
  EXPECT_GT(moved, 0u);
  const Schedule* s = (*rt)->schedule();
  ASSERT_NE(s, nullptr);
  EXPECT_EQ((*rt)->cyclesLastStep(),
            static_cast<std::int64_t>(s->slotsPerStep + s->largestGroup) + (*rt)->build().dTe + (*rt)->build().dMm);
  EXPECT_EQ(s->slotsPerStep, s->lowerBound);
  EXPECT_EQ((*rt)->cyclesLastStep(), plannerBottleneck(p));
  std::printf(
      "  %s, %llu crossing edges, %zu module pairs: %lld clocks/step, slots %u (lower bound %u), planner "
      "slowest module %lld, z words moved %llu\n",
      p.description.c_str(), static_cast<unsigned long long>(p.edgesCrossing), p.pairs.size(),
      static_cast<long long>((*rt)->cyclesLastStep()), s->slotsPerStep, s->lowerBound,
      static_cast<long long>(plannerBottleneck(p)), static_cast<unsigned long long>(moved));
}

TEST(RtlMultiOther, HardPokeBlocks2x2EqualsFixedEngine) {
  const rheo::Scenario sc = pokeScaled("-27000.0");
  checkByHash(sc.model, partition(sc.model, 4, rheo::PartitionMethod::Block, -1, {2, 2, 1}));
}

TEST(RtlMultiOther, HardPokeMetisEqualsFixedEngine) {
  if (!rheo::metisAvailable()) GTEST_SKIP() << "built without METIS";
  const rheo::Scenario sc = pokeScaled("-27000.0");
  checkByHash(sc.model, partition(sc.model, 4, rheo::PartitionMethod::Metis, -1));
}

// Not a lattice: the Gmsh ellipsoid of liver_poke (488 masses, 2,620
// edges), slabs by coordinates on 2 modules and METIS on 4, every word of
// 100 steps. At this millimetre scale liver_poke's 4 N moves no Q7.8 word
// (an LSB is 3.9 mm), so the load is 100 times that.
TEST(RtlMultiOther, GmshMeshSlabsAndMetisEveryWordEqualsFixedEngine) {
  std::ifstream in(std::string(RHEO_SCENARIO_DIR) + "/liver_poke.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string t = text.str();
  const std::string key = "total_force = [0.0, 0.0, -4.0]";
  const auto at = t.find(key);
  ASSERT_NE(at, std::string::npos);
  t.replace(at, key.size(), "total_force = [0.0, 0.0, FORCE]");
  const std::string mesh = "../tests/data/meshes/";
  const auto m = t.find(mesh);
  ASSERT_NE(m, std::string::npos);
  t.replace(m, mesh.size(), std::string(RHEO_SCENARIO_DIR) + "/../tests/data/meshes/");
  t.replace(t.find("FORCE"), 5, "-400.0");
  const std::string path = ::testing::TempDir() + "/rheo_rtl_multi_liver.toml";
  std::ofstream(path) << t;
  auto loaded = rheo::loadScenario(path);
  std::filesystem::remove(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const rheo::Scenario& sc = *loaded;
  ASSERT_FALSE(sc.model.mesh.lattice.has_value());
  std::vector<rheo::Partition> ps;
  ps.push_back(partition(sc.model, 2, rheo::PartitionMethod::Slab, -1));
  if (rheo::metisAvailable()) ps.push_back(partition(sc.model, 4, rheo::PartitionMethod::Metis, -1));
  for (const auto& p : ps) {
    const Outcome o = runPartitioned(sc.model, p, 100);
    EXPECT_EQ(o.mismatches, 0u) << p.description << ": first mismatch at step " << o.firstBadStep;
    EXPECT_GT(o.maxDeltaV, 0);
    EXPECT_GT(o.xMoved, 0u);
  }
}

TEST(RtlMultiErrors, RejectsMissingModuleCountsAndOtherDatapaths) {
  const rheo::Scenario sc = load("cube9.toml");
  auto three = rheo::rtl::makeRtlMultiEngine(sc.model, rheo::fixed::DatapathConfig{}, zSlabs(sc.model, 3));
  ASSERT_FALSE(three.ok());
  EXPECT_NE(three.error().message.find("no build with 3 Main modules"), std::string::npos) << three.error().message;
  // Saturating sums depend on their order, which partitioning changes: the
  // multi-module builds are wrap only.
  rheo::fixed::DatapathConfig sat;
  for (auto& f : sat.formats) f.overflow = rheo::fixed::Overflow::Saturate;
  auto s = rheo::rtl::makeRtlMultiEngine(sc.model, sat, zSlabs(sc.model, 2));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("saturate"), std::string::npos) << s.error().message;
}

}  // namespace
