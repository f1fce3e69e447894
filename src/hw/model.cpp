// Eq. (10) and (14)-(16) over a partition, per module and averaged, with the
// fit on the device and Sec. 6.1's wiring between modules on different chips.
#include "rheo/hw/model.hpp"

#include <algorithm>
#include <cmath>

namespace rheo::hw {
namespace {

std::int64_t ceilDiv(std::uint64_t x, std::int64_t d) {
  return static_cast<std::int64_t>((x + static_cast<std::uint64_t>(d) - 1) / static_cast<std::uint64_t>(d));
}

std::string percentOver(std::int64_t need, std::int64_t have) {
  const double pct = have > 0 ? 100.0 * static_cast<double>(need - have) / static_cast<double>(have) : 0.0;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%lld over, +%.1f %%", static_cast<long long>(need - have), pct);
  return buf;
}

}  // namespace

RamNeed ramNeed(std::uint64_t masses, std::uint64_t edges, const Hardware& hw) {
  const auto& c = hw.circuit;
  const std::int64_t words = wordsPerRam(hw);
  RamNeed r;
  r.massRams = ceilDiv(masses, words);
  r.edgeRams = ceilDiv(edges, words);
  if (c.ramLayout == RamLayout::Sets) {
    // n_er = ratio n_mr: whole sets, enough for both the masses and the edges.
    r.massRams = std::max(r.massRams, ceilDiv(static_cast<std::uint64_t>(r.edgeRams), c.edgeRamRatio));
    r.edgeRams = c.edgeRamRatio * r.massRams;
  }
  r.brams = c.massWords * r.massRams + c.edgeWords * r.edgeRams;  // (10)
  return r;
}

Timing paperTiming(std::uint64_t masses, std::uint64_t edgesInternal, std::uint64_t edgesCrossing,
                   std::int64_t modules, const Circuit& c) {
  Timing t;
  const double p = static_cast<double>(modules);
  const double crossingCost = 1.0 + static_cast<double>(c.crossingClocks);
  t.cyclesTem = (static_cast<double>(edgesInternal) + crossingCost * static_cast<double>(edgesCrossing)) / p +
                static_cast<double>(c.dTe);                                        // (14)
  t.cyclesMpm = static_cast<double>(masses) / p + static_cast<double>(c.dMm);     // (15)
  t.cyclesTotal = t.cyclesTem + t.cyclesMpm;
  t.stepTime = t.cyclesTotal / c.clockHz;                                          // (16)
  t.maxRate = 1.0 / t.stepTime;
  return t;
}

std::int64_t chipOf(std::int64_t module, std::int64_t modulesPerChip) {
  return modulesPerChip > 0 ? module / modulesPerChip : 0;
}

Result<Plan> makePlan(const Partition& partition, const Hardware& hw) {
  if (auto s = validateHardware(hw); !s) return s.error();
  if (partition.vertexCount() == 0) return Error{"hw plan: the object has no masses"};
  const auto& c = hw.circuit;
  Plan plan;
  plan.modules = partition.parts;
  plan.clockHz = c.clockHz;
  plan.masses = partition.vertexCount();
  plan.edgesInternal = partition.edgesInternal;
  plan.edgesCrossing = partition.edgesCrossing;
  plan.edges = partition.edgeCount();
  plan.partition = partition.description;
  plan.imbalance = partition.imbalance();
  plan.mostNeighbours = partition.mostNeighbours();
  plan.aboveRoutedClock = c.clockHz > c.routedClockHz;
  plan.model = paperTiming(plan.masses, plan.edgesInternal, plan.edgesCrossing, plan.modules, c);

  // Per module: the owner computes a crossing edge (1 clock), the other end
  // waits crossing_clocks for its RAM port.
  Fit& fit = plan.fit;
  fit.modulesPerChip = modulesPerChip(hw);
  const std::int64_t perChip = std::max<std::int64_t>(fit.modulesPerChip, 1);
  fit.chips = (plan.modules + perChip - 1) / perChip;
  std::int64_t slowTem = 0, slowMpm = 0;
  for (std::int64_t g = 0; g < plan.modules; ++g) {
    ModulePlan m;
    m.group = partition.groups[static_cast<std::size_t>(g)];
    m.chip = chipOf(g, perChip);
    const std::int64_t ownedCrossing = m.group.edgesOwned - m.group.edgesInternal;
    const std::int64_t otherCrossing = m.group.edgesCrossing - ownedCrossing;
    m.cyclesTem = m.group.edgesInternal + ownedCrossing + c.crossingClocks * otherCrossing + c.dTe;
    m.cyclesMpm = m.group.masses + c.dMm;
    m.ram = ramNeed(m.group.masses, m.group.edgesOwned, hw);
    slowTem = std::max(slowTem, m.cyclesTem);
    slowMpm = std::max(slowMpm, m.cyclesMpm);
    plan.bramPerModule = std::max(plan.bramPerModule, m.ram.brams);
    plan.bramTotal += m.ram.brams;
    plan.perModule.push_back(m);
  }
  plan.bottleneck.cyclesTem = static_cast<double>(slowTem);
  plan.bottleneck.cyclesMpm = static_cast<double>(slowMpm);
  plan.bottleneck.cyclesTotal = static_cast<double>(slowTem + slowMpm);
  plan.bottleneck.stepTime = plan.bottleneck.cyclesTotal / c.clockHz;
  plan.bottleneck.maxRate = 1.0 / plan.bottleneck.stepTime;

  // Fit, chip by chip; the first shortfall is reported with its size.
  const auto& d = hw.device;
  if (fit.modulesPerChip < 1) {
    fit.fits = false;
    fit.problem = d.name + " cannot hold one Main module (needs " + std::to_string(bramPerSet(hw)) + " Block RAMs, " +
                  std::to_string(c.multipliersPerModule) + " multipliers, " + std::to_string(c.slicesPerModule) +
                  " slices)";
  }
  for (std::int64_t chip = 0; chip < fit.chips; ++chip) {
    std::int64_t bram = 0, count = 0;
    for (const auto& m : plan.perModule)
      if (m.chip == chip) bram += m.ram.brams, ++count;
    fit.bramUsed = std::max(fit.bramUsed, bram);
    fit.multipliersUsed = std::max(fit.multipliersUsed, count * c.multipliersPerModule);
    fit.slicesUsed = std::max(fit.slicesUsed, count * c.slicesPerModule);
    if (!fit.fits) continue;
    const std::string where = fit.chips > 1 ? " on chip " + std::to_string(chip) : "";
    auto over = [&](const char* what, std::int64_t need, std::int64_t have) {
      fit.fits = false;
      fit.problem = "needs " + std::to_string(need) + " " + what + where + ", the " + d.name + " has " +
                    std::to_string(have) + " (" + percentOver(need, have) + ")";
    };
    if (bram > d.bramCount) over("Block RAMs", bram, d.bramCount);
    else if (count * c.multipliersPerModule > d.multipliers) over("multipliers", count * c.multipliersPerModule, d.multipliers);
    else if (count * c.slicesPerModule > d.slices) over("slices", count * c.slicesPerModule, d.slices);
    else if (count * c.flipFlopsPerModule > d.flipFlops) over("flip-flops", count * c.flipFlopsPerModule, d.flipFlops);
  }
  const std::uint64_t indexLimit = std::uint64_t{1} << c.wordBits;
  if (fit.fits && partition.largestGroup() > indexLimit) {
    fit.fits = false;
    fit.problem = "a module holds " + std::to_string(partition.largestGroup()) + " masses, more than " +
                  std::to_string(c.wordBits) + "-bit indices address (" + std::to_string(indexLimit) + ")";
  }

  // Sec. 6.1: a crossing edge sends transfer_words words between the two
  // modules; spread over the less busy module's edge clocks, that needs
  // ceil(bits / clocks between transfers) wires.
  const double bits = static_cast<double>(c.transferWords * c.wordBits);
  for (const auto& pair : partition.pairs) {
    Link link{pair.a, pair.b, pair.edges};
    const auto& ma = plan.perModule[pair.a];
    const auto& mb = plan.perModule[pair.b];
    link.interChip = ma.chip != mb.chip;
    const double clocks = static_cast<double>(std::min(ma.cyclesTem, mb.cyclesTem) - c.dTe);
    link.clocksBetween = clocks / pair.edges;
    link.share = pair.edges / clocks;
    link.wires = static_cast<std::int64_t>(std::min(bits, std::ceil(bits / link.clocksBetween)));
    if (link.interChip) {
      plan.wiresInterChip += link.wires;
      plan.wiresInterChipNaive += static_cast<std::int64_t>(bits);
    }
    plan.links.push_back(link);
  }
  return plan;
}

}  // namespace rheo::hw
