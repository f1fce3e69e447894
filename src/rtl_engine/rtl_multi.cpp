// The engine "rtl" with P_M > 1 (docs/rtl.md "Parallel Main modules"): the
// object split by the partition library, each group loaded into its module of
// rheo_multi_top with the host's slot programs (schedule.cpp), run one step
// per i_run, words read back from the module that holds them.
#include <array>
#include <vector>

#include <fmt/format.h>

#include "Vrheo_multi_top_p1.h"
#include "Vrheo_multi_top_p2.h"
#include "Vrheo_multi_top_p4.h"
#include "rheo/hw/device.hpp"
#include "rheo/hw/model.hpp"
#include "rheo/fixed/engine.hpp"
#include "rheo/reference_engine.hpp"
#include "rtl_engine/rtl_engine.hpp"

namespace rheo::rtl {
namespace {

using fixed::Reg;

enum Sel : std::uint8_t { kX = 0, kV, kFext, kFr, kFs, kFixed, kEdge, kU, kRegs };

template <class Top>
struct MultiPort {
  std::unique_ptr<Top> top = std::make_unique<Top>();

  void tick() const {
    top->i_clk = 0;
    top->eval();
    top->i_clk = 1;
    top->eval();
  }
  void reset() const {
    forget();
    top->i_rst = 1;
    tick();
    top->i_rst = 0;
    tick();
  }
  void write(std::uint32_t module, std::uint8_t sel, std::size_t addr, std::uint64_t data) const {
    forget();
    top->i_host_mod = static_cast<std::uint8_t>(module);
    top->i_host_sel = sel;
    top->i_host_addr = static_cast<std::uint16_t>(addr);
    top->i_host_wdata = data;
    top->i_host_we = 1;
    tick();
    top->i_host_we = 0;
  }
  // A read of the word last read from the same memory returns it again
  // without a clock (the three components of x or v are one word); writes
  // and runs forget them.
  std::uint64_t read(std::uint32_t module, std::uint8_t sel, std::size_t addr) const {
    Cached& c = cache[sel & 15u];
    if (c.valid && c.module == module && c.addr == addr) return c.word;
    top->i_host_mod = static_cast<std::uint8_t>(module);
    top->i_host_sel = sel;
    top->i_host_addr = static_cast<std::uint16_t>(addr);
    tick();
    c = Cached{true, module, addr, top->o_host_rdata};
    return c.word;
  }
  void forget() const {
    for (Cached& c : cache) c.valid = false;
  }
  struct Cached {
    bool valid = false;
    std::uint32_t module = 0;
    std::size_t addr = 0;
    std::uint64_t word = 0;
  };
  mutable std::array<Cached, 16> cache{};
};

template <class Top>
class RtlMultiEngineImpl final : public RtlEngine {
 public:
  RtlMultiEngineImpl(const Model& model, const RtlBuild& build, const fixed::DatapathConfig& config,
                     const fixed::Constants& k, Partition partition, Schedule schedule)
      : model_(model),
        build_(build),
        config_(config),
        partition_(std::move(partition)),
        schedule_(std::move(schedule)) {
    port_.reset();
    const auto P = static_cast<std::uint32_t>(schedule_.modules);
    for (std::uint32_t g = 0; g < P; ++g) port_.write(g, kRegs, 0, schedule_.masses[g]);
    port_.write(0, kRegs, 1, schedule_.slotsPerStep);
    port_.write(0, kRegs, 9, schedule_.largestGroup);
    const fixed::Const order[6] = {fixed::Const::A,    fixed::Const::B,    fixed::Const::C2,
                                   fixed::Const::HTem, fixed::Const::Minv, fixed::Const::H};
    for (int i = 0; i < 6; ++i) {
      const auto& c = k[order[i]];
      port_.write(0, kRegs, static_cast<std::uint32_t>(2 + i),
                  (static_cast<std::uint64_t>(c.w) << 16) | (static_cast<std::uint64_t>(c.raw) & 0xFFFFu));
    }
    port_.write(0, kRegs, 8, model.integrator == Integrator::Symplectic ? 1 : 0);
    for (std::uint32_t g = 0; g < P; ++g) {
      for (std::size_t t = 0; t < schedule_.slotsPerStep; ++t) {
        const Slot& sl = schedule_.slots[g][t];
        port_.write(g, kEdge, t,
                    (static_cast<std::uint64_t>(sl.kind) << 48) | (static_cast<std::uint64_t>(sl.src) << 32) |
                        (static_cast<std::uint64_t>(sl.b) << build.massAddressBits) | sl.a);
      }
    }
    for (std::size_t i = 0; i < model.vertexCount(); ++i) {
      const std::uint32_t g = schedule_.module[i], a = schedule_.address[i];
      port_.write(g, kFixed, a, model.fixed[i] ? 1 : 0);
      port_.write(g, kFr, a, 0);
      port_.write(g, kFs, a, 0);
    }
    setState(restState(model));
  }

