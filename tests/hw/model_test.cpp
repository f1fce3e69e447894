// Eq. (10) and (14)-(16) on the paper's objects, per module and averaged.
#include <gtest/gtest.h>

#include <numeric>

#include "rheo/hw/model.hpp"
#include "rheo/hw/search.hpp"
#include "rheo/mesh.hpp"

namespace rheo::hw {
namespace {

Plan planFor(const Mesh& mesh, std::int64_t modules, double clock, PartitionMethod method,
             std::array<int, 3> grid = {0, 0, 0}, Hardware hw = paperHardware()) {
  hw.circuit.modules = modules;
  hw.circuit.clockHz = clock;
  PartitionOptions o;
  o.method = method;
  o.grid = grid;
  auto p = planMesh(mesh, hw, o);
  if (!p) throw std::runtime_error(p.error().message);
  return *p;
}

const Mesh& box() {
  static const Mesh m = makeLattice3D(15, 15, 16, 0.01);
  return m;
}

TEST(RamNeed, Equation10WithThePapersSets) {
  const Hardware hw = paperHardware();
  // 9x9x9: n_mr = 1, n_er = 4 -> one set of 5 edge RAMs: 15 + 15 = 30.
  const RamNeed cube = ramNeed(729, 3672, hw);
  EXPECT_EQ(cube.massRams, 1);
  EXPECT_EQ(cube.edgeRams, 5);
  EXPECT_EQ(cube.brams, 30);
  // 15x15x16: n_mr = 4, n_er = 20: 60 + 60 = 120 of 144.
  EXPECT_EQ(ramNeed(3600, 19531, hw).brams, 120);
  // The edges can force an extra set: 1,000 masses, 5,121 edges -> 2 sets.
  EXPECT_EQ(ramNeed(1000, 5121, hw).brams, 60);
  EXPECT_EQ(ramNeed(1025, 10, hw).brams, 60);
}

TEST(RamNeed, Equation10Exact) {
  Hardware hw = paperHardware();
  hw.circuit.ramLayout = RamLayout::Exact;
  const RamNeed cube = ramNeed(729, 3672, hw);
  EXPECT_EQ(cube.massRams, 1);
  EXPECT_EQ(cube.edgeRams, 4);
  EXPECT_EQ(cube.brams, 15 + 12);
  EXPECT_EQ(ramNeed(3600, 19531, hw).brams, 15 * 4 + 3 * 20);
  EXPECT_EQ(ramNeed(1024, 1024, hw).brams, 18);
  EXPECT_EQ(ramNeed(1025, 1025, hw).brams, 36);
}

TEST(PaperTiming, OneModuleFigures) {
  const Circuit c = paperHardware().circuit;
  const Timing cube = paperTiming(729, 3672, 0, 1, c);
  EXPECT_DOUBLE_EQ(cube.cyclesTem, 3672 + 90);
  EXPECT_DOUBLE_EQ(cube.cyclesMpm, 729 + 8);
  EXPECT_DOUBLE_EQ(cube.cyclesTotal, 4499);
  EXPECT_DOUBLE_EQ(cube.stepTime, 4499 / 33e6);  // 0.1363 ms
  const Timing big = paperTiming(3600, 19531, 0, 1, c);
  EXPECT_DOUBLE_EQ(big.cyclesTotal, 23229);
  EXPECT_NEAR(big.stepTime * 1e3, 0.704, 0.0005);  // the paper's 0.704 ms
  EXPECT_GT(big.maxRate, 1000.0);                  // 1 kHz
}

TEST(PaperTiming, FourModulesAt66MHzPerPartition) {
  const Plan slab = planFor(box(), 4, 66e6, PartitionMethod::Slab, {0, 0, 0});
  EXPECT_EQ(slab.partition, "slab z");
  EXPECT_EQ(slab.edgesCrossing, 1935u);
  EXPECT_DOUBLE_EQ(slab.model.cyclesTotal, (17596.0 + 2 * 1935) / 4 + 90 + 900 + 8);
  EXPECT_NEAR(slab.model.stepTime * 1e3, 0.0964, 0.00005);
  const Plan blocks = planFor(box(), 4, 66e6, PartitionMethod::Block, {2, 2, 1});
  EXPECT_EQ(blocks.edgesCrossing, 1362u);
  EXPECT_NEAR(blocks.model.stepTime * 1e3, 0.0943, 0.00005);
  // Neither reaches the paper's 0.0920 ms; that needs 765 crossing edges.
  EXPECT_GT(slab.model.stepTime, 0.0920e-3);
  EXPECT_GT(blocks.model.stepTime, 0.0920e-3);
  Circuit at66 = paperHardware().circuit;
  at66.clockHz = 66e6;
  EXPECT_DOUBLE_EQ(paperTiming(3600, 19531 - 765, 765, 4, at66).cyclesTotal, 6072.0);  // 0.0920 ms x 66 MHz
}

TEST(Bottleneck, SlowestModuleCarriesItsOwnCrossings) {
  const Plan slab = planFor(box(), 4, 66e6, PartitionMethod::Slab);
  // End slabs: 4,399 internal + 645 crossing; middle slabs: + 1,290.
  ASSERT_EQ(slab.perModule.size(), 4u);
  EXPECT_EQ(slab.perModule[0].cyclesTem, 4399 + 645 + 90);
  EXPECT_EQ(slab.perModule[1].cyclesTem, 4399 + 1290 + 90);
  EXPECT_DOUBLE_EQ(slab.bottleneck.cyclesTotal, 4399 + 1290 + 90 + 900 + 8);
  EXPECT_GT(slab.bottleneck.stepTime, 1e-4);  // misses 10 kHz
  // The per-module clocks add up to eq. (14)'s numerator.
  std::int64_t sum = 0;
  for (const auto& m : slab.perModule) sum += m.cyclesTem - 90;
  EXPECT_EQ(sum, static_cast<std::int64_t>(slab.edgesInternal + 2 * slab.edgesCrossing));
  // One module: both timings are eq. (14)-(16).
  const Plan one = planFor(box(), 1, 33e6, PartitionMethod::Slab);
  EXPECT_DOUBLE_EQ(one.bottleneck.cyclesTotal, one.model.cyclesTotal);
}

TEST(Fit, PaperObjectFitsAndTheNextSizeDoesNot) {
  const Plan one = planFor(box(), 1, 33e6, PartitionMethod::Slab);
  EXPECT_TRUE(one.fit.fits);
  EXPECT_EQ(one.bramTotal, 120);
  EXPECT_EQ(one.fit.modulesPerChip, 4);
  const Plan big = planFor(makeLattice3D(16, 16, 16, 0.01), 1, 33e6, PartitionMethod::Slab);
  EXPECT_FALSE(big.fit.fits);
  EXPECT_EQ(big.bramTotal, 150);  // 22,320 edges need a fifth set
  EXPECT_NE(big.fit.problem.find("needs 150 Block RAMs"), std::string::npos) << big.fit.problem;
  EXPECT_NE(big.fit.problem.find("6 over"), std::string::npos) << big.fit.problem;
}

TEST(Fit, FourModulesOnOneChipAndMoreOnSeveral) {
  const Plan four = planFor(box(), 4, 66e6, PartitionMethod::Slab);
  EXPECT_TRUE(four.fit.fits);
  EXPECT_EQ(four.fit.chips, 1);
  EXPECT_EQ(four.bramPerModule, 30);
  EXPECT_EQ(four.fit.multipliersUsed, 100);
  EXPECT_EQ(four.wiresInterChip, 0);
  for (const auto& l : four.links) EXPECT_FALSE(l.interChip);
  const Plan eight = planFor(box(), 8, 66e6, PartitionMethod::Slab);
  EXPECT_EQ(eight.fit.chips, 2);
  EXPECT_TRUE(eight.fit.fits);
  // Chips first: two z halves meet at one plane of 645 edges; inside each
  // chip the four modules are x slabs (3 x 337 crossing edges < 3 x 645).
  std::int64_t interChipLinks = 0, interChipEdges = 0;
  for (const auto& l : eight.links)
    if (l.interChip) ++interChipLinks, interChipEdges += l.edges;
  EXPECT_EQ(interChipEdges, 645);
  EXPECT_EQ(eight.edgesCrossing, 645u + 2 * 3 * 337);
  EXPECT_GT(eight.wiresInterChip, 0);
  EXPECT_EQ(eight.wiresInterChipNaive, 144 * interChipLinks);
}

TEST(Links, WiresFollowSec61) {
  Hardware hw = paperHardware();
  hw.circuit.modulesPerChip = 1;  // every module its own chip
  const Plan slab = planFor(box(), 4, 66e6, PartitionMethod::Slab, {0, 0, 0}, hw);
  ASSERT_EQ(slab.links.size(), 3u);
  for (const auto& l : slab.links) {
    EXPECT_EQ(l.edges, 645u);
    EXPECT_TRUE(l.interChip);
    // The less busy side of link 0-1 is module 0: 5,044 edge clocks.
    if (l.a == 0) {
      EXPECT_DOUBLE_EQ(l.clocksBetween, 5044.0 / 645);
      EXPECT_EQ(l.wires, static_cast<std::int64_t>(std::ceil(144 / (5044.0 / 645))));
    }
  }
  EXPECT_EQ(slab.fit.chips, 4);
  EXPECT_EQ(slab.wiresInterChipNaive, 3 * 144);
}

TEST(MakePlan, BadHardwareIsAnError) {
  Hardware hw = paperHardware();
  hw.circuit.clockHz = 0;
  PartitionOptions o;
  auto p = planMesh(box(), hw, o);
  ASSERT_FALSE(p);
  EXPECT_NE(p.error().message.find("circuit.clock_hz: must be > 0"), std::string::npos) << p.error().message;
  hw = paperHardware();
  hw.circuit.modules = 0;
  auto q = planMesh(box(), hw, o);
  ASSERT_FALSE(q);
  EXPECT_NE(q.error().message.find("circuit.modules: must be > 0"), std::string::npos) << q.error().message;
}

TEST(MakePlan, ImportedMeshPerPartition) {
  auto mesh = readGmsh(std::string(RHEO_TEST_DATA_DIR) + "/meshes/ellipsoid_fine.msh");
  ASSERT_TRUE(mesh) << mesh.error().message;
  const Plan slab = planFor(*mesh, 4, 66e6, PartitionMethod::Slab);
  EXPECT_EQ(slab.masses, 4870u);
  EXPECT_EQ(slab.edges, mesh->edgeCount());
  if (!metisAvailable()) return;
  const Plan metis = planFor(*mesh, 4, 66e6, PartitionMethod::Metis);
  EXPECT_LT(metis.edgesCrossing, slab.edgesCrossing);
  EXPECT_LT(metis.model.stepTime, slab.model.stepTime);
  EXPECT_LE(metis.imbalance, slab.imbalance);
}

}  // namespace
}  // namespace rheo::hw
