// The format explorer: range analysis by a profiling run, then a sweep of
// word widths per signal class, state accumulator widths, constant widths
// and rounding modes, each run against float; Pareto front over error and
// register bits. docs/fixed-point.md section 7.3.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>

#include <fmt/format.h>

#include "paper/plot.hpp"
#include "rheo/fixed/engine.hpp"
#include "rheo/paper/experiments.hpp"
#include "rheo/mesh.hpp"
#include "rheo/output.hpp"
#include "rheo/reference_engine.hpp"

namespace rheo::fixed {

int fracForPeak(int width, std::int64_t peak, int peakFrac, int margin) {
  // Integer bits I with peak * 2^-peakFrac < 2^I, then F = width - 1 - I - margin.
  int intBits = -peakFrac;
  while (intBits < 64 && std::ldexp(1.0, intBits) <= std::ldexp(static_cast<double>(peak), -peakFrac)) ++intBits;
  if (peak == 0) intBits = 0;
  return width - 1 - intBits - margin;
}

namespace {

// Registers that feed a multiplier (they must fit 18 bits for a MULT18X18).
bool feedsMultiplier(Reg r) {
  switch (r) {
    case Reg::Xrel: case Reg::Vrel: case Reg::Linv: case Reg::E: case Reg::Dl: case Reg::Uq: case Reg::Dlv:
    case Reg::Slip: case Reg::F: case Reg::Fsum: case Reg::Acc: case Reg::Vq:
      return true;
    default:
      return false;
  }
}

// What every run of the explorer shares: constants of `constantWidth` bits
// with optimized points, the whole circuit in fixed point, no trace, and an
// overflow counted rather than fatal.
DatapathConfig explorerRun(DatapathConfig c, int constantWidth) {
  c.constantWidth = constantWidth;
  c.optimizeMpm = c.optimizeTem = true;
  c.handW.fill(DatapathConfig::kAuto);
  c.tem = TemMode::Fixed;
  c.tracePath.clear();
  c.fatalOverflow = false;
  return c;
}

// The first profiling configuration: wide words with fine fractions (the
// Euler increments are about h = 0.01 times their inputs, so they get more
// fraction bits), so the run is close to the exact one.
DatapathConfig profileConfig(const DatapathConfig& base) {
  DatapathConfig c = base;
  for (Format& f : c.formats) f = Format{28, 20, f.rounding, f.overflow};
  c.format(Reg::X) = Format{32, 22, c.formats[0].rounding, c.formats[0].overflow};
  c.format(Reg::Lensq) = Format{32, 20, c.formats[0].rounding, c.formats[0].overflow};
  for (Reg r : {Reg::E, Reg::Dx, Reg::Dv, Reg::Du}) c.format(r).frac = 26;
  return explorerRun(c, 24);
}

struct Peaks {
  std::array<std::int64_t, kRegCount> raw{};
  std::array<int, kRegCount> frac{};
};

// Widths per register -> a configuration with fraction bits from the peaks.
DatapathConfig autoConfig(const DatapathConfig& base, const Peaks& peaks, const std::function<int(Reg)>& width,
                          int margin, int constantWidth) {
  DatapathConfig c = base;
  for (int i = 0; i < kRegCount; ++i) {
    const Reg r = static_cast<Reg>(i);
    c.formats[i].width = width(r);
    c.formats[i].frac = fracForPeak(width(r), peaks.raw[i], peaks.frac[i], margin);
  }
  Format& lensq = c.format(Reg::Lensq);
  lensq.frac = std::min(lensq.frac, 2 * c.format(Reg::Len).frac);  // square-root precondition
  return explorerRun(c, constantWidth);
}

double meanPositionError(const State& a, const State& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.x.size(); ++i) sum += norm(a.x[i] - b.x[i]);
  return a.x.empty() ? 0.0 : sum / static_cast<double>(a.x.size());
}

}  // namespace

