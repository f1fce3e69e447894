// JSON and text forms of plans and searches. JSON keys are snake_case and
// stable (docs/hardware-planner.md); whole numbers print as integers.
#include "rheo/hw/report.hpp"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace rheo::hw {
namespace {

using nlohmann::ordered_json;

ordered_json number(double x) {
  if (std::isfinite(x) && x == std::floor(x) && std::fabs(x) < 9e15) return static_cast<std::int64_t>(x);
  return x;
}

ordered_json timingJson(const Timing& t) {
  return {{"cycles_tem", number(t.cyclesTem)},   {"cycles_mpm", number(t.cyclesMpm)},
          {"cycles_total", number(t.cyclesTotal)}, {"step_time_s", t.stepTime},
          {"max_rate_hz", t.maxRate}};
}

ordered_json hardwareJson(const Hardware& hw) {
  const auto& d = hw.device;
  const auto& c = hw.circuit;
  return {{"device",
           {{"name", d.name}, {"bram_count", d.bramCount}, {"bram_words", d.bramWords}, {"bram_bits", d.bramBits},
            {"multipliers", d.multipliers}, {"slices", d.slices}, {"flip_flops", d.flipFlops}}},
          {"circuit",
           {{"d_te", c.dTe}, {"d_mm", c.dMm}, {"clock_hz", number(c.clockHz)}, {"routed_clock_hz", number(c.routedClockHz)},
            {"modules", c.modules}, {"modules_per_chip", modulesPerChip(hw)}, {"word_bits", c.wordBits},
            {"mass_words", c.massWords}, {"edge_words", c.edgeWords}, {"edge_ram_ratio", c.edgeRamRatio},
            {"ram_layout", ramLayoutName(c.ramLayout)}, {"crossing_clocks", c.crossingClocks},
            {"transfer_words", c.transferWords}, {"slices_per_module", c.slicesPerModule},
            {"multipliers_per_module", c.multipliersPerModule}, {"flip_flops_per_module", c.flipFlopsPerModule}}}};
}

ordered_json planObject(const Plan& p, const Hardware& hw, const std::string& object) {
  ordered_json j;
  j["object"] = object;
  j["masses"] = p.masses;
  j["edges"] = p.edges;
  j["edges_internal"] = p.edgesInternal;
  j["edges_crossing"] = p.edgesCrossing;
  j["modules"] = p.modules;
  j["clock_hz"] = number(p.clockHz);
  const ordered_json timing = timingJson(p.model);
  for (auto& [k, v] : timing.items()) j[k] = v;
  j["bram_per_module"] = p.bramPerModule;
  j["bram_total"] = p.bramTotal;
  j["fits"] = p.fit.fits;
  j["bottleneck"] = timingJson(p.bottleneck);
  j["partition"] = {{"description", p.partition}, {"imbalance", p.imbalance}, {"most_neighbours", p.mostNeighbours}};
  j["fit"] = {{"fits", p.fit.fits},           {"chips", p.fit.chips},
              {"modules_per_chip", p.fit.modulesPerChip}, {"bram_used", p.fit.bramUsed},
              {"bram_available", hw.device.bramCount}, {"multipliers_used", p.fit.multipliersUsed},
              {"slices_used", p.fit.slicesUsed},      {"problem", p.fit.problem},
              {"above_routed_clock", p.aboveRoutedClock}};
  ordered_json modules = ordered_json::array();
  for (const auto& m : p.perModule)
    modules.push_back({{"chip", m.chip}, {"masses", m.group.masses}, {"edges_internal", m.group.edgesInternal},
                       {"edges_crossing", m.group.edgesCrossing}, {"edges_owned", m.group.edgesOwned},
                       {"neighbours", m.group.neighbours}, {"cycles_tem", m.cyclesTem}, {"cycles_mpm", m.cyclesMpm},
                       {"n_mr", m.ram.massRams}, {"n_er", m.ram.edgeRams}, {"bram", m.ram.brams}});
  j["modules_detail"] = modules;
  ordered_json links = ordered_json::array();
  for (const auto& l : p.links)
    links.push_back({{"a", l.a}, {"b", l.b}, {"edges", l.edges}, {"inter_chip", l.interChip}, {"share", l.share},
                     {"clocks_between_transfers", l.clocksBetween}, {"wires", l.wires}});
  j["links"] = links;
  j["wires_inter_chip"] = p.wiresInterChip;
  j["wires_inter_chip_naive"] = p.wiresInterChipNaive;
  const ordered_json hardware = hardwareJson(hw);
  for (auto& [k, v] : hardware.items()) j[k] = v;
  return j;
}

std::string ms(double s) { return fmt::format("{:.4f} ms", s * 1e3); }

}  // namespace

std::string planJson(const Plan& plan, const Hardware& hw, const std::string& object) {
  return planObject(plan, hw, object).dump(2) + "\n";
}

