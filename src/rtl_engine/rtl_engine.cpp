// The engine "rtl": loads the object and constants through rheo_top's host
// port, runs one step per i_run (external loads are rewritten between steps
// when they change, as the PC would), reads the words back on demand.
#include "rtl_engine/rtl_engine.hpp"

#include <vector>

#include <fmt/format.h>

#include "Vrheo_top.h"
#include "Vrheo_top_q7_10.h"
#include "engines/builtin.hpp"
#include "rheo/hw/device.hpp"
#include "rheo/hw/model.hpp"
#include "rheo/fixed/engine.hpp"
#include "rheo/reference_engine.hpp"

namespace rheo::rtl {
namespace {

using fixed::Format;
using fixed::Reg;

enum Sel : std::uint8_t { kX = 0, kV, kFext, kFr, kFs, kFixed, kEdge, kU, kRegs };

// Host port access to any Verilated rheo_top.
template <class Top>
struct Port {
  std::unique_ptr<Top> top = std::make_unique<Top>();

  void tick() const {
    top->i_clk = 0;
    top->eval();
    top->i_clk = 1;
    top->eval();
  }
  void reset() const {
    top->i_rst = 1;
    tick();
    top->i_rst = 0;
    tick();
  }
  void write(std::uint8_t sel, std::size_t addr, std::uint64_t data) const {
    top->i_host_sel = sel;
    top->i_host_addr = static_cast<std::uint16_t>(addr);
    top->i_host_wdata = data;
    top->i_host_we = 1;
    tick();
    top->i_host_we = 0;
  }
  std::uint64_t read(std::uint8_t sel, std::size_t addr) const {
    top->i_host_sel = sel;
    top->i_host_addr = static_cast<std::uint16_t>(addr);
    tick();
    return top->o_host_rdata;
  }
};

template <class Top>
RtlBuild readBuild(std::string name) {
  Port<Top> p;
  p.reset();
  const std::uint64_t b = p.read(kRegs, 2);
  const auto byte = [b](int i) { return static_cast<int>((b >> (8 * i)) & 0xFFu); };
  RtlBuild r;
  r.name = std::move(name);
  r.width = byte(0);
  r.frac = byte(1);
  r.lensqWidth = byte(2);
  r.lensqFrac = byte(3);
  r.rounding = static_cast<fixed::Rounding>(byte(4));
  r.overflow = static_cast<fixed::Overflow>(byte(5));
  r.massAddressBits = byte(6);
  r.edgeAddressBits = byte(7);
  r.dTe = static_cast<std::int64_t>(p.read(kRegs, 0));
  r.dMm = static_cast<std::int64_t>(p.read(kRegs, 1));
  return r;
}

template <class Top>
class RtlEngineImpl final : public RtlEngine {
 public:
  RtlEngineImpl(const Model& model, const RtlBuild& build, const fixed::DatapathConfig& config,
                const fixed::Constants& k)
      : model_(model), build_(build), config_(config), constants_(k) {
    port_.reset();
    port_.write(kRegs, 0, model.vertexCount());
    port_.write(kRegs, 1, model.edgeCount());
    const fixed::Const order[6] = {fixed::Const::A, fixed::Const::B, fixed::Const::C2, fixed::Const::HTem,
                                   fixed::Const::Minv, fixed::Const::H};
    for (int i = 0; i < 6; ++i) {
      const auto& c = k[order[i]];
      port_.write(kRegs, static_cast<std::uint32_t>(2 + i),
                  (static_cast<std::uint64_t>(c.w) << 16) | (static_cast<std::uint64_t>(c.raw) & 0xFFFFu));
    }
    port_.write(kRegs, 8, model.integrator == Integrator::Symplectic ? 1 : 0);
    for (std::size_t e = 0; e < model.edgeCount(); ++e) {
      const Edge& ed = model.mesh.edges[e];
      port_.write(kEdge, static_cast<std::uint32_t>(e),
                  (static_cast<std::uint64_t>(ed.b) << build.massAddressBits) | ed.a);
    }
    for (std::size_t i = 0; i < model.vertexCount(); ++i) {
      port_.write(kFixed, static_cast<std::uint32_t>(i), model.fixed[i] ? 1 : 0);
      port_.write(kFr, static_cast<std::uint32_t>(i), 0);
      port_.write(kFs, static_cast<std::uint32_t>(i), 0);
    }
    setState(restState(model));
  }

