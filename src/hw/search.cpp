// Searches over lattice sizes and chip counts, each candidate planned with
// the same model as `rheo hw plan`.
#include "rheo/hw/search.hpp"

#include <algorithm>
#include <cmath>

namespace rheo::hw {
namespace {

bool reaches(const Plan& plan, TimingKind kind, double rateHz) {
  return timingOf(plan, kind).stepTime * rateHz <= 1.0 + 1e-12;
}

std::string seconds(double s) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6g ms", s * 1e3);
  return buf;
}

std::string hertz(double f) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6g Hz", f);
  return buf;
}

/// A candidate shape's outcome: no grid of P blocks fits its layers, it
/// misses (rate or memory), or it works with this plan.
struct Outcome {
  enum { TooSmall, Misses, Works } status = Misses;
  std::optional<Plan> plan;
};

/// The first whole-layer grid whose plan fits and reaches the rate.
Outcome planLattice(const LatticeShape& shape, double rateHz, const Hardware& hw, TimingKind kind) {
  const std::int64_t parts = hw.circuit.modules;
  const std::uint64_t masses = static_cast<std::uint64_t>(shape.nx) * shape.ny * shape.nz;
  const auto grids = latticeGrids(shape, static_cast<int>(parts));
  if (grids.empty()) return {Outcome::TooSmall, std::nullopt};
  const std::uint64_t edges = latticeEdgeCount(shape);
  for (const auto& grid : grids) {
    // Eq. (14)-(16) from the closed-form crossing count bounds both timings
    // from below; skip the partition when it already misses.
    const std::uint64_t crossing = latticeGridCrossing(shape, grid);
    if (paperTiming(masses, edges - crossing, crossing, parts, hw.circuit).stepTime * rateHz > 1.0 + 1e-12) {
      if (kind == TimingKind::Model) break;  // later grids cross more edges
      continue;
    }
    auto partition = partitionLattice(shape, grid);
    if (!partition) continue;
    auto plan = makePlan(*partition, hw);
    if (plan && plan->fit.fits && reaches(*plan, kind, rateHz)) return {Outcome::Works, std::move(*plan)};
  }
  return {Outcome::Misses, std::nullopt};
}

bool larger(const LatticeFit& a, const LatticeFit& b) {
  if (a.plan.masses != b.plan.masses) return a.plan.masses > b.plan.masses;
  if (a.plan.edges != b.plan.edges) return a.plan.edges > b.plan.edges;
  return std::max({a.shape.nx, a.shape.ny, a.shape.nz}) < std::max({b.shape.nx, b.shape.ny, b.shape.nz});
}

}  // namespace

const char* timingKindName(TimingKind kind) { return kind == TimingKind::Model ? "model" : "bottleneck"; }

const Timing& timingOf(const Plan& plan, TimingKind kind) {
  return kind == TimingKind::Model ? plan.model : plan.bottleneck;
}

