// The --json summaries of the fixed-point experiments (rheo/paper/experiments.hpp):
// one place for their keys, used by `rheo paper fig8|fig9`, `rheo fixed explore`
// and Python's rheo.fixed.explore.
#include <cmath>

#include <nlohmann/json.hpp>

#include "rheo/paper/experiments.hpp"

namespace rheo::fixed {
namespace {

nlohmann::ordered_json configJson(const DatapathConfig& c) {
  nlohmann::ordered_json j;
  for (int i = 0; i < kRegCount; ++i)
    j["formats"][std::string(regName(static_cast<Reg>(i)))] = {c.formats[i].width, c.formats[i].frac};
  j["rounding"] = std::string(roundingName(c.formats[0].rounding));
  j["overflow"] = std::string(overflowName(c.formats[0].overflow));
  j["constant_width"] = c.constantWidth;
  j["optimize_mpm"] = c.optimizeMpm;
  j["optimize_tem"] = c.optimizeTem;
  const DatapathCost cost = datapathCost(c);
  j["register_bits"] = cost.registerBits;
  j["widest_multiplier_input"] = cost.widestMultiplierInput;
  j["fits_18x18"] = cost.fits18x18;
  return j;
}

}  // namespace

std::string fig8Json(const Fig8Report& report, const std::string& origin) {
  const auto& v = report.variants;
  nlohmann::ordered_json j;
  j["experiment"] = "fig8";
  j["scenario"] = origin;
  j["steps"] = report.steps;
  j["window_s"] = {0.0, report.windowEnd};
  j["metric"] =
      "mean over every step in the window of |d_fixed - d_float| / max |d_float|, d = displacement of the "
      "loaded mass along the load";
  j["peak_displacement_m"] = report.peakDisplacement;
  j["error_plain_pct"] = v[0].errorPct;
  j["error_optimized_pct"] = v[1].errorPct;
  j["error_optimized_w15_pct"] = v[2].errorPct;
  j["ratio_plain_to_optimized"] = v[0].errorPct / v[1].errorPct;
  j["final_error_plain_pct"] = v[0].finalErrorPct;
  j["final_error_optimized_pct"] = v[1].finalErrorPct;
  j["final_error_optimized_w15_pct"] = v[2].finalErrorPct;
  j["h_plain"] = v[0].h;
  j["w_plain"] = v[0].w;
  j["h_optimized"] = v[1].h;
  j["w_optimized"] = v[1].w;
  j["h_optimized_w15"] = v[2].h;
  j["overflows"] = v[0].overflows + v[1].overflows + v[2].overflows;
  j["paper_error_plain_pct"] = 12.6;
  j["paper_error_optimized_pct"] = 0.407;
  j["csv"] = report.csvPath;
  j["png"] = report.pngPath;
  return j.dump(2) + "\n";
}

std::string fig9Json(const Fig9Report& report, const std::string& origin) {
  const auto& paper = report.runs[0];
  const auto& b = report.runs[1];
  nlohmann::ordered_json j;
  j["experiment"] = "fig9";
  j["scenario"] = origin;
  j["steps"] = report.steps;
  j["t_end_s"] = report.times.back();
  j["metric"] = "mean over vertices of |x_fixed - x_float| / initial width (x extent)";
  j["width_m"] = report.width;
  j["error_pct_at_end"] = paper.errorPctAtEnd;
  j["paper_error_pct_at_end"] = 4.22;
  j["overflows"] = paper.overflows;
  j["best_error_pct_at_end"] = b.errorPctAtEnd;
  j["best_overflows"] = b.overflows;
  j["best_config"] = configJson(b.config);
  j["best_config_toml"] = b.config.toToml();
  j["paper_config"] = configJson(paper.config);
  j["csv"] = report.csvPath;
  j["png"] = report.pngPath;
  j["shapes_png"] = report.shapePngPath;
  return j.dump(2) + "\n";
}

std::string exploreJson(const ExploreReport& report, const std::string& origin) {
  nlohmann::ordered_json j;
  j["experiment"] = "explore";
  j["scenario"] = origin;
  j["steps"] = report.steps;
  j["metric"] = "mean over vertices of |x_fixed - x_float| / initial width at the last step";
  auto& list = j["candidates"];
  list = nlohmann::ordered_json::array();
  for (const auto& c : report.candidates) {
    nlohmann::ordered_json e;
    e["label"] = c.label;
    e["group"] = c.group;
    e["error_pct"] = std::isnan(c.errorPct) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(c.errorPct);
    e["register_bits"] = c.cost.registerBits;
    e["widest_multiplier_input"] = c.cost.widestMultiplierInput;
    e["fits_18x18"] = c.cost.fits18x18;
    e["overflows"] = c.overflows;
    e["pareto"] = c.pareto;
    list.push_back(e);
  }
  if (report.best18 >= 0) {
    const auto& b = report.candidates[static_cast<std::size_t>(report.best18)];
    j["best_fits_18x18"] = {{"label", b.label}, {"error_pct", b.errorPct}, {"config", configJson(b.config)}};
    j["goal_error_pct"] = 1.0;
    j["goal_met"] = b.errorPct <= 1.0;
  }
  // The fewest register bits among the 18x18 candidates that meet the goal.
  const Candidate* cheapest = nullptr;
  for (const auto& c : report.candidates) {
    if (!c.cost.fits18x18 || std::isnan(c.errorPct) || c.errorPct > 1.0) continue;
    if (cheapest == nullptr || c.cost.registerBits < cheapest->cost.registerBits) cheapest = &c;
  }
  if (cheapest != nullptr)
    j["cheapest_meeting_goal"] = {
        {"label", cheapest->label}, {"error_pct", cheapest->errorPct}, {"register_bits", cheapest->cost.registerBits}};
  j["csv"] = report.csvPath;
  j["png"] = report.pngPath;
  return j.dump(2) + "\n";
}

}  // namespace rheo::fixed