  std::string_view name() const override { return "rtl"; }
  const RtlBuild& build() const override { return build_; }

  void setState(const State& s) override {
    const auto in = config_.inputRounding;
    for (std::size_t i = 0; i < model_.vertexCount(); ++i) {
      std::int64_t x[3], v[3];
      for (int c = 0; c < 3; ++c) {
        x[c] = fixed::fromDouble(s.x[i][c], config_.format(Reg::X), in);
        v[c] = fixed::fromDouble(s.v[i][c] * config_.r, config_.format(Reg::V), in);
      }
      port_.write(kX, static_cast<std::uint32_t>(i), packVec(x));
      port_.write(kV, static_cast<std::uint32_t>(i), packVec(v));
    }
    for (std::size_t k = 0; k < model_.edgeCount(); ++k) {
      const std::int64_t u = fixed::fromDouble(s.lv[k] - model_.restLength[k], config_.format(Reg::U), in);
      port_.write(kU, static_cast<std::uint32_t>(k), static_cast<std::uint64_t>(u) & mask());
    }
    n_ = s.stepIndex;
    loadsKey_.clear();
  }

  void getState(State& s) const override {
    fixed::stateFromWords(
        model_, config_, [this](std::size_t i, int c) { return positionWord(i, c); },
        [this](std::size_t i, int c) { return velocityWord(i, c); }, [this](std::size_t k) { return voigtWord(k); }, s);
    s.stepIndex = n_;
  }

  std::optional<BlowUp> advance(std::int64_t steps) override {
    for (std::int64_t s = 0; s < steps; ++s) {
      updateLoads();
      port_.top->i_steps = 1;
      port_.top->i_run = 1;
      port_.tick();
      port_.top->i_run = 0;
      do port_.tick(); while (!port_.top->o_idle);
      cycles_ = port_.top->o_cycles;
      ++n_;
    }
    return std::nullopt;
  }

  std::int64_t stepIndex() const override { return n_; }

  std::uint64_t stateHash() const override {  // the fixed engine's hash of the same words
    StateHasher h;
    h.add(static_cast<std::uint64_t>(n_));
    for (int c = 0; c < 3; ++c)
      for (std::size_t i = 0; i < model_.vertexCount(); ++i) h.add(static_cast<std::uint64_t>(positionWord(i, c)));
    for (int c = 0; c < 3; ++c)
      for (std::size_t i = 0; i < model_.vertexCount(); ++i) h.add(static_cast<std::uint64_t>(velocityWord(i, c)));
    for (std::size_t k = 0; k < model_.edgeCount(); ++k) h.add(static_cast<std::uint64_t>(voigtWord(k)));
    return h.value();
  }

  std::vector<std::string> report() const override {
    // Eq. (14)-(16) through the planner, one module, no crossing edges: with
    // the paper's d_te and d_mm, and (when it differs) with this build's.
    hw::Circuit paper = hw::paperHardware().circuit;
    const auto nm = model_.vertexCount(), ne = model_.edgeCount();
    const double planPaper = hw::paperTiming(nm, ne, 0, 1, paper).cyclesTotal;
    std::vector<std::string> out;
    out.push_back(fmt::format("rtl: build {} (Q{}.{} words, lensq {}/{}); measured {} clocks per step "
                              "(n_e {} + n_m {} + {})",
                              build_.name, build_.width - build_.frac - 1, build_.frac, build_.lensqWidth,
                              build_.lensqFrac, cycles_, ne, nm,
                              cycles_ - static_cast<std::int64_t>(ne + nm)));
    out.push_back(fmt::format("rtl: planner eq. (14)-(16) with the paper's d_te {}, d_mm {}: {} clocks per step "
                              "(measured - planner = {})",
                              paper.dTe, paper.dMm, planPaper, static_cast<double>(cycles_) - planPaper));
    if (build_.dTe != paper.dTe || build_.dMm != paper.dMm) {
      paper.dTe = build_.dTe;
      paper.dMm = build_.dMm;
      const double planBuild = hw::paperTiming(nm, ne, 0, 1, paper).cyclesTotal;
      out.push_back(fmt::format("rtl: planner with this build's d_te {}, d_mm {}: {} (measured - planner = {})",
                                build_.dTe, build_.dMm, planBuild, static_cast<double>(cycles_) - planBuild));
    }
    return out;
  }

