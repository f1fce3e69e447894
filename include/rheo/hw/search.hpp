#pragma once
/// \file
/// "How big at what rate": the largest box lattice a set of modules steps at
/// a given rate, and the number of chips an object needs for a rate.

#include <cstdint>
#include <optional>
#include <string>

#include "rheo/hw/model.hpp"
#include "rheo/mesh.hpp"

namespace rheo::hw {

/// Which timing a rate is checked against.
enum class TimingKind {
  Model,       ///< eq. (14)-(16) as printed (averaged over modules)
  Bottleneck,  ///< the slowest module
};
const char* timingKindName(TimingKind kind);
const Timing& timingOf(const Plan& plan, TimingKind kind);

/// A lattice that reaches the rate and fits, with its best partition's plan.
struct LatticeFit {
  LatticeShape shape;
  Plan plan;
};

/// The answer of largestLattice.
struct LargestLattice {
  std::optional<LatticeFit> box;   ///< most masses (ties: most edges, then the most cube-like)
  std::optional<LatticeFit> cube;  ///< the largest n x n x n
  std::uint64_t evaluated = 0;     ///< candidate shapes planned
  double maxAspect = 0;            ///< the shape bound searched under
};

/// Searches 3D box lattices nx <= ny <= nz for P = hw.circuit.modules modules
/// at hw.circuit.clock_hz; each shape gets the whole-layer block grid (slabs
/// included) that reaches the rate and fits, fewest crossing edges first.
/// maxAspect bounds the longest count over the shortest (0 = any shape: the
/// most masses then come from long thin bars, which have fewer edges per mass).
/// Assumes time and memory grow with nz (true for these lattices).
/// Errors: bad hardware, rate <= 0, maxAspect in (0, 1).
Result<LargestLattice> largestLattice(double rateHz, const Hardware& hw, TimingKind kind, double maxAspect = 2.0);

/// The answer of chipsNeeded.
struct ChipCount {
  std::int64_t chips = 0;
  std::int64_t modules = 0;  ///< chips x modules per chip
  Plan plan;
};

/// The fewest chips (each with its full complement of modules) whose plan
/// fits and reaches the rate; the mesh is split into chips first, then each
/// chip's share into its modules. Errors name the best rate reached.
Result<ChipCount> chipsNeeded(const Mesh& mesh, double rateHz, const Hardware& hw, const PartitionOptions& options,
                              TimingKind kind, std::int64_t maxChips = 4096);

/// Partitions `mesh` for the hardware's module count (chips first when the
/// modules span several chips) and plans it.
Result<Plan> planMesh(const Mesh& mesh, const Hardware& hw, const PartitionOptions& options);

}  // namespace rheo::hw
