// The engine "rtl": loads the object and constants through rheo_top's host
// port, runs one step per i_run (external loads are rewritten between steps
// when they change, as the PC would), reads the words back on demand.
#include "rtl_engine/rtl_engine.hpp"

#include <vector>

#include <fmt/format.h>

#include "Vrheo_top.h"
#include "engines/builtin.hpp"
#include "rheo/reference_engine.hpp"

namespace rheo::rtl {
namespace {

using fixed::Format;
using fixed::Reg;

enum Sel : std::uint8_t { kX = 0, kV, kFext, kFr, kFs, kFixed, kEdge, kU, kRegs };

std::uint64_t packVec(const std::int64_t w[3]) {
  std::uint64_t v = 0;
  for (int c = 0; c < 3; ++c) v |= (static_cast<std::uint64_t>(w[c]) & 0xFFFFu) << (16 * c);
  return v;
}
std::int64_t component(std::uint64_t word, int c) {
  return static_cast<std::int16_t>(static_cast<std::uint16_t>((word >> (16 * c)) & 0xFFFFu));
}

class RtlEngineImpl final : public RtlEngine {
 public:
  RtlEngineImpl(const Model& model, const fixed::DatapathConfig& config, const fixed::Constants& k)
      : model_(model), config_(config), constants_(k), top_(std::make_unique<Vrheo_top>()) {
    top_->i_rst = 1;
    tick();
    top_->i_rst = 0;
    tick();
    write(kRegs, 0, model.vertexCount());
    write(kRegs, 1, model.edgeCount());
    const fixed::Const order[6] = {fixed::Const::A, fixed::Const::B, fixed::Const::C2, fixed::Const::HTem,
                                   fixed::Const::Minv, fixed::Const::H};
    for (int i = 0; i < 6; ++i) {
      const auto& c = k[order[i]];
      write(kRegs, static_cast<std::uint32_t>(2 + i),
            (static_cast<std::uint64_t>(c.w) << 16) | (static_cast<std::uint64_t>(c.raw) & 0xFFFFu));
    }
    write(kRegs, 8, model.integrator == Integrator::Symplectic ? 1 : 0);
    for (std::size_t e = 0; e < model.edgeCount(); ++e) {
      const Edge& ed = model.mesh.edges[e];
      write(kEdge, static_cast<std::uint32_t>(e),
            (static_cast<std::uint64_t>(ed.b) << kMassAddressBits) | ed.a);
    }
    for (std::size_t i = 0; i < model.vertexCount(); ++i) {
      write(kFixed, static_cast<std::uint32_t>(i), model.fixed[i] ? 1 : 0);
      write(kFr, static_cast<std::uint32_t>(i), 0);
      write(kFs, static_cast<std::uint32_t>(i), 0);
    }
    setState(restState(model));
  }

  std::string_view name() const override { return "rtl"; }

  void setState(const State& s) override {
    const auto in = config_.inputRounding;
    for (std::size_t i = 0; i < model_.vertexCount(); ++i) {
      std::int64_t x[3], v[3];
      for (int c = 0; c < 3; ++c) {
        x[c] = fixed::fromDouble(s.x[i][c], config_.format(Reg::X), in);
        v[c] = fixed::fromDouble(s.v[i][c] * config_.r, config_.format(Reg::V), in);
      }
      write(kX, static_cast<std::uint32_t>(i), packVec(x));
      write(kV, static_cast<std::uint32_t>(i), packVec(v));
    }
    for (std::size_t k = 0; k < model_.edgeCount(); ++k) {
      const std::int64_t u = fixed::fromDouble(s.lv[k] - model_.restLength[k], config_.format(Reg::U), in);
      write(kU, static_cast<std::uint32_t>(k), static_cast<std::uint64_t>(u) & 0xFFFFu);
    }
    n_ = s.stepIndex;
    loadsKey_.clear();
  }

  void getState(State& s) const override {
    const std::size_t nm = model_.vertexCount(), ne = model_.edgeCount();
    s.x.resize(nm);
    s.v.resize(nm);
    s.lv.resize(ne);
    for (std::size_t i = 0; i < nm; ++i) {
      for (int c = 0; c < 3; ++c) {
        s.x[i][c] = fixed::toDouble(positionWord(i, c), config_.format(Reg::X));
        s.v[i][c] = fixed::toDouble(velocityWord(i, c), config_.format(Reg::V)) / config_.r;
      }
    }
    for (std::size_t k = 0; k < ne; ++k)
      s.lv[k] = model_.restLength[k] + fixed::toDouble(voigtWord(k), config_.format(Reg::U));
    s.stepIndex = n_;
  }

