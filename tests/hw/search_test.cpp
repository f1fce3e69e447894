// "How big at what rate": the searches against brute force and the paper's
// own statements; the Sec. 6 report's figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "rheo/hw/report.hpp"
#include "rheo/paper/timing.hpp"
#include "rheo/hw/search.hpp"
#include "rheo/mesh.hpp"

namespace rheo::hw {
namespace {

TEST(LargestLattice, MatchesBruteForceOnOneModule) {
  // One module, one set of RAM (30 Block RAMs): <= 1,024 masses, <= 5,120
  // edges; at 20 kHz and 33 MHz the step has 1,650 clocks.
  Hardware hw = paperHardware();
  hw.device.bramCount = 30;
  const double rate = 20000;
  auto r = largestLattice(rate, hw, TimingKind::Model, 2.0);
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_TRUE(r->box.has_value());
  std::uint64_t bestMasses = 0, bestEdges = 0;
  int bestCube = 0;
  for (int x = 2; x <= 40; ++x)
    for (int y = x; y <= 40; ++y)
      for (int z = y; z <= 40 && z <= 2 * x; ++z) {
        if (x * y * z > 1024) break;
        const Mesh m = makeLattice3D(x, y, z, 1.0);
        const std::uint64_t n = m.vertexCount(), e = m.edgeCount();
        const double clocks = static_cast<double>(n + e + 98);
        if (n > 1024 || e > 5120 || clocks > 33e6 / rate) continue;
        if (n > bestMasses || (n == bestMasses && e > bestEdges)) bestMasses = n, bestEdges = e;
        if (x == y && y == z) bestCube = std::max(bestCube, x);
      }
  EXPECT_EQ(r->box->plan.masses, bestMasses);
  EXPECT_EQ(r->box->plan.edges, bestEdges);
  ASSERT_TRUE(r->cube.has_value());
  EXPECT_EQ(r->cube->shape.nx, bestCube);
  EXPECT_TRUE(r->box->plan.fit.fits);
  EXPECT_LE(r->box->plan.model.stepTime * rate, 1.0);
}

TEST(LargestLattice, ThePapersLimitsAdmitMoreThan15x15x16) {
  Hardware hw = paperHardware();  // 1 module, 33 MHz
  auto r = largestLattice(1000, hw, TimingKind::Model, 2.0);
  ASSERT_TRUE(r && r->box && r->cube);
  EXPECT_GT(r->box->plan.masses, 3600u);
  EXPECT_LE(r->box->plan.edges, 20480u);
  EXPECT_EQ(r->cube->shape.nx, 15);  // 16^3 needs 22,320 edges: a fifth set
}

TEST(LargestLattice, FourModulesAt10kHzHoldThePapersObject) {
  Hardware hw = paperHardware();
  hw.circuit.modules = 4;
  hw.circuit.clockHz = 66e6;
  auto model = largestLattice(10000, hw, TimingKind::Model);
  auto slow = largestLattice(10000, hw, TimingKind::Bottleneck);
  ASSERT_TRUE(model && slow && model->box && slow->box);
  EXPECT_GE(model->box->plan.masses, 3600u);
  // The slowest-module timing is never more generous than eq. (14)-(16).
  EXPECT_LE(slow->box->plan.masses, model->box->plan.masses);
  EXPECT_LE(slow->box->plan.bottleneck.stepTime, 1e-4 * (1 + 1e-12));
}

TEST(LargestLattice, BadRate) {
  EXPECT_FALSE(largestLattice(0, paperHardware(), TimingKind::Model));
  EXPECT_FALSE(largestLattice(-5, paperHardware(), TimingKind::Model));
  EXPECT_FALSE(largestLattice(1000, paperHardware(), TimingKind::Model, 0.5));
}

TEST(ChipsNeeded, FewestChipsThatReachTheRate) {
  const Mesh box = makeLattice3D(15, 15, 16, 0.01);
  Hardware hw = paperHardware();
  hw.circuit.clockHz = 66e6;
  PartitionOptions o;
  o.method = PartitionMethod::Slab;
  auto one = chipsNeeded(box, 10000, hw, o, TimingKind::Model);
  ASSERT_TRUE(one) << one.error().message;
  EXPECT_EQ(one->chips, 1);
  EXPECT_EQ(one->modules, 4);
  auto fast = chipsNeeded(box, 40000, hw, o, TimingKind::Model);
  ASSERT_TRUE(fast) << fast.error().message;
  EXPECT_GT(fast->chips, 1);
  EXPECT_LE(fast->plan.model.stepTime * 40000, 1.0);
  EXPECT_TRUE(fast->plan.fit.fits);
  // One chip fewer misses.
  Hardware fewer = hw;
  fewer.circuit.modules = (fast->chips - 1) * 4;
  auto below = planMesh(box, fewer, o);
  ASSERT_TRUE(below);
  EXPECT_GT(below->model.stepTime * 40000, 1.0);
}

TEST(ChipsNeeded, UnreachableRateSaysWhy) {
  const Mesh box = makeLattice3D(9, 9, 9, 0.01);
  PartitionOptions o;
  auto r = chipsNeeded(box, 1e6, paperHardware(), o, TimingKind::Model);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("latencies alone (98 clocks)"), std::string::npos) << r.error().message;
  EXPECT_FALSE(chipsNeeded(box, 0, paperHardware(), o, TimingKind::Model));
}

TEST(PaperReport, FiguresAndFindings) {
  auto r = paperTiming(paperHardware());
  ASSERT_TRUE(r) << r.error().message;
  auto find = [&](const std::string& topic, const std::string& quantity, const std::string& partition) {
    for (const auto& f : r->figures)
      if (f.topic == topic && f.quantity == quantity && f.partition == partition) return f;
    ADD_FAILURE() << "no figure " << topic << " / " << quantity << " / " << partition;
    return PaperFigure{};
  };
  EXPECT_DOUBLE_EQ(find("9x9x9, 1 module, 33 MHz", "clocks per step", "single").model, 4499);
  EXPECT_DOUBLE_EQ(find("15x15x16, 1 module, 33 MHz", "clocks per step", "single").model, 23229);
  EXPECT_NEAR(find("15x15x16, 1 module, 33 MHz", "step time", "single").model, 0.704, 0.0005);
  EXPECT_DOUBLE_EQ(find("15x15x16, 4 modules, 66 MHz", "crossing edges n_et", "slab z").model, 1935);
  EXPECT_DOUBLE_EQ(find("15x15x16, 4 modules, 66 MHz", "crossing edges n_et", "block 2x2x1").model, 1362);
  EXPECT_NEAR(find("15x15x16, 4 modules, 66 MHz", "crossing edges that give 0.0920 ms", "").model, 765, 1e-6);
  EXPECT_DOUBLE_EQ(find("15x15x16 block among tiled neighbours", "crossing edges per z face", "").model, 645);
  EXPECT_DOUBLE_EQ(find("15x15x16 block among tiled neighbours", "wires per face, z", "").model, 5);
  EXPECT_DOUBLE_EQ(find("XC2V6000 and the Main module", "Main modules per chip", "").model, 4);
  EXPECT_NEAR(find("XC2V6000 and the Main module", "RAM bandwidth at 33 MHz", "").model, 1.98, 0.005);
  EXPECT_GE(r->findings.size(), 7u);
  const std::string md = paperTimingMarkdown(*r);
  EXPECT_NE(md.find("| 9x9x9, 1 module, 33 MHz | clocks per step | single | - | 4499 |"), std::string::npos);
  EXPECT_NE(paperTimingJson(*r).find("\"findings\""), std::string::npos);
}

}  // namespace
}  // namespace rheo::hw