std::string planText(const Plan& p, const Hardware& hw, const std::string& object) {
  std::string s;
  s += fmt::format("object      {}: {} masses, {} edges\n", object, p.masses, p.edges);
  s += fmt::format("modules     {} on {} x {} ({} per chip) at {:g} MHz{}\n", p.modules, p.fit.chips, hw.device.name,
                   p.fit.modulesPerChip, p.clockHz / 1e6,
                   p.aboveRoutedClock ? fmt::format(" (above the {:g} MHz the module was routed at)",
                                                    hw.circuit.routedClockHz / 1e6)
                                      : "");
  s += fmt::format("partition   {}: {} internal, {} crossing edges, imbalance {:.4f}\n", p.partition, p.edgesInternal,
                   p.edgesCrossing, p.imbalance);
  s += fmt::format("eq. (14)-16 c_te {:g} + c_mm {:g} = {:g} clocks, {} per step, {:.1f} Hz at most\n", p.model.cyclesTem,
                   p.model.cyclesMpm, p.model.cyclesTotal, ms(p.model.stepTime), p.model.maxRate);
  s += fmt::format("bottleneck  c_te {:g} + c_mm {:g} = {:g} clocks, {} per step, {:.1f} Hz at most\n",
                   p.bottleneck.cyclesTem, p.bottleneck.cyclesMpm, p.bottleneck.cyclesTotal, ms(p.bottleneck.stepTime),
                   p.bottleneck.maxRate);
  s += fmt::format("block RAMs  {} per module (largest), {} in all, {} of {} on the fullest chip: {}\n", p.bramPerModule,
                   p.bramTotal, p.fit.bramUsed, hw.device.bramCount, p.fit.fits ? "fits" : "does not fit: " + p.fit.problem);
  if (p.modules > 1) {
    s += "module  chip  masses  internal  crossing  owned  c_te    c_mm   n_mr n_er bram\n";
    for (std::size_t g = 0; g < p.perModule.size() && g < 64; ++g) {
      const auto& m = p.perModule[g];
      s += fmt::format("{:6}  {:4}  {:6}  {:8}  {:8}  {:5}  {:6}  {:5}  {:4} {:4} {:4}\n", g, m.chip, m.group.masses,
                       m.group.edgesInternal, m.group.edgesCrossing, m.group.edgesOwned, m.cyclesTem, m.cyclesMpm,
                       m.ram.massRams, m.ram.edgeRams, m.ram.brams);
    }
    s += fmt::format("links       {} module pairs share edges (at most {} per module)", p.links.size(), p.mostNeighbours);
    if (p.fit.chips > 1)
      s += fmt::format("; between chips {} wires (naive {})", p.wiresInterChip, p.wiresInterChipNaive);
    s += "\n";
  }
  return s;
}

std::string largestJson(const LargestLattice& r, double rateHz, const Hardware& hw, TimingKind kind) {
  ordered_json j;
  j["rate_hz"] = number(rateHz);
  j["modules"] = hw.circuit.modules;
  j["clock_hz"] = number(hw.circuit.clockHz);
  j["timing"] = timingKindName(kind);
  j["max_aspect"] = number(r.maxAspect);
  j["evaluated"] = r.evaluated;
  auto fit = [&](const std::optional<LatticeFit>& f) -> ordered_json {
    if (!f) return nullptr;
    auto o = planObject(f->plan, hw, fmt::format("{}x{}x{}", f->shape.nx, f->shape.ny, f->shape.nz));
    o["lattice"] = {f->shape.nx, f->shape.ny, f->shape.nz};
    return o;
  };
  j["box"] = fit(r.box);
  j["cube"] = fit(r.cube);
  return j.dump(2) + "\n";
}

std::string largestText(const LargestLattice& r, double rateHz, const Hardware& hw, TimingKind kind) {
  std::string s = fmt::format(
      "largest lattices at {:g} Hz on {} module(s) of {} at {:g} MHz ({} timing, aspect <= {}, {} shapes tried)\n", rateHz,
      hw.circuit.modules, hw.device.name, hw.circuit.clockHz / 1e6, timingKindName(kind),
      r.maxAspect > 0 ? fmt::format("{:g}", r.maxAspect) : "any", r.evaluated);
  auto line = [&](const char* what, const std::optional<LatticeFit>& f) {
    if (!f) return fmt::format("{:5} none reaches the rate and fits\n", what);
    const auto& t = timingOf(f->plan, kind);
    return fmt::format("{:5} {}x{}x{}: {} masses, {} edges, {} ({}), {} per step, {} Block RAMs\n", what, f->shape.nx,
                       f->shape.ny, f->shape.nz, f->plan.masses, f->plan.edges, f->plan.partition,
                       fmt::format("{} crossing", f->plan.edgesCrossing), ms(t.stepTime), f->plan.bramTotal);
  };
  return s + line("box", r.box) + line("cube", r.cube);
}

std::string chipsJson(const ChipCount& r, double rateHz, const Hardware& hw, const std::string& object) {
  ordered_json j;
  j["rate_hz"] = number(rateHz);
  j["chips"] = r.chips;
  j["modules"] = r.modules;
  j["plan"] = planObject(r.plan, hw, object);
  return j.dump(2) + "\n";
}

std::string chipsText(const ChipCount& r, double rateHz, const Hardware& hw, const std::string& object) {
  return fmt::format("{} chip(s) of {} ({} modules) reach {:g} Hz for {}\n", r.chips, hw.device.name, r.modules, rateHz,
                     object) +
         planText(r.plan, hw, object);
}

}  // namespace rheo::hw