Result<LargestLattice> largestLattice(double rateHz, const Hardware& hw, TimingKind kind, double maxAspect) {
  if (auto s = validateHardware(hw); !s) return s.error();
  if (!(rateHz > 0) || !std::isfinite(rateHz)) return Error{"--rate: must be > 0 Hz"};
  if (!(maxAspect == 0 || maxAspect >= 1)) return Error{"--max-aspect: must be >= 1 (or 0 for any shape)"};
  const std::int64_t perChip = modulesPerChip(hw);
  if (perChip < 1) return Error{hw.device.name + " cannot hold one Main module"};
  const std::int64_t parts = hw.circuit.modules;
  const std::int64_t chips = (parts + perChip - 1) / perChip;
  // Upper bounds on the masses: every Block RAM holding mass words, and the
  // MPM's n_m / P_m + d_mm clocks within one step.
  const double budget = hw.circuit.clockHz / rateHz;
  const std::int64_t sets = chips * hw.device.bramCount / hw.circuit.massWords;  // whole sets of mass RAMs
  const double byMemory = static_cast<double>(sets * wordsPerRam(hw));
  const double byTime = static_cast<double>(parts) * (budget - static_cast<double>(hw.circuit.dMm));
  const double maxMasses = std::min(byMemory, byTime);
  LargestLattice out;
  out.maxAspect = maxAspect;
  auto evaluate = [&](int nx, int ny, int nz) -> Outcome {
    if (static_cast<double>(nx) * ny * nz > maxMasses) return {};
    if (maxAspect > 0 && nz > maxAspect * nx) return {};
    ++out.evaluated;
    return planLattice(LatticeShape{nx, ny, nz, 1.0}, rateHz, hw, kind);
  };
  auto fitOf = [](int nx, int ny, int nz, Outcome& o) { return LatticeFit{{nx, ny, nz, 1.0}, std::move(*o.plan)}; };
  // Boxes nx <= ny <= nz. Growing any count only adds masses and edges, so a
  // miss ends the loop over that count; too small (no grid fits) moves on.
  for (int nx = 2;; ++nx) {
    Outcome cube = evaluate(nx, nx, nx);
    if (cube.status == Outcome::Misses) break;
    if (cube.status == Outcome::TooSmall) continue;
    for (int ny = nx;; ++ny) {
      int nz = ny;
      Outcome low = evaluate(nx, ny, nz);
      while (low.status == Outcome::TooSmall) low = evaluate(nx, ny, ++nz);
      if (low.status == Outcome::Misses) {
        if (nz == ny) break;
        continue;
      }
      // Largest nz that still works, by bisection.
      int lo = nz, hi = static_cast<int>(std::min(maxMasses / (static_cast<double>(nx) * ny), 1e9));
      LatticeFit best = fitOf(nx, ny, nz, low);
      while (lo < hi) {
        const int mid = lo + (hi - lo + 1) / 2;
        Outcome o = evaluate(nx, ny, mid);
        if (o.status == Outcome::Works) {
          lo = mid;
          best = fitOf(nx, ny, mid, o);
        } else {
          hi = mid - 1;
        }
      }
      if (!out.box || larger(best, *out.box)) out.box = std::move(best);
    }
  }
  for (int n = 2;; ++n) {
    Outcome o = evaluate(n, n, n);
    if (o.status == Outcome::Misses) break;
    if (o.status == Outcome::Works) out.cube = fitOf(n, n, n, o);
  }
  return out;
}

Result<Plan> planMesh(const Mesh& mesh, const Hardware& hw, const PartitionOptions& options) {
  if (auto s = validateHardware(hw); !s) return s.error();
  const std::int64_t parts = hw.circuit.modules;
  const std::int64_t perChip = modulesPerChip(hw);
  std::vector<int> levels{static_cast<int>(parts)};
  if (perChip > 0 && parts > perChip && parts % perChip == 0)
    levels = {static_cast<int>(parts / perChip), static_cast<int>(perChip)};
  auto partition = partitionMeshLevels(mesh, levels, options);
  if (!partition) return partition.error();
  return makePlan(*partition, hw);
}

Result<ChipCount> chipsNeeded(const Mesh& mesh, double rateHz, const Hardware& hw, const PartitionOptions& options,
                              TimingKind kind, std::int64_t maxChips) {
  if (auto s = validateHardware(hw); !s) return s.error();
  if (!(rateHz > 0) || !std::isfinite(rateHz)) return Error{"--rate: must be > 0 Hz"};
  const auto& c = hw.circuit;
  const double floor = static_cast<double>(c.dTe + c.dMm) / c.clockHz;
  if (floor * rateHz > 1.0)
    return Error{"no chip count reaches " + hertz(rateHz) + ": the pipeline latencies alone (" +
                 std::to_string(c.dTe + c.dMm) + " clocks) take " + seconds(floor)};
  const std::int64_t perChip = modulesPerChip(hw);
  if (perChip < 1) return Error{hw.device.name + " cannot hold one Main module"};
  double bestTime = 1e300;
  std::int64_t bestChips = 0, sinceBetter = 0;
  for (std::int64_t chips = 1; chips <= maxChips; ++chips) {
    Hardware h = hw;
    h.circuit.modules = chips * perChip;
    h.circuit.modulesPerChip = perChip;
    if (static_cast<std::uint64_t>(h.circuit.modules) > mesh.vertexCount()) break;
    auto plan = planMesh(mesh, h, options);
    if (!plan) return plan.error();
    const double t = timingOf(*plan, kind).stepTime;
    if (plan->fit.fits && reaches(*plan, kind, rateHz)) return ChipCount{chips, h.circuit.modules, std::move(*plan)};
    if (t < bestTime) {
      bestTime = t;
      bestChips = chips;
      sinceBetter = 0;
    } else if (++sinceBetter >= 16) {
      break;  // more chips stopped helping
    }
  }
  return Error{"no chip count reaches " + hertz(rateHz) + ": the fastest step found is " +
               seconds(bestTime) + " on " + std::to_string(bestChips) + " chips"};
}

}  // namespace rheo::hw
