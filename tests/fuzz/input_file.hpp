// For libFuzzer targets of readers that take a path: the input written to a
// file of this process.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

namespace rheo::fuzz {

/// Writes the input to /tmp/rheo_fuzz_NAME_PID.EXT (the same file for every
/// input of this process); returns its path, or "" when it cannot be written.
inline std::string writeInputFile(const char* nameDotExt, const std::uint8_t* data, std::size_t size) {
  const std::string path = "/tmp/rheo_fuzz_" + std::to_string(::getpid()) + "_" + nameDotExt;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return "";
  const bool whole = std::fwrite(data, 1, size, f) == size;
  return std::fclose(f) == 0 && whole ? path : "";
}

}  // namespace rheo::fuzz
