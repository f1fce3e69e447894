// The fast engine's shared base: loads of each step, stepping on the pool
// (see engine_base.hpp).
#include "fast/engine_base.hpp"

#include <algorithm>
#include <cstring>

namespace rheo::fast {

std::int64_t roundUp(std::int64_t x, std::int64_t m) { return (x + m - 1) / m * m; }

float squaredLength(float dx, float dy, float dz) { return dx * dx + dy * dy + dz * dz; }

std::uint64_t bitsOf(float f) {
  std::uint32_t u = 0;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

std::vector<std::int64_t> splitBlocks(std::int64_t total, int parts) {
  const std::int64_t blocks = (total + kBlock - 1) / kBlock;
  std::vector<std::int64_t> cut(static_cast<std::size_t>(parts) + 1);
  for (int p = 0; p <= parts; ++p) cut[static_cast<std::size_t>(p)] = blocks * p / parts * kBlock;
  return cut;
}

bool uniformMaterial(const Model& m) {
  return std::all_of(m.material.begin(), m.material.end(), [&](const Material& x) { return x == m.material[0]; });
}

Coefficients toFloat(const Material& mat) {
  const EdgeCoefficients<double> k = edgeCoefficients(mat);
  return {static_cast<float>(k.a), static_cast<float>(k.b), static_cast<float>(k.c2)};
}

FastEngineBase::FastEngineBase(const Model& model, const FastOptions& options, const KernelTable* table)
    : model_(model), table_(table), approxSqrt_(options.approxSqrt), pool_(options.threads), barrier_(pool_.size()),
      bad_(static_cast<std::size_t>(pool_.size())), loadForce_(model.vertexCount()) {}

std::optional<BlowUp> FastEngineBase::advance(std::int64_t steps) {
  if (steps <= 0) return std::nullopt;
  blowUp_.reset();
  stop_ = false;
  updateLoads();
  pool_.run([&](int t) { runSteps(t, steps); });
  return blowUp_;
}

void FastEngineBase::updateLoads() {
  if (!loads_.changedAt(model_, step_)) return;
  std::fill(loadForce_.begin(), loadForce_.end(), Vec3{});
  accumulateLoads(model_, model_.timeAt(step_), loadForce_);
  storeLoads(loadForce_, loads_.any());
}

}  // namespace rheo::fast
