#pragma once
// What a scenario fit observes (`--observe`, docs/materials.md): the mean
// displacement of a node set along an axis, or the reaction force of the
// fixed vertices along an axis. Internal to src/fit.
#include <cstdint>
#include <string>
#include <vector>

#include "rheo/result.hpp"
#include "rheo/scenario.hpp"

namespace rheo::fit {

/// A parsed `--observe`.
struct Observable {
  bool reaction = false;                ///< reaction:AXIS; else displacement:SET:AXIS
  std::vector<std::uint32_t> nodes;     ///< displacement: the vertices averaged
  std::size_t axis = 0;                 ///< 0, 1, 2 = x, y, z
  std::string text;                     ///< as given, for messages
  /// The CSV column it is compared with: "force" (N) or "displacement" (m).
  const char* column() const { return reaction ? "force" : "displacement"; }
};

/// Parses "displacement:SET:AXIS" (SET: load[i], tool[i], box=x0,y0,z0,x1,y1,z1,
/// nodes=i,j,..., all) or "reaction:AXIS" against scenario s. An Error names
/// the option and what is wrong (unknown set or axis, a set that selects no
/// vertex, a reaction of a scenario that fixes none).
Result<Observable> parseObservable(const std::string& text, const Scenario& s);

/// The observed value at `state` of `model` (SI): the mean of (x - X) along
/// the axis over the set, or R = -(sum over fixed vertices of the edge forces
/// and loads on them) along the axis: the force the supports put on the object.
double observe(const Observable& o, const Model& model, const State& state);

}  // namespace rheo::fit
