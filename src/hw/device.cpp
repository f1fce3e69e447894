// Device and circuit descriptions: defaults, one table of keys shared by
// files, scenario sections and --set, and the derived resource figures.
#include "rheo/hw/device.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <type_traits>
#include <variant>

#include "rheo/config.hpp"

namespace rheo::hw {
namespace {

/// One key: its name, how to read it from a section, how to print it.
struct Key {
  const char* name;
  std::function<Status(const ConfigSection&, Hardware&)> read;
  std::function<std::string(const Hardware&)> print;
};

/// A whole number as TOML writes it.
std::string printValue(std::int64_t v) { return std::to_string(v); }

/// A number as TOML reads it back exactly (17 digits, always with a point).
std::string printValue(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  std::string t = o.str();
  if (t.find_first_of(".e") == std::string::npos) t += ".0";
  return t;
}

/// The key of a number field: std::int64_t fields read as integers, double
/// fields as numbers.
template <class Member>
Key numericKey(const char* name, Member member) {
  return {name,
          [=](const ConfigSection& s, Hardware& hw) -> Status {
            auto& field = std::invoke(member, hw);
            auto v = [&] {
              if constexpr (std::is_floating_point_v<std::remove_reference_t<decltype(field)>>)
                return s.number(name, field);
              else
                return s.integer(name, field);
            }();
            if (!v) return v.error();
            field = *v;
            return okStatus();
          },
          [=](const Hardware& hw) { return printValue(std::invoke(member, const_cast<Hardware&>(hw))); }};
}

const std::vector<Key>& keys() {
  static const std::vector<Key> table = [] {
    std::vector<Key> k;
    k.push_back({"device.name",
                 [](const ConfigSection& s, Hardware& hw) -> Status {
                   auto v = s.string("device.name", hw.device.name);
                   if (!v) return v.error();
                   hw.device.name = *v;
                   return okStatus();
                 },
                 [](const Hardware& hw) { return "\"" + hw.device.name + "\""; }});
    k.push_back(numericKey("device.bram_count", [](Hardware& h) -> auto& { return h.device.bramCount; }));
    k.push_back(numericKey("device.bram_words", [](Hardware& h) -> auto& { return h.device.bramWords; }));
    k.push_back(numericKey("device.bram_bits", [](Hardware& h) -> auto& { return h.device.bramBits; }));
    k.push_back(numericKey("device.multipliers", [](Hardware& h) -> auto& { return h.device.multipliers; }));
    k.push_back(numericKey("device.slices", [](Hardware& h) -> auto& { return h.device.slices; }));
    k.push_back(numericKey("device.flip_flops", [](Hardware& h) -> auto& { return h.device.flipFlops; }));
    k.push_back(numericKey("circuit.d_te", [](Hardware& h) -> auto& { return h.circuit.dTe; }));
    k.push_back(numericKey("circuit.d_mm", [](Hardware& h) -> auto& { return h.circuit.dMm; }));
    k.push_back(numericKey("circuit.clock_hz", [](Hardware& h) -> auto& { return h.circuit.clockHz; }));
    k.push_back(numericKey("circuit.routed_clock_hz", [](Hardware& h) -> auto& { return h.circuit.routedClockHz; }));
    k.push_back(numericKey("circuit.modules", [](Hardware& h) -> auto& { return h.circuit.modules; }));
    k.push_back(numericKey("circuit.modules_per_chip", [](Hardware& h) -> auto& { return h.circuit.modulesPerChip; }));
    k.push_back(numericKey("circuit.word_bits", [](Hardware& h) -> auto& { return h.circuit.wordBits; }));
    k.push_back(numericKey("circuit.mass_words", [](Hardware& h) -> auto& { return h.circuit.massWords; }));
    k.push_back(numericKey("circuit.edge_words", [](Hardware& h) -> auto& { return h.circuit.edgeWords; }));
    k.push_back(numericKey("circuit.edge_ram_ratio", [](Hardware& h) -> auto& { return h.circuit.edgeRamRatio; }));
    k.push_back({"circuit.ram_layout",
                 [](const ConfigSection& s, Hardware& hw) -> Status {
                   auto v = s.string("circuit.ram_layout", ramLayoutName(hw.circuit.ramLayout));
                   if (!v) return v.error();
                   if (*v == "sets") hw.circuit.ramLayout = RamLayout::Sets;
                   else if (*v == "exact") hw.circuit.ramLayout = RamLayout::Exact;
                   else return Error{s.where("circuit.ram_layout") + ": must be \"sets\" or \"exact\", got \"" + *v + "\""};
                   return okStatus();
                 },
                 [](const Hardware& hw) { return std::string("\"") + ramLayoutName(hw.circuit.ramLayout) + "\""; }});
    k.push_back(numericKey("circuit.crossing_clocks", [](Hardware& h) -> auto& { return h.circuit.crossingClocks; }));
    k.push_back(numericKey("circuit.transfer_words", [](Hardware& h) -> auto& { return h.circuit.transferWords; }));
    k.push_back(numericKey("circuit.slices_per_module", [](Hardware& h) -> auto& { return h.circuit.slicesPerModule; }));
    k.push_back(numericKey("circuit.multipliers_per_module",
                           [](Hardware& h) -> auto& { return h.circuit.multipliersPerModule; }));
    k.push_back(numericKey("circuit.flip_flops_per_module",
                           [](Hardware& h) -> auto& { return h.circuit.flipFlopsPerModule; }));
    return k;
  }();
  return table;
}

}  // namespace

const char* ramLayoutName(RamLayout layout) { return layout == RamLayout::Sets ? "sets" : "exact"; }

Hardware paperHardware() { return Hardware{}; }

Status validateHardware(const Hardware& hw) {
  auto positive = [](const char* key, double v) -> Status {
    if (!(v > 0)) return Error{std::string(key) + ": must be > 0, got " + std::to_string(v)};
    return okStatus();
  };
  auto nonNegative = [](const char* key, double v) -> Status {
    if (!(v >= 0)) return Error{std::string(key) + ": must be >= 0, got " + std::to_string(v)};
    return okStatus();
  };
  const auto& d = hw.device;
  const auto& c = hw.circuit;
  for (Status s : {positive("device.bram_count", double(d.bramCount)), positive("device.bram_words", double(d.bramWords)),
                   positive("device.bram_bits", double(d.bramBits)), nonNegative("device.multipliers", double(d.multipliers)),
                   nonNegative("device.slices", double(d.slices)), nonNegative("device.flip_flops", double(d.flipFlops)),
                   nonNegative("circuit.d_te", double(c.dTe)), nonNegative("circuit.d_mm", double(c.dMm)),
                   positive("circuit.clock_hz", c.clockHz), positive("circuit.routed_clock_hz", c.routedClockHz),
                   positive("circuit.modules", double(c.modules)), nonNegative("circuit.modules_per_chip", double(c.modulesPerChip)),
                   positive("circuit.word_bits", double(c.wordBits)), positive("circuit.mass_words", double(c.massWords)),
                   positive("circuit.edge_words", double(c.edgeWords)), positive("circuit.edge_ram_ratio", double(c.edgeRamRatio)),
                   nonNegative("circuit.crossing_clocks", double(c.crossingClocks)),
                   positive("circuit.transfer_words", double(c.transferWords)),
                   nonNegative("circuit.slices_per_module", double(c.slicesPerModule)),
                   nonNegative("circuit.multipliers_per_module", double(c.multipliersPerModule)),
                   nonNegative("circuit.flip_flops_per_module", double(c.flipFlopsPerModule))})
    if (!s) return s;
  if (!std::isfinite(c.clockHz)) return Error{"circuit.clock_hz: must be finite"};
  if (c.wordBits > 62) return Error{"circuit.word_bits: at most 62, got " + std::to_string(c.wordBits)};
  if (wordsPerRam(hw) < 1)
    return Error{"device.bram_words x device.bram_bits (" + std::to_string(d.bramWords * d.bramBits) +
                 " bits) cannot hold one " + std::to_string(c.wordBits) + "-bit word"};
  return okStatus();
}

Status applyHardwareSection(const ConfigSection& section, Hardware& hw, const std::string& ignoredPrefix) {
  for (const Key& k : keys())
    if (auto s = k.read(section, hw); !s) return s;
  for (const auto& entry : section.values()) {
    const std::string& key = entry.first;  // (clang 14 lambdas cannot capture a structured binding)
    if (!ignoredPrefix.empty() && key.rfind(ignoredPrefix, 0) == 0) continue;
    if (std::none_of(keys().begin(), keys().end(), [&](const Key& k) { return key == k.name; }))
      return Error{section.where(key) + ": unknown key (see docs/hardware-planner.md)"};
  }
  return okStatus();
}

Result<Hardware> loadHardwareFile(const std::string& path, Hardware base) {
  auto section = loadConfigFile(path, "hw");
  if (!section) return section.error();
  if (auto s = applyHardwareSection(*section, base); !s) return s.error();
  if (auto s = validateHardware(base); !s) return Error{path + ": " + s.error().message};
  return base;
}

Status setHardwareValue(Hardware& hw, const std::string& assignment) {
  ConfigSection section("hw", "--set");
  if (auto s = applySet(section, assignment); !s) return s;
  return applyHardwareSection(section, hw);
}

std::string hardwareToml(const Hardware& hw) {
  std::string out = "# rheo hardware description (docs/hardware-planner.md)\n";
  std::string table;
  for (const Key& k : keys()) {
    const std::string name = k.name;
    const auto dot = name.find('.');
    if (name.substr(0, dot) != table) {
      table = name.substr(0, dot);
      out += "\n[" + table + "]\n";
    }
    out += name.substr(dot + 1) + " = " + k.print(hw) + "\n";
  }
  return out;
}

std::int64_t wordsPerRam(const Hardware& hw) {
  return hw.device.bramWords * hw.device.bramBits / hw.circuit.wordBits;
}

std::int64_t bramPerSet(const Hardware& hw) {
  const auto& c = hw.circuit;
  const std::int64_t edgeRams = c.ramLayout == RamLayout::Sets ? c.edgeRamRatio : 1;
  return c.massWords + c.edgeWords * edgeRams;
}

std::int64_t modulesPerChip(const Hardware& hw) {
  const auto& c = hw.circuit;
  if (c.modulesPerChip > 0) return c.modulesPerChip;
  const auto& d = hw.device;
  std::int64_t n = d.bramCount / bramPerSet(hw);
  if (c.multipliersPerModule > 0) n = std::min(n, d.multipliers / c.multipliersPerModule);
  if (c.slicesPerModule > 0) n = std::min(n, d.slices / c.slicesPerModule);
  if (c.flipFlopsPerModule > 0) n = std::min(n, d.flipFlops / c.flipFlopsPerModule);
  return n;
}

}  // namespace rheo::hw