namespace {

// best_fixed.toml as written by `rheo fixed explore --out out/explore` on the
// built-in cube (docs/fixed-point.md section 7.3), pasted verbatim:
// mult18-state32-margin0: 0.0058 % mean position error at the end (30000 steps)
constexpr const char* kBestToml = R"([fixed]
r = 0.1
rounding = "half-up"
overflow = "wrap"
constant_width = 18
constant_rounding = "truncate"
input_rounding = "half-up"
optimize_mpm = true
optimize_tem = true
formats.x = [32, 27]
formats.v = [32, 33]
formats.u = [32, 33]
formats.fext = [32, 32]
formats.facc = [32, 32]
formats.xrel = [18, 14]
formats.vrel = [18, 19]
formats.lensq = [32, 25]
formats.len = [32, 28]
formats.linv = [18, 15]
formats.e = [18, 16]
formats.dl = [18, 20]
formats.au = [32, 36]
formats.bdl = [32, 34]
formats.dlv = [18, 20]
formats.slip = [18, 21]
formats.f = [18, 18]
formats.fe = [32, 32]
formats.du = [32, 41]
formats.fsum = [18, 18]
formats.acc = [18, 18]
formats.dv = [32, 39]
formats.dx = [32, 40]
formats.uq = [18, 19]
formats.vq = [18, 19]
)";

}  // namespace

DatapathConfig explorerBestConfig() {
  ConfigSection s("fixed", "<explorer best configuration>");
  std::string text = kBestToml;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    const std::size_t eq = line.find(" = ");
    if (line.empty() || line[0] == '#' || line[0] == '[' || eq == std::string::npos) continue;
    (void)s.setFromText(line.substr(0, eq), line.substr(eq + 3), "");
  }
  auto c = DatapathConfig::fromSection(&s);
  return c ? *c : DatapathConfig{};
}

