// Which loads act at a step, and whether that changed (rheo/load_schedule.hpp).
#include "rheo/load_schedule.hpp"

#include <algorithm>

namespace rheo {

bool ActiveLoads::changedAt(const Model& model, std::int64_t n) {
  const double t = model.timeAt(n);
  bool same = known_ && active_.size() == model.loads.size();
  active_.resize(model.loads.size());
  for (std::size_t l = 0; l < active_.size(); ++l) {
    const std::uint8_t on = model.loads[l].activeAt(t) ? 1 : 0;
    same = same && active_[l] == on;
    active_[l] = on;
  }
  known_ = true;
  return !same;
}

std::int64_t stepsWithLoadsOf(const Model& model, std::int64_t n, std::int64_t most) {
  const double t = model.timeAt(n);
  for (std::int64_t k = 1; k < most; ++k) {
    const double tk = model.timeAt(n + k);
    for (const Load& l : model.loads)
      if (l.activeAt(tk) != l.activeAt(t)) return k;
  }
  return std::max<std::int64_t>(most, 1);
}

bool ActiveLoads::any() const { return std::find(active_.begin(), active_.end(), 1) != active_.end(); }

}  // namespace rheo
