// libFuzzer target: the Gmsh reader (ASCII 2.2 and 4.1, binary) on arbitrary
// bytes, written to a file of this process because the reader takes a path.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "rheo/mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/rheo_fuzz_gmsh_" + std::to_string(::getpid()) + ".msh";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  auto mesh = rheo::readGmsh(path);
  if (mesh.ok()) (void)rheo::validateMesh(*mesh, path);
  return 0;
}
