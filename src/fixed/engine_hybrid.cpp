// The hybrid engine's host half (Fig. 8): the TEM in double on the host,
// the MPM in fixed point (engine_step.cpp).
#include <algorithm>

#include "fixed/engine_impl.hpp"
#include "rheo/reference_engine.hpp"

namespace rheo::fixed::detail {

// TEM in double on the host (Fig. 8): SI state from the words, the
// reference edge pass, loads, then f_sum words for the MPM.
void FixedEngineImpl::hostTem() {
  const std::size_t nm = model_.vertexCount();
  getState(siState_);
  std::fill(hostForce_.begin(), hostForce_.end(), Vec3{});
  referenceEdgePass(model_, siState_, hostForce_, hostDlv_);
  accumulateLoads(model_, model_.timeAt(n_), hostForce_);
  const double r2 = config_.r * config_.r;
  std::uint64_t ovfs = 0;
  for (std::size_t i = 0; i < nm; ++i) {
    for (int c = 0; c < 3; ++c) {
      bool ovf = false;
      fsumHost_[c][i] = fromDouble(hostForce_[i][c] * r2, config_.format(Reg::Fsum), config_.inputRounding, ovf);
      ovfs += ovf ? 1 : 0;
    }
  }
  noteOverflow(Reg::Fsum, ovfs);
  for (std::size_t k = 0; k < model_.edgeCount(); ++k) lv_[k] += model_.step * hostDlv_[k];
}

}  // namespace rheo::fixed::detail