  std::int64_t positionWord(std::size_t i, int c) const override { return component(port_.read(kX, i), c); }
  std::int64_t velocityWord(std::size_t i, int c) const override { return component(port_.read(kV, i), c); }
  std::int64_t voigtWord(std::size_t k) const override { return component(port_.read(kU, k), 0); }
  std::int64_t cyclesLastStep() const override { return cycles_; }

 private:
  std::uint64_t mask() const { return (std::uint64_t{1} << build_.width) - 1; }
  std::uint64_t packVec(const std::int64_t w[3]) const {
    std::uint64_t v = 0;
    for (int c = 0; c < 3; ++c) v |= (static_cast<std::uint64_t>(w[c]) & mask()) << (build_.width * c);
    return v;
  }
  std::int64_t component(std::uint64_t word, int c) const {  // sign-extended W-bit field
    const std::uint64_t f = (word >> (build_.width * c)) & mask();
    const std::uint64_t sign = std::uint64_t{1} << (build_.width - 1);
    return static_cast<std::int64_t>(f ^ sign) - static_cast<std::int64_t>(sign);
  }
  void updateLoads() {
    const double t = model_.timeAt(n_);
    std::vector<bool> key(model_.loads.size());
    for (std::size_t l = 0; l < model_.loads.size(); ++l) key[l] = model_.loads[l].activeAt(t);
    if (key == loadsKey_) return;
    loadsKey_ = key;
    const auto words = fixed::externalForceWords(model_, config_, t);
    for (std::size_t i = 0; i < words.size(); ++i) {
      const std::int64_t* w = words[i].data();
      port_.write(kFext, i, packVec(w));
    }
  }

  const Model& model_;
  RtlBuild build_;
  fixed::DatapathConfig config_;
  fixed::Constants constants_;
  Port<Top> port_;
  std::int64_t n_ = 0;
  std::int64_t cycles_ = 0;
  std::vector<bool> loadsKey_;
};

// A build's factory: its parameters and a constructor for its engine.
struct BuildEntry {
  RtlBuild build;
  std::unique_ptr<RtlEngine> (*make)(const Model&, const RtlBuild&, const fixed::DatapathConfig&,
                                     const fixed::Constants&);
};

template <class Top>
BuildEntry entry(const char* name) {
  return BuildEntry{readBuild<Top>(name), [](const Model& m, const RtlBuild& b, const fixed::DatapathConfig& c,
                                             const fixed::Constants& k) -> std::unique_ptr<RtlEngine> {
                      return std::make_unique<RtlEngineImpl<Top>>(m, b, c, k);
                    }};
}

const std::vector<BuildEntry>& entries() {
  static const std::vector<BuildEntry> all = {entry<Vrheo_top>("q7_8"), entry<Vrheo_top_q7_10>("q7_10")};
  return all;
}

}  // namespace

std::string buildMismatch(const RtlBuild& build, const fixed::DatapathConfig& config) {
  const fixed::DatapathConfig want = build.datapath();
  for (int r = 0; r < fixed::kRegCount; ++r) {
    const Format& f = config.formats[r];
    const Format& w = want.formats[r];
    if (f != w)
      return fmt::format("register {} is {} {} {}, the build has {} {} {}", fixed::regName(static_cast<Reg>(r)),
                         fixed::formatName(f), fixed::roundingName(f.rounding), fixed::overflowName(f.overflow),
                         fixed::formatName(w), fixed::roundingName(w.rounding), fixed::overflowName(w.overflow));
  }
  if (config.constantWidth != 16) return "constant_width must be 16";
  if (config.tem != fixed::TemMode::Fixed) return "the TEM runs in the circuit (tem = fixed)";
  return "";
}

fixed::DatapathConfig RtlBuild::datapath() const {
  fixed::DatapathConfig c;
  c.formats.fill(Format{width, frac, rounding, overflow});
  c.format(Reg::Lensq) = Format{lensqWidth, lensqFrac, rounding, overflow};
  return c;
}

const std::vector<RtlBuild>& rtlBuilds() {
  static const std::vector<RtlBuild> all = [] {
    std::vector<RtlBuild> v;
    for (const BuildEntry& e : entries()) v.push_back(e.build);
    return v;
  }();
  return all;
}

Result<std::unique_ptr<RtlEngine>> makeRtlEngine(const Model& model, const fixed::DatapathConfig& config) {
  if (auto ok = config.validate(); !ok) return Error{"rtl engine: " + ok.error().message};
  const BuildEntry* chosen = nullptr;
  std::string why;
  for (const BuildEntry& e : entries()) {
    const std::string m = buildMismatch(e.build, config);
    if (m.empty()) {
      chosen = &e;
      break;
    }
    why += fmt::format("; build {}: {}", e.build.name, m);
  }
  if (chosen == nullptr) return Error{"rtl engine: no RTL build computes this [fixed] configuration" + why};
  const RtlBuild& b = chosen->build;
  if (model.vertexCount() == 0 || model.vertexCount() > (std::size_t{1} << b.massAddressBits) ||
      model.edgeCount() == 0 || model.edgeCount() > (std::size_t{1} << b.edgeAddressBits))
    return Error{fmt::format("rtl engine: {} masses and {} edges; build {} holds 1..{} and 1..{}",
                             model.vertexCount(), model.edgeCount(), b.name, std::size_t{1} << b.massAddressBits,
                             std::size_t{1} << b.edgeAddressBits)};
  auto k = fixed::makeConstants(model, config);
  if (!k) return k.error();
  for (const auto& c : k->c) {
    if (c.w < 0 || c.w > 31) return Error{fmt::format("rtl engine: constant {} needs w = {}, outside 0..31", c.name, c.w)};
  }
  return chosen->make(model, b, config, *k);
}

}  // namespace rheo::rtl

