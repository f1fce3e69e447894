// libFuzzer target: the checkpoint decoder (rheo/checkpoint.hpp); a file that
// decodes must encode back to the same bytes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "rheo/checkpoint.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  auto c = rheo::decodeCheckpoint(bytes, "fuzz.ck");
  if (c.ok() && rheo::encodeCheckpoint(*c) != bytes) std::abort();
  return 0;
}
