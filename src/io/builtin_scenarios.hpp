#pragma once
// The scenarios built into the program: scenarios/<name>.toml, written into a
// generated source at build time (cmake/EmbedScenarios.cmake). Internal to src/io.
#include <vector>

namespace rheo::detail {

/// One built-in scenario: its name (the file's stem) and its TOML text.
struct BuiltinScenario {
  const char* name;
  const char* text;
};

/// Every built-in scenario, in the order src/io/CMakeLists.txt lists them.
const std::vector<BuiltinScenario>& builtinScenarios();

}  // namespace rheo::detail
