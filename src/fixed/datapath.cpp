// Register and constant tables of the datapath, the [fixed] table parser,
// the configuration checks and the cost model.
#include "rheo/fixed/datapath.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

namespace rheo::fixed {
namespace {

constexpr std::array<std::string_view, kRegCount> kRegNames = {
    "x", "v", "u", "fext", "facc", "xrel", "vrel", "lensq", "len", "linv", "e", "dl",
    "au", "bdl", "dlv", "slip", "f", "fe", "du", "fsum", "acc", "dv", "dx", "uq", "vq"};

constexpr std::array<SignalClass, kRegCount> kRegClasses = {
    SignalClass::Position, SignalClass::Velocity, SignalClass::Voigt, SignalClass::Force, SignalClass::Force,
    SignalClass::Position, SignalClass::Velocity, SignalClass::Product, SignalClass::Length, SignalClass::Length,
    SignalClass::Product, SignalClass::Velocity, SignalClass::Velocity, SignalClass::Velocity, SignalClass::Velocity,
    SignalClass::Velocity, SignalClass::Force, SignalClass::Force, SignalClass::Voigt, SignalClass::Force,
    SignalClass::Force, SignalClass::Velocity, SignalClass::Position, SignalClass::Voigt, SignalClass::Velocity};

constexpr std::array<std::string_view, kClassCount> kClassNames = {"position", "velocity", "force",
                                                                   "length", "voigt", "product"};
constexpr std::array<std::string_view, kConstCount> kConstNames = {"h", "minv", "a", "b", "c2", "h_tem"};

int wideBitsOfSum(const Format& a, const Format& b) {
  return std::max(a.width - a.frac, b.width - b.frac) + std::max(a.frac, b.frac) + 1;
}

Result<Format> readFormat(const ConfigSection& s, const std::string& key, Format base) {
  auto v = s.numbers(key, {});
  if (!v) return v.error();
  if (v->size() != 2) return Error{s.where(key) + ": expected [width, fraction bits]"};
  const double w = (*v)[0], f = (*v)[1];
  if (w != std::floor(w) || f != std::floor(f)) return Error{s.where(key) + ": width and fraction bits must be integers"};
  if (w < 2 || w > kMaxWidth) return Error{s.where(key) + fmt::format(": width must be 2..{}", kMaxWidth)};
  if (f < -w || f > w + 24) return Error{s.where(key) + ": fraction bits must be in [-width, width + 24]"};
  base.width = static_cast<int>(w);
  base.frac = static_cast<int>(f);
  return base;
}

}  // namespace

std::string_view regName(Reg r) { return kRegNames[static_cast<int>(r)]; }
std::optional<Reg> parseReg(std::string_view name) {
  for (int i = 0; i < kRegCount; ++i) {
    if (kRegNames[i] == name) return static_cast<Reg>(i);
  }
  return std::nullopt;
}
int regComponents(Reg r) {
  switch (r) {
    case Reg::U: case Reg::Lensq: case Reg::Len: case Reg::Linv: case Reg::Dl: case Reg::Au: case Reg::Bdl:
    case Reg::Dlv: case Reg::Slip: case Reg::F: case Reg::Du: case Reg::Uq:
      return 1;
    default:
      return 3;
  }
}
std::string_view className(SignalClass c) { return kClassNames[static_cast<int>(c)]; }
std::optional<SignalClass> parseClass(std::string_view name) {
  for (int i = 0; i < kClassCount; ++i) {
    if (kClassNames[i] == name) return static_cast<SignalClass>(i);
  }
  return std::nullopt;
}
SignalClass regClass(Reg r) { return kRegClasses[static_cast<int>(r)]; }
std::string_view constName(Const c) { return kConstNames[static_cast<int>(c)]; }

DatapathConfig::DatapathConfig() {
  formats.fill(kQ7_8);
  format(Reg::Lensq) = Format{32, 16, Rounding::HalfUp, Overflow::Wrap};
  handW.fill(kAuto);
}

void DatapathConfig::setModes(Rounding rounding, Overflow overflow) {
  for (Format& f : formats) {
    f.rounding = rounding;
    f.overflow = overflow;
  }
}

Result<DatapathConfig> DatapathConfig::fromSection(const ConfigSection* section) {
  DatapathConfig c;
  if (section == nullptr) return c;
  const ConfigSection& s = *section;
  auto r = s.number("r", c.r);
  if (!r) return r.error();
  if (!(*r > 0.0) || !std::isfinite(*r)) return Error{s.where("r") + ": must be > 0"};
  c.r = *r;

  auto rounding = s.string("rounding", "half-up");
  if (!rounding) return rounding.error();
  auto rmode = parseRounding(*rounding);
  if (!rmode) return Error{s.where("rounding") + ": expected truncate, half-up or half-even, got \"" + *rounding + "\""};
  auto overflow = s.string("overflow", "wrap");
  if (!overflow) return overflow.error();
  auto omode = parseOverflow(*overflow);
  if (!omode) return Error{s.where("overflow") + ": expected wrap or saturate, got \"" + *overflow + "\""};
  c.setModes(*rmode, *omode);

  // Formats: default < class < register.
  if (s.has("format")) {
    auto f = readFormat(s, "format", c.formats[0]);
    if (!f) return f.error();
    for (int i = 0; i < kRegCount; ++i) {
      if (static_cast<Reg>(i) != Reg::Lensq) c.formats[i] = *f;
    }
    // The squared length keeps twice the length's fraction bits by default.
    c.format(Reg::Lensq) = Format{std::min(kMaxWidth, 2 * f->width), 2 * f->frac, *rmode, *omode};
  }
  for (int k = 0; k < kClassCount; ++k) {
    const std::string key = "class." + std::string(kClassNames[k]);
    if (!s.has(key)) continue;
    auto f = readFormat(s, key, c.formats[0]);
    if (!f) return f.error();
    for (int i = 0; i < kRegCount; ++i) {
      if (kRegClasses[i] == static_cast<SignalClass>(k)) c.formats[i] = *f;
    }
  }
  for (const auto& [key, value] : s.values()) {
    if (key.rfind("formats.", 0) != 0) continue;
    auto reg = parseReg(std::string_view(key).substr(8));
    if (!reg) return Error{s.where(key) + ": unknown register (see docs/fixed-point.md section 3)"};
    auto f = readFormat(s, key, c.format(*reg));
    if (!f) return f.error();
    c.format(*reg) = *f;
  }
  for (const auto& [key, value] : s.values()) {
    if (key.rfind("class.", 0) == 0 && !parseClass(std::string_view(key).substr(6)))
      return Error{s.where(key) + ": unknown signal class (position, velocity, force, length, voigt, product)"};
  }

  auto cw = s.integer("constant_width", c.constantWidth);
  if (!cw) return cw.error();
  if (*cw < 4 || *cw > kMaxWidth) return Error{s.where("constant_width") + fmt::format(": must be 4..{}", kMaxWidth)};
  c.constantWidth = static_cast<int>(*cw);
  for (auto [key, target] : {std::pair{"constant_rounding", &c.constantRounding}, std::pair{"input_rounding", &c.inputRounding}}) {
    auto v = s.string(key, std::string(roundingName(*target)));
    if (!v) return v.error();
    auto m = parseRounding(*v);
    if (!m) return Error{s.where(key) + ": expected truncate, half-up or half-even"};
    *target = *m;
  }
  auto om = s.boolean("optimize_mpm", c.optimizeMpm);
  if (!om) return om.error();
  c.optimizeMpm = *om;
  auto ot = s.boolean("optimize_tem", c.optimizeTem);
  if (!ot) return ot.error();
  c.optimizeTem = *ot;
  for (int k = 0; k < kConstCount; ++k) {
    const std::string key = "w." + std::string(kConstNames[k]);
    auto w = s.integer(key, kAuto);
    if (!w) return w.error();
    if (*w != kAuto && (*w < -c.constantWidth || *w > 2 * std::int64_t{c.constantWidth}))
      return Error{s.where(key) + ": w out of range"};
    c.handW[k] = static_cast<int>(*w);
  }
  auto tem = s.string("tem", "fixed");
  if (!tem) return tem.error();
  if (*tem != "fixed" && *tem != "float") return Error{s.where("tem") + ": expected fixed or float"};
  c.tem = *tem == "float" ? TemMode::Float : TemMode::Fixed;
  auto fatal = s.boolean("fatal_overflow", c.fatalOverflow);
  if (!fatal) return fatal.error();
  c.fatalOverflow = *fatal;
  auto maxOvf = s.integer("max_overflows", c.maxOverflows);
  if (!maxOvf) return maxOvf.error();
  if (*maxOvf < -1) return Error{s.where("max_overflows") + ": must be >= 0 (or -1: no bound)"};
  c.maxOverflows = *maxOvf;
  auto trace = s.string("trace", "");
  if (!trace) return trace.error();
  c.tracePath = *trace;
  auto level = s.string("trace_level", "all");
  if (!level) return level.error();
  if (*level == "state") c.traceLevel = TraceLevel::State;
  else if (*level == "ram") c.traceLevel = TraceLevel::Ram;
  else if (*level == "all") c.traceLevel = TraceLevel::All;
  else return Error{s.where("trace_level") + ": expected state, ram or all"};
  auto ts = s.integer("trace_steps", -1);
  if (!ts) return ts.error();
  c.traceSteps = *ts;

  if (auto used = s.checkAllUsed(); !used) return used.error();
  if (auto ok = c.validate(); !ok) return Error{s.origin() + ": [fixed]: " + ok.error().message};
  return c;
}

Status DatapathConfig::validate() const {
  for (int i = 0; i < kRegCount; ++i) {
    const Format& f = formats[i];
    if (f.width < 2 || f.width > kMaxWidth)
      return Error{fmt::format("register {}: width {} not in 2..{}", kRegNames[i], f.width, kMaxWidth)};
  }
  const Format& lensq = format(Reg::Lensq);
  const Format& len = format(Reg::Len);
  if (2 * len.frac < lensq.frac)
    return Error{fmt::format("square root: lensq has {} fraction bits, more than twice len's {}", lensq.frac, len.frac)};
  if (SqrtOperator::make(lensq, len).radicandBits > kMaxWideBits)
    return Error{"square root: radicand wider than 62 bits"};
  if (len.frac + format(Reg::Linv).frac + 1 > kMaxWideBits) return Error{"divider: more than 62 quotient bits"};
  // Every product and sum must fit kMaxWideBits, including the left shift
  // that a register with more fraction bits than its input applies.
  const int cw = constantWidth;
  const auto prod = [](int wa, int wb) { return wa + wb; };
  int widest = 0;
  const auto w = [this](Reg reg) { return format(reg).width; };
  widest = std::max({widest, prod(w(Reg::Xrel), w(Reg::Xrel)) + 2, prod(w(Reg::Linv), w(Reg::Xrel)),
                     prod(w(Reg::E), w(Reg::Vrel)) + 2, prod(w(Reg::F), w(Reg::E)), prod(cw, w(Reg::Uq)),
                     prod(cw, w(Reg::Dl)), prod(cw, w(Reg::Slip)), prod(cw, w(Reg::Dlv)), prod(cw, w(Reg::Fsum)),
                     prod(cw, w(Reg::Acc)), prod(cw, w(Reg::Vq))});
  widest = std::max({widest, wideBitsOfSum(format(Reg::Au), format(Reg::Bdl)),
                     wideBitsOfSum(format(Reg::Dl), format(Reg::Dlv)), wideBitsOfSum(format(Reg::U), format(Reg::Du)),
                     wideBitsOfSum(format(Reg::Facc), format(Reg::Fe)),
                     wideBitsOfSum(format(Reg::Facc), format(Reg::Fext)) + 1,
                     wideBitsOfSum(format(Reg::V), format(Reg::Dv)), wideBitsOfSum(format(Reg::X), format(Reg::Dx))});
  if (widest > kMaxWideBits) return Error{fmt::format("an intermediate needs {} bits (at most {})", widest, kMaxWideBits)};
  return okStatus();
}

std::string DatapathConfig::toToml() const {
  std::string out = "[fixed]\n";
  out += fmt::format("r = {}\nrounding = \"{}\"\noverflow = \"{}\"\n", r, roundingName(formats[0].rounding),
                     overflowName(formats[0].overflow));
  out += fmt::format("constant_width = {}\nconstant_rounding = \"{}\"\ninput_rounding = \"{}\"\n", constantWidth,
                     roundingName(constantRounding), roundingName(inputRounding));
  out += fmt::format("optimize_mpm = {}\noptimize_tem = {}\n", optimizeMpm, optimizeTem);
  if (tem == TemMode::Float) out += "tem = \"float\"\n";
  for (int k = 0; k < kConstCount; ++k) {
    if (handW[k] != kAuto) out += fmt::format("w.{} = {}\n", kConstNames[k], handW[k]);
  }
  for (int i = 0; i < kRegCount; ++i)
    out += fmt::format("formats.{} = [{}, {}]\n", kRegNames[i], formats[i].width, formats[i].frac);
  return out;
}

Result<Constants> makeConstants(const Model& model, const DatapathConfig& config) {
  if (model.vertexCount() == 0) return Error{"fixed engine: the model has no vertices"};
  const double m = model.mass[0];
  for (double mi : model.mass) {
    if (mi != m) return Error{"fixed engine: all masses must be equal (the circuit multiplies by one m_inv)"};
  }
  const Material mat = model.material.empty() ? Material{} : model.material[0];
  for (const Material& mk : model.material) {
    if (!(mk == mat)) return Error{"fixed engine: all edges must share one material (the circuit's constants A, B, c2)"};
  }
  const double r = config.r;
  const EdgeCoefficients<double> k = edgeCoefficients(mat);
  // Table 1: t -> t/r, k -> k r^2, c -> c r; so A -> A r, B unchanged, h -> h/r.
  const std::array<double, kConstCount> values = {model.step / r, 1.0 / m, k.a * r, k.b, -k.c2 * r, model.step / r};
  const std::array<bool, kConstCount> optimized = {config.optimizeMpm, config.optimizeMpm, config.optimizeTem,
                                                   config.optimizeTem, config.optimizeTem, config.optimizeTem};
  Constants out;
  for (int i = 0; i < kConstCount; ++i) {
    int w = config.constantWidth / 2;  // plain: the datapath's Q7.8-style word
    if (config.handW[i] != DatapathConfig::kAuto) {
      w = config.handW[i];
    } else if (optimized[i]) {
      w = ConstantMultiplier::optimalPoint(values[i], config.constantWidth, config.constantRounding);
    }
    out.c[i] = ConstantMultiplier::make(std::string(kConstNames[i]), values[i], config.constantWidth, w,
                                        config.constantRounding);
    if (out.c[i].overflowed)
      return Error{fmt::format("fixed engine: constant {} = {} does not fit {} bits with w = {}", kConstNames[i],
                               values[i], config.constantWidth, w)};
  }
  return out;
}

DatapathCost datapathCost(const DatapathConfig& config) {
  DatapathCost c;
  for (int i = 0; i < kRegCount; ++i) c.registerBits += config.formats[i].width * regComponents(static_cast<Reg>(i));
  const auto w = [&](Reg r) { return config.format(r).width; };
  c.ramBitsPerVertex = 3 * (w(Reg::X) + w(Reg::V) + w(Reg::Fext) + 2 * w(Reg::Facc));
  c.ramBitsPerEdge = w(Reg::U);
  c.multipliers = 25;
  const int cw = config.constantWidth;
  c.widestMultiplierInput = std::max({w(Reg::Xrel), w(Reg::Linv), w(Reg::E), w(Reg::Vrel), w(Reg::F), cw, w(Reg::Uq),
                                      w(Reg::Dl), w(Reg::Slip), w(Reg::Dlv), w(Reg::Fsum), w(Reg::Acc), w(Reg::Vq)});
  c.fits18x18 = c.widestMultiplierInput <= 18;
  return c;
}

}  // namespace rheo::fixed
