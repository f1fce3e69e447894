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

bool ActiveLoads::any() const { return std::find(active_.begin(), active_.end(), 1) != active_.end(); }

}  // namespace rheo
