// libFuzzer target: the scenario reader (TOML, every table) on arbitrary text.
// Inputs naming a mesh file are skipped: the reader would open whatever path
// they name (the Gmsh reader has its own target).
#include <cstddef>
#include <cstdint>
#include <string>

#include "rheo/memory.hpp"
#include "rheo/scenario.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // Objects above about 6,000 vertices are refused as too big, as a machine
  // with 4 MB to spare would: a lattice of 23,000 vertices takes a second
  // under ASan and hit libFuzzer's timeout on a busy machine, and the
  // reader's paths are the same for small ones.
  rheo::limitMemory(4'000'000);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (text.find("mesh") != std::string::npos) return -1;  // not added to the corpus
  auto scenario = rheo::parseScenario(text, "fuzz.toml");
  if (scenario.ok()) (void)rheo::validateModel(scenario->model, "fuzz.toml");
  return 0;
}
