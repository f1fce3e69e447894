// The divergence test of the stepping loops (rheo/divergence.hpp).
#include "rheo/divergence.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "rheo/mesh.hpp"

namespace rheo {

double divergenceBound(const Model& model, double requested) {
  if (requested > 0) return requested;
  const Bounds b = bounds(model.mesh);
  return std::max(1.0, 1000.0 * norm(b.hi - b.lo));
}

DivergenceWatch::DivergenceWatch(const Model& model, double requested, std::int64_t every)
    : model_(&model),
      bound_(divergenceBound(model, requested)),
      every_(std::max<std::int64_t>(1, every)),
      nextTest_(every_) {}

std::optional<BlowUp> DivergenceWatch::check(const State& state) {
  nextTest_ = state.stepIndex + every_;
  const std::size_t n = std::min(state.x.size(), model_->mesh.positions.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double d = norm(state.x[i] - model_->mesh.positions[i]);
    if (d > bound_) {
      std::ostringstream what;
      what << "displacement " << d << " m beyond the divergence bound " << bound_ << " m (--max-displacement)";
      return BlowUp{state.stepIndex, static_cast<std::uint32_t>(i), false, what.str()};
    }
    largest_ = std::max(largest_, d);
  }
  return std::nullopt;
}

std::optional<BlowUp> DivergenceWatch::poll(const Engine& engine, bool now) {
  const std::int64_t n = engine.stepIndex();
  if (!now && n < nextTest_ && n >= nextTest_ - every_) return std::nullopt;  // (below: reset to an earlier step)
  engine.getState(scratch_);
  return check(scratch_);
}

std::string DivergenceWatch::verdict() const {
  std::ostringstream s;
  s.precision(6);
  s << "divergence test: max displacement " << largest_ << " m within the bound " << bound_
    << " m (--max-displacement)";
  return s.str();
}

}  // namespace rheo