  std::string_view name() const override { return "rtl"; }
  const RtlBuild& build() const override { return build_; }
  const Schedule* schedule() const override { return &schedule_; }
  const Partition* partition() const override { return &partition_; }

  void setState(const State& s) override {
    const auto in = config_.inputRounding;
    for (std::size_t i = 0; i < model_.vertexCount(); ++i) {
      std::int64_t x[3], v[3];
      for (int c = 0; c < 3; ++c) {
        x[c] = fixed::fromDouble(s.x[i][c], config_.format(Reg::X), in);
        v[c] = fixed::fromDouble(s.v[i][c] * config_.r, config_.format(Reg::V), in);
      }
      port_.write(schedule_.module[i], kX, schedule_.address[i], packVec(x));
      port_.write(schedule_.module[i], kV, schedule_.address[i], packVec(v));
    }
    for (std::size_t k = 0; k < model_.edgeCount(); ++k) {
      const std::int64_t u = fixed::fromDouble(s.lv[k] - model_.restLength[k], config_.format(Reg::U), in);
      port_.write(schedule_.edgeModule[k], kU, schedule_.edgeSlot[k], static_cast<std::uint64_t>(u) & mask());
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
      port_.forget();
      port_.top->i_steps = 1;
      port_.top->i_run = 1;
      port_.tick();
      port_.top->i_run = 0;
      do port_.tick();
      while (!port_.top->o_idle);
      cycles_ = port_.top->o_cycles;
      ++n_;
    }
    return std::nullopt;
  }

  std::int64_t stepIndex() const override { return n_; }

  std::uint64_t stateHash() const override {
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
    std::vector<std::string> out;
    const auto plan = hw::makePlan(partition_, hw::paperHardware());
    out.push_back(
        fmt::format("rtl: build {} with {} Main modules, partition {} ({} crossing edges); measured {} "
                    "clocks per step (slots {} + d_te {} + largest group {} + d_mm {})",
                    build_.name, schedule_.modules, partition_.description, partition_.edgesCrossing, cycles_,
                    schedule_.slotsPerStep, build_.dTe, schedule_.largestGroup, build_.dMm));
    if (plan) {
      out.push_back(
          fmt::format("rtl: planner, slowest module: {} clocks per step (measured - planner = {}); "
                      "eq. (14)-(16) averaged: {}",
                      plan->bottleneck.cyclesTotal, static_cast<double>(cycles_) - plan->bottleneck.cyclesTotal,
                      plan->model.cyclesTotal));
    }
    return out;
  }

  std::int64_t positionWord(std::size_t i, int c) const override {
    return component(port_.read(schedule_.module[i], kX, schedule_.address[i]), c);
  }
  std::int64_t velocityWord(std::size_t i, int c) const override {
    return component(port_.read(schedule_.module[i], kV, schedule_.address[i]), c);
  }
  std::int64_t voigtWord(std::size_t k) const override {
    return component(port_.read(schedule_.edgeModule[k], kU, schedule_.edgeSlot[k]), 0);
  }
  std::int64_t cyclesLastStep() const override { return cycles_; }

 private:
  std::uint64_t mask() const { return (std::uint64_t{1} << build_.width) - 1; }
  std::uint64_t packVec(const std::int64_t w[3]) const {
    std::uint64_t v = 0;
    for (int c = 0; c < 3; ++c) v |= (static_cast<std::uint64_t>(w[c]) & mask()) << (build_.width * c);
    return v;
  }
  std::int64_t component(std::uint64_t word, int c) const {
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
      port_.write(schedule_.module[i], kFext, schedule_.address[i], packVec(w));
    }
  }

