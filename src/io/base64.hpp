#pragma once
/// \file
/// Base64 (RFC 4648, standard alphabet, '=' padding) for VTK inline binary data.
/// Internal to src/io; exposed so tests can check it against the RFC's vectors.

#include <string>
#include <string_view>

namespace rheo::io {

/// Encodes raw bytes; the output length is 4 * ceil(n / 3).
std::string base64Encode(std::string_view bytes);

}  // namespace rheo::io
