#pragma once
/// \file
/// Helpers shared by the output files of src/io (output.cpp, series.cpp).
/// Internal to src/io.

#include <string>

namespace rheo::io {

/// "cannot <what> '<path>': <strerror(err)>".
std::string osError(const std::string& what, const std::string& path, int err);

/// `v` with 17 significant digits (reads back bit for bit).
std::string formatDouble(double v);

}  // namespace rheo::io
