// The fast engine's typed options: the scenario's [fast] table.
#include "fast/kernels.hpp"
#include "rheo/config.hpp"
#include "rheo/fast_engine.hpp"

namespace rheo {

Result<FastOptions> fastOptionsFrom(const EngineConfig& config) {
  FastOptions o;
  o.threads = config.threads;
  if (config.section == nullptr) return o;
  const ConfigSection& s = *config.section;
  auto path = s.string("path", "auto");
  if (!path) return path.error();
  if (*path == "auto") {
    o.path = FastPath::Auto;
  } else if (*path == "lattice") {
    o.path = FastPath::Lattice;
  } else if (*path == "general") {
    o.path = FastPath::General;
  } else {
    return Error{s.where("path") + ": must be \"auto\", \"lattice\" or \"general\", got \"" + *path + "\""};
  }
  auto target = s.string("target", "");
  if (!target) return target.error();
  o.target = *target;
  auto sqrtMode = s.string("sqrt", "exact");
  if (!sqrtMode) return sqrtMode.error();
  if (*sqrtMode != "exact" && *sqrtMode != "approx")
    return Error{s.where("sqrt") + ": must be \"exact\" or \"approx\", got \"" + *sqrtMode + "\""};
  o.approxSqrt = *sqrtMode == "approx";
  auto sums = s.string("sums", "auto");
  if (!sums) return sums.error();
  if (*sums == "auto") {
    o.sums = GeneralSums::Auto;
  } else if (*sums == "push") {
    o.sums = GeneralSums::Push;
  } else if (*sums == "pull") {
    o.sums = GeneralSums::Pull;
  } else {
    return Error{s.where("sums") + ": must be \"auto\", \"push\" or \"pull\", got \"" + *sums + "\""};
  }
  if (auto st = s.checkAllUsed(); !st) return st.error();
  if (!o.target.empty() && fast::kernelTable(o.target.c_str()) == nullptr) {
    std::string known;
    for (const std::string& t : fastSupportedTargets()) known += (known.empty() ? "" : ", ") + t;
    return Error{s.where("target") + ": SIMD target \"" + o.target + "\" is not available here (available: " + known +
                 ")"};
  }
  return o;
}

}  // namespace rheo
