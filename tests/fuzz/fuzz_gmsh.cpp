// libFuzzer target: the Gmsh reader (ASCII 2.2 and 4.1, binary) on arbitrary
// bytes, written to a file of this process because the reader takes a path.
#include <cstddef>
#include <cstdint>

#include "input_file.hpp"
#include "rheo/mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = rheo::fuzz::writeInputFile("gmsh.msh", data, size);
  if (path.empty()) return 0;
  auto mesh = rheo::readGmsh(path);
  if (mesh.ok()) (void)rheo::validateMesh(*mesh, path);
  return 0;
}