Result<ExploreReport> explore(const Scenario& scenario, const DatapathConfig& base, const ExploreOptions& options,
                              const std::string& outDir) {
  const Model& model = scenario.model;
  std::error_code ec;
  std::filesystem::create_directories(outDir, ec);
  if (ec) return Error{outDir + ": cannot create output directory (" + ec.message() + ")"};
  ExploreReport rep;
  rep.steps = options.steps >= 0 ? options.steps : scenario.steps;
  const Bounds b = bounds(model.mesh);
  double width = std::max({b.hi.x - b.lo.x, b.hi.y - b.lo.y, b.hi.z - b.lo.z});
  if (model.mesh.dimension == 3 || b.hi.x > b.lo.x) width = b.hi.x - b.lo.x;
  if (!(width > 0)) return Error{scenario.origin + ": the explorer needs an object with a width"};

  State refFinal;
  {
    auto ref = makeReferenceEngine(model);
    ref->advance(rep.steps);
    ref->getState(refFinal);
  }
  const auto say = [&](const std::string& s) {
    if (options.progress) options.progress(s);
  };

  // Range analysis: a profiling run records each register's peak |value|
  // (before any overflow); a second run with fractions fitted to those peaks
  // (30 bits, 2 bits of headroom) refines them.
  Peaks peaks;
  DatapathConfig pc = profileConfig(base);
  for (int pass = 0; pass < 2; ++pass) {
    auto e = makeFixedEngine(model, pc, FixedEngineOptions{options.threads, true});
    if (!e) return e.error();
    (*e)->advance(rep.steps);
    for (int i = 0; i < kRegCount; ++i) {
      peaks.raw[i] = (*e)->stats().peak[i];
      peaks.frac[i] = pc.formats[i].frac;
    }
    std::string line = fmt::format("ranges (pass {}, {} overflows):", pass + 1, (*e)->stats().totalOverflows());
    for (int i = 0; i < kRegCount; ++i)
      line += fmt::format(" {}={:.3g}", regName(static_cast<Reg>(i)), std::ldexp(static_cast<double>(peaks.raw[i]), -peaks.frac[i]));
    say(line);
    pc = autoConfig(pc, peaks, [](Reg r) { return r == Reg::Lensq || r == Reg::X ? 32 : 30; }, 2, 24);
    if (!pc.validate()) break;
  }

  const auto evaluate = [&](Candidate cand) -> Result<Candidate> {
    if (auto v = cand.config.validate(); !v) {
      cand.errorPct = NAN;
      return cand;  // recorded as invalid, not an error of the sweep
    }
    auto e = makeFixedEngine(model, cand.config, FixedEngineOptions{options.threads, false});
    if (!e) return e.error();
    (*e)->advance(rep.steps);
    State s;
    (*e)->getState(s);
    cand.errorPct = 100.0 * meanPositionError(s, refFinal) / width;
    cand.cost = datapathCost(cand.config);
    cand.overflows = (*e)->stats().totalOverflows();
    say(fmt::format("{:>3} {:<24} {:8.4f} %  {:5d} register bits, widest multiplier input {:2d}{}", rep.candidates.size() + 1,
                    cand.label, cand.errorPct, cand.cost.registerBits, cand.cost.widestMultiplierInput,
                    cand.overflows ? fmt::format(", {} overflows", cand.overflows) : ""));
    return cand;
  };
  const auto add = [&](std::string label, std::string group, const DatapathConfig& c) -> Status {
    Candidate cand;
    cand.label = std::move(label);
    cand.group = std::move(group);
    cand.config = c;
    auto r = evaluate(std::move(cand));
    if (!r) return r.error();
    rep.candidates.push_back(*r);
    return okStatus();
  };

  // A: the paper's circuit, uniform widths, and 18-bit multipliers with wide
  // registers elsewhere (the state and its accumulators).
  if (auto s = add("paper-Q7.8", "paper", base); !s) return s.error();
  const std::vector<int> uniform = options.quick ? std::vector<int>{16, 18} : std::vector<int>{16, 18, 20, 24};
  for (int w : uniform) {
    auto c = autoConfig(base, peaks, [w](Reg r) { return r == Reg::Lensq ? std::min(32, 2 * w) : w; }, 1,
                        std::min(w, 24));
    if (auto s = add(fmt::format("uniform-{}", w), "uniform", c); !s) return s.error();
  }
  const std::vector<int> stateWidths = options.quick ? std::vector<int>{32} : std::vector<int>{24, 32};
  for (int sw : stateWidths) {
    auto c = autoConfig(base, peaks, [sw](Reg r) { return feedsMultiplier(r) ? 18 : sw; }, 1, 18);
    if (auto s = add(fmt::format("mult18-state{}", sw), "state", c); !s) return s.error();
  }

  // The best so far that fits 18x18 is the base of the second sweep.
  const auto bestFitting = [&rep]() {
    int best = -1;
    for (std::size_t i = 0; i < rep.candidates.size(); ++i) {
      const Candidate& c = rep.candidates[i];
      if (!c.cost.fits18x18 || std::isnan(c.errorPct)) continue;
      if (best < 0 || c.errorPct < rep.candidates[static_cast<std::size_t>(best)].errorPct) best = static_cast<int>(i);
    }
    return best;
  };
  const int seed = bestFitting();
  if (seed >= 0) {
    const Candidate s0 = rep.candidates[static_cast<std::size_t>(seed)];
    const int sw = s0.config.format(Reg::X).width;
    // B: margins, constant width, rounding modes, static point in the TEM.
    for (int margin : options.quick ? std::vector<int>{0} : std::vector<int>{0, 2}) {
      auto c = autoConfig(base, peaks, [&](Reg r) { return s0.config.format(r).width; }, margin, 18);
      if (auto s = add(fmt::format("{}-margin{}", s0.label, margin), "margin", c); !s) return s.error();
    }
    {
      DatapathConfig c = s0.config;
      c.constantWidth = 16;
      if (auto s = add(s0.label + "-const16", "constant", c); !s) return s.error();
      c = s0.config;
      c.optimizeTem = false;
      if (auto s = add(s0.label + "-tem-plain", "constant", c); !s) return s.error();
    }
    for (Rounding r : {Rounding::Truncate, Rounding::HalfEven}) {
      DatapathConfig c = s0.config;
      c.setModes(r, c.formats[0].overflow);
      if (auto s = add(fmt::format("{}-{}", s0.label, roundingName(r)), "rounding", c); !s) return s.error();
    }
    // C: each signal class's multiplier inputs narrowed to 16 (and 14) bits.
    for (int narrow : options.quick ? std::vector<int>{16} : std::vector<int>{16, 14}) {
      for (int k = 0; k < kClassCount; ++k) {
        const auto cls = static_cast<SignalClass>(k);
        auto c = autoConfig(base, peaks,
                            [&](Reg r) {
                              return regClass(r) == cls && feedsMultiplier(r) ? narrow : s0.config.format(r).width;
                            },
                            1, 18);
        if (c.formats == s0.config.formats) continue;  // class has no multiplier input
        if (auto s = add(fmt::format("{}-{}{}", s0.label, className(cls), narrow), "class", c); !s) return s.error();
      }
      auto c = autoConfig(base, peaks, [&](Reg r) { return feedsMultiplier(r) ? narrow : sw; }, 1, narrow);
      if (auto s = add(fmt::format("mult{}-state{}", narrow, sw), "state", c); !s) return s.error();
    }
  }
  rep.best18 = bestFitting();

  // Pareto front over (error, register bits): nobody better in both.
  for (Candidate& c : rep.candidates) {
    if (std::isnan(c.errorPct)) continue;
    c.pareto = std::none_of(rep.candidates.begin(), rep.candidates.end(), [&c](const Candidate& o) {
      return !std::isnan(o.errorPct) && o.errorPct <= c.errorPct && o.cost.registerBits <= c.cost.registerBits &&
             (o.errorPct < c.errorPct || o.cost.registerBits < c.cost.registerBits);
    });
  }

  std::string csv = "label,group,error_pct,register_bits,ram_bits_per_vertex,ram_bits_per_edge,widest_multiplier_input,"
                    "fits_18x18,overflows,pareto\n";
  std::string front = "register_bits,error_pct\n";
  std::vector<const Candidate*> sorted;
  for (const Candidate& c : rep.candidates) {
    csv += fmt::format("{},{},{:.9g},{},{},{},{},{},{},{}\n", c.label, c.group, c.errorPct, c.cost.registerBits,
                       c.cost.ramBitsPerVertex, c.cost.ramBitsPerEdge, c.cost.widestMultiplierInput,
                       c.cost.fits18x18 ? 1 : 0, c.overflows, c.pareto ? 1 : 0);
    if (c.pareto) sorted.push_back(&c);
  }
  std::sort(sorted.begin(), sorted.end(),
            [](const Candidate* p, const Candidate* q) { return p->cost.registerBits < q->cost.registerBits; });
  for (const Candidate* c : sorted) front += fmt::format("{},{:.9g}\n", c->cost.registerBits, c->errorPct);
  rep.csvPath = outDir + "/explore.csv";
  if (auto s = writeFileAtomic(rep.csvPath, csv); !s) return s.error();
  const std::string frontPath = outDir + "/pareto.csv";
  if (auto s = writeFileAtomic(frontPath, front); !s) return s.error();
  if (rep.best18 >= 0) {
    const Candidate& best = rep.candidates[static_cast<std::size_t>(rep.best18)];
    const std::string text = fmt::format("# {}: {:.4f} % mean position error at the end ({} steps)\n{}", best.label,
                                         best.errorPct, rep.steps, best.config.toToml());
    if (auto s = writeFileAtomic(outDir + "/best_fixed.toml", text); !s) return s.error();
  }
  // Scatter of all candidates (columns 4: bits, 3: error) and the front.
  const std::string fits = outDir + "/explore_fits18.csv", wide = outDir + "/explore_wide.csv";
  std::string fitsCsv = "register_bits,error_pct\n", wideCsv = fitsCsv;
  for (const Candidate& c : rep.candidates) {
    if (std::isnan(c.errorPct)) continue;
    (c.cost.fits18x18 ? fitsCsv : wideCsv) += fmt::format("{},{:.9g}\n", c.cost.registerBits, c.errorPct);
  }
  if (auto s = writeFileAtomic(fits, fitsCsv); !s) return s.error();
  if (auto s = writeFileAtomic(wide, wideCsv); !s) return s.error();
  plot::Figure fig;
  fig.title = fmt::format("Format explorer: error at t = {:g} s against float", model.timeAt(rep.steps));
  fig.xLabel = "register bits (all datapath registers, vectors x3)";
  fig.yLabel = "mean position error / initial width [%]";
  fig.logY = true;
  fig.extra = {"set key top right", "set arrow from graph 0, first 1 to graph 1, first 1 nohead dt 2 lc rgb '#888888'"};
  if (fitsCsv.find('\n') + 1 < fitsCsv.size())
    fig.series.push_back({fits, 1, 2, "multipliers fit 18x18", "points pt 7 ps 1.3 lc rgb '#1f77b4'"});
  if (wideCsv.find('\n') + 1 < wideCsv.size())
    fig.series.push_back({wide, 1, 2, "wider multipliers", "points pt 5 ps 1.3 lc rgb '#d62728'"});
  fig.series.push_back({frontPath, 1, 2, "Pareto front", "linespoints lw 2 pt 6 ps 2 lc rgb '#000000'"});
  rep.pngPath = outDir + "/explore.png";
  if (auto s = plot::render(fig, rep.pngPath); !s) return s.error();
  return rep;
}

}  // namespace rheo::fixed