namespace rheo {

void registerRtlEngine() {
  registerEngine("rtl", "the circuit's RTL (rtl/) on its Verilated model; prints measured clocks per step",
                 [](const Model& m, const EngineConfig& c) -> Result<std::unique_ptr<Engine>> {
                   // [rtl] modules, partition, axis choose P_M and the groups;
                   // the datapath's formats come from the scenario's [fixed].
                   std::int64_t modules = 1;
                   PartitionOptions po;
                   if (c.section != nullptr) {
                     const ConfigSection& s = *c.section;
                     auto n = s.integer("modules", 1);
                     if (!n) return n.error();
                     if (*n < 1) return Error{s.where("modules") + ": must be >= 1"};
                     modules = *n;
                     auto method = s.string("partition", "slab");
                     if (!method) return method.error();
                     auto pm = parsePartitionMethod(*method, s.where("partition"));
                     if (!pm) return pm.error();
                     po.method = *pm;
                     auto axis = s.string("axis", "auto");
                     if (!axis) return axis.error();
                     if (*axis == "x" || *axis == "y" || *axis == "z") {
                       po.axis = (*axis)[0] - 'x';
                     } else if (*axis != "auto") {
                       return Error{s.where("axis") + ": must be \"x\", \"y\", \"z\" or \"auto\", got \"" + *axis + "\""};
                     }
                     if (auto unknown = s.checkAllUsed(); !unknown) return unknown.error();
                   }
                   auto config = fixed::DatapathConfig::fromSection(c.find("fixed"));
                   if (!config) return config.error();
                   if (modules == 1) {
                     auto e = rtl::makeRtlEngine(m, *config);
                     if (!e) return e.error();
                     return std::unique_ptr<Engine>(std::move(*e));
                   }
                   po.parts = static_cast<int>(modules);
                   auto part = partitionMesh(m.mesh, po);
                   if (!part) return Error{"rtl engine: " + part.error().message};
                   auto e = rtl::makeRtlMultiEngine(m, *config, *part);
                   if (!e) return e.error();
                   return std::unique_ptr<Engine>(std::move(*e));
                 });
}

}  // namespace rheo