  const Model& model_;
  RtlBuild build_;
  fixed::DatapathConfig config_;
  Partition partition_;
  Schedule schedule_;
  MultiPort<Top> port_;
  std::int64_t n_ = 0;
  std::int64_t cycles_ = 0;
  std::vector<bool> loadsKey_;
};

template <class Top>
RtlBuild readMultiBuild(std::string name) {
  MultiPort<Top> p;
  p.reset();
  const std::uint64_t b = p.read(0, kRegs, 2);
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
  r.dTe = static_cast<std::int64_t>(p.read(0, kRegs, 0));
  r.dMm = static_cast<std::int64_t>(p.read(0, kRegs, 1));
  r.modules = static_cast<int>(p.read(0, kRegs, 3));
  return r;
}

struct MultiEntry {
  RtlBuild build;
  std::unique_ptr<RtlEngine> (*make)(const Model&, const RtlBuild&, const fixed::DatapathConfig&,
                                     const fixed::Constants&, Partition, Schedule);
};

template <class Top>
MultiEntry multiEntry(const char* name) {
  return MultiEntry{readMultiBuild<Top>(name),
                    [](const Model& m, const RtlBuild& b, const fixed::DatapathConfig& c, const fixed::Constants& k,
                       Partition p, Schedule s) -> std::unique_ptr<RtlEngine> {
                      return std::make_unique<RtlMultiEngineImpl<Top>>(m, b, c, k, std::move(p), std::move(s));
                    }};
}

const std::vector<MultiEntry>& multiEntries() {
  static const std::vector<MultiEntry> all = {multiEntry<Vrheo_multi_top_p1>("q7_8_p1"),
                                              multiEntry<Vrheo_multi_top_p2>("q7_8_p2"),
                                              multiEntry<Vrheo_multi_top_p4>("q7_8_p4")};
  return all;
}

}  // namespace

const std::vector<RtlBuild>& rtlMultiBuilds() {
  static const std::vector<RtlBuild> all = [] {
    std::vector<RtlBuild> v;
    for (const MultiEntry& e : multiEntries()) v.push_back(e.build);
    return v;
  }();
  return all;
}

Result<std::unique_ptr<RtlEngine>> makeRtlMultiEngine(const Model& model, const fixed::DatapathConfig& config,
                                                      const Partition& partition) {
  if (auto ok = config.validate(); !ok) return Error{"rtl engine: " + ok.error().message};
  const MultiEntry* chosen = nullptr;
  std::string have;
  for (const MultiEntry& e : multiEntries()) {
    have += fmt::format("{}{}", have.empty() ? "" : ", ", e.build.modules);
    if (e.build.modules == partition.parts) chosen = &e;
  }
  if (chosen == nullptr)
    return Error{fmt::format("rtl engine: no build with {} Main modules (builds: {})", partition.parts, have)};
  const RtlBuild& b = chosen->build;
  if (const std::string m = buildMismatch(b, config); !m.empty())
    return Error{fmt::format("rtl engine: build {} does not compute this [fixed] configuration: {}", b.name, m)};
  if (partition.vertexCount() != model.vertexCount() || partition.edgeCount() != model.edgeCount())
    return Error{"rtl engine: the partition is not of this model"};
  Schedule s = makeSchedule(model.mesh.edges, partition);
  if (s.largestGroup > (std::size_t{1} << b.massAddressBits) || s.slotsPerStep == 0 ||
      s.slotsPerStep > (std::size_t{1} << b.edgeAddressBits))
    return Error{fmt::format("rtl engine: a module gets {} masses and {} slots; build {} holds 1..{} and 1..{}",
                             s.largestGroup, s.slotsPerStep, b.name, std::size_t{1} << b.massAddressBits,
                             std::size_t{1} << b.edgeAddressBits)};
  auto k = fixed::makeConstants(model, config);
  if (!k) return k.error();
  for (const auto& c : k->c) {
    if (c.w < 0 || c.w > 31)
      return Error{fmt::format("rtl engine: constant {} needs w = {}, outside 0..31", c.name, c.w)};
  }
  return chosen->make(model, b, config, *k, partition, std::move(s));
}

}  // namespace rheo::rtl
