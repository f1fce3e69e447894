// libFuzzer target: the scenario reader (TOML, every table) on arbitrary text.
// Inputs naming a mesh file are skipped: the reader would open whatever path
// they name (the Gmsh reader has its own target).
#include <cstddef>
#include <cstdint>
#include <string>

#include "rheo/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (text.find("mesh") != std::string::npos) return -1;  // not added to the corpus
  auto scenario = rheo::parseScenario(text, "fuzz.toml");
  if (scenario.ok()) (void)rheo::validateModel(scenario->model, "fuzz.toml");
  return 0;
}