  std::optional<BlowUp> advance(std::int64_t steps) override {
    for (std::int64_t s = 0; s < steps; ++s) {
      updateLoads();
      top_->i_steps = 1;
      top_->i_run = 1;
      tick();
      top_->i_run = 0;
      do tick(); while (!top_->o_idle);
      cycles_ = top_->o_cycles;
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
    const std::int64_t planner = static_cast<std::int64_t>(model_.edgeCount() + model_.vertexCount()) + 90 + 8;
    return {fmt::format("rtl: measured {} clocks per step (n_e {} + n_m {} + pipeline {}); planner eq. (14)-(16) "
                        "with d_te 90, d_mm 8: {} (difference {})",
                        cycles_, model_.edgeCount(), model_.vertexCount(),
                        cycles_ - static_cast<std::int64_t>(model_.edgeCount() + model_.vertexCount()), planner,
                        cycles_ - planner)};
  }

  std::int64_t positionWord(std::size_t i, int c) const override { return component(read(kX, i), c); }
  std::int64_t velocityWord(std::size_t i, int c) const override { return component(read(kV, i), c); }
  std::int64_t voigtWord(std::size_t k) const override { return component(read(kU, k), 0); }
  std::int64_t cyclesLastStep() const override { return cycles_; }

 private:
  void tick() const {
    top_->i_clk = 0;
    top_->eval();
    top_->i_clk = 1;
    top_->eval();
  }
  void write(std::uint8_t sel, std::size_t addr, std::uint64_t data) {
    top_->i_host_sel = sel;
    top_->i_host_addr = static_cast<std::uint16_t>(addr);
    top_->i_host_wdata = data;
    top_->i_host_we = 1;
    tick();
    top_->i_host_we = 0;
  }
  std::uint64_t read(std::uint8_t sel, std::size_t addr) const {
    top_->i_host_sel = sel;
    top_->i_host_addr = static_cast<std::uint16_t>(addr);
    tick();
    return top_->o_host_rdata;
  }
  void updateLoads() {
    const double t = model_.timeAt(n_);
    std::vector<bool> key(model_.loads.size());
    for (std::size_t l = 0; l < model_.loads.size(); ++l) key[l] = model_.loads[l].activeAt(t);
    if (key == loadsKey_) return;
    loadsKey_ = key;
    std::vector<Vec3> sum(model_.vertexCount(), Vec3{});
    accumulateLoads(model_, t, sum);
    const double r2 = config_.r * config_.r;
    for (std::size_t i = 0; i < model_.vertexCount(); ++i) {
      std::int64_t w[3];
      for (int c = 0; c < 3; ++c)
        w[c] = fixed::fromDouble(sum[i][c] * r2, config_.format(Reg::Fext), config_.inputRounding);
      write(kFext, i, packVec(w));
    }
  }

  const Model& model_;
  fixed::DatapathConfig config_;
  fixed::Constants constants_;
  std::unique_ptr<Vrheo_top> top_;
  std::int64_t n_ = 0;
  std::int64_t cycles_ = 0;
  std::vector<bool> loadsKey_;
};

}  // namespace

Result<std::unique_ptr<RtlEngine>> makeRtlEngine(const Model& model, const fixed::DatapathConfig& config) {
  if (auto ok = config.validate(); !ok) return Error{"rtl engine: " + ok.error().message};
  for (int r = 0; r < fixed::kRegCount; ++r) {
    const Format want = static_cast<Reg>(r) == Reg::Lensq ? Format{32, 16} : fixed::kQ7_8;
    const Format& f = config.formats[r];
    if (f != want)
      return Error{fmt::format("rtl engine: register {} is {} {} {}; this RTL build is Q7.8 (lensq 32/16), "
                               "half-up, wrap", fixed::regName(static_cast<Reg>(r)), fixed::formatName(f),
                               fixed::roundingName(f.rounding), fixed::overflowName(f.overflow))};
  }
  if (config.constantWidth != 16) return Error{"rtl engine: constant_width must be 16"};
  if (config.tem != fixed::TemMode::Fixed) return Error{"rtl engine: the TEM runs in the circuit (tem = fixed)"};
  if (model.vertexCount() == 0 || model.vertexCount() > (1u << kMassAddressBits) || model.edgeCount() == 0 ||
      model.edgeCount() > (1u << kEdgeAddressBits))
    return Error{fmt::format("rtl engine: {} masses and {} edges; this build holds 1..{} and 1..{}",
                             model.vertexCount(), model.edgeCount(), 1u << kMassAddressBits,
                             1u << kEdgeAddressBits)};
  auto k = fixed::makeConstants(model, config);
  if (!k) return k.error();
  for (const auto& c : k->c) {
    if (c.w < 0 || c.w > 31) return Error{fmt::format("rtl engine: constant {} needs w = {}, outside 0..31", c.name, c.w)};
  }
  return std::unique_ptr<RtlEngine>(std::make_unique<RtlEngineImpl>(model, config, *k));
}

}  // namespace rheo::rtl

namespace rheo {

void registerRtlEngine() {
  registerEngine("rtl", "the circuit's RTL (rtl/) on its Verilated model; prints measured clocks per step",
                 [](const Model& m, const EngineConfig& c) -> Result<std::unique_ptr<Engine>> {
                   auto config = fixed::DatapathConfig::fromSection(c.section);
                   if (!config) return config.error();
                   auto e = rtl::makeRtlEngine(m, *config);
                   if (!e) return e.error();
                   return std::unique_ptr<Engine>(std::move(*e));
                 });
}

}  // namespace rheo
