// libFuzzer target: `--set section.key=value` assignments, then every typed
// read an owner may make of the value.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

#include "rheo/config.hpp"
#include "rheo/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::map<std::string, rheo::ConfigSection> sections;
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (!rheo::applySet(sections, text, rheo::kToolSections, "fuzz.toml").ok()) return 0;
  for (const auto& [name, section] : sections) {
    for (const auto& [key, value] : section.values()) {
      (void)section.number(key, 0.0);
      (void)section.integer(key, 0);
      (void)section.boolean(key, false);
      (void)section.string(key, "");
      (void)section.numbers(key, {});
      (void)section.where(key);
    }
    (void)section.checkAllUsed();
  }
  return 0;
}
