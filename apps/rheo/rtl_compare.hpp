#pragma once
// The CLI's comparison of the engine "rtl"'s measured clocks with the
// planner (rtl_compare.cpp; built only with RHEO_RTL, RHEO_HAVE_RTL).
#include <string>
#include <vector>

#include "rheo/engine.hpp"
#include "rheo/model.hpp"

namespace rheo::cli {

/// Lines "rtl: planner ..." for an engine "rtl" after a run on `model`
/// (measured clocks per step against hw::paperTiming or hw::makePlan); none
/// for other engines.
std::vector<std::string> rtlPlannerLines(const Engine& engine, const Model& model);

}  // namespace rheo::cli
