// The fast engine's shared base: loads and tools of each step, stepping on
// the pool (see engine_base.hpp).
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

bool uniformMaterial(std::span<const Material> m) {
  return std::all_of(m.begin(), m.end(), [&](const Material& x) { return x == m[0]; });
}

Coefficients toFloat(const Material& mat) {
  const EdgeCoefficients<double> k = edgeCoefficients(mat);
  return {static_cast<float>(k.a), static_cast<float>(k.b), static_cast<float>(k.c2)};
}

FastEngineBase::FastEngineBase(const Model& model, const FastOptions& options, const KernelTable* table)
    : model_(model), table_(table), approxSqrt_(options.approxSqrt), pool_(options.threads), barrier_(pool_.size()),
      bad_(static_cast<std::size_t>(pool_.size())), tools_(model), loadForce_(model.vertexCount()) {}

Status FastEngineBase::setMaterials(std::span<const Material> material) {
  if (model_.family != Family::ThreeElement) return familyMaterialsRefused(model_);
  if (auto s = checkMaterials(model_, material); !s) return s;
  storeMaterials(material);
  return okStatus();
}

std::optional<BlowUp> FastEngineBase::advance(std::int64_t steps) {
  if (steps <= 0) return std::nullopt;
  blowUp_.reset();
  stop_ = false;
  stepsLeft_ = steps;
  updateLoads();
  pool_.run([&](int t) { runSteps(t, steps); });
  return blowUp_;
}

void FastEngineBase::updateLoads() {
  const bool changed = loads_.changedAt(model_, step_);
  const bool tools = !tools_.empty();
  if (changed || tools != toolsStored_) {
    toolsStored_ = tools;
    touched_.clear();
    std::fill(loadForce_.begin(), loadForce_.end(), Vec3{});
    accumulateLoads(model_, model_.timeAt(step_), loadForce_);
    storeLoads(loadForce_, tools || loads_.any());
  }
  if (!tools) return;
  for (std::uint32_t v : touched_) storeVertexLoad(v, loadForce_[v]);
  touched_.clear();
  for (const VertexForce& f : tools_.evaluate(model_.timeAt(step_), reader_)) {
    storeVertexLoad(f.vertex, loadForce_[f.vertex] + f.force);
    touched_.push_back(f.vertex);
  }
}

}  // namespace rheo::fast
