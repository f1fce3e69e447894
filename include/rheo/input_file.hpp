#pragma once
/// \file
/// The one way rheo reads an input file (scenario, mesh, configuration,
/// script, checkpoint): whole, as bytes, with a one-line Error for a missing
/// file, a directory or anything not a regular file, and a read failure.

#include <cstdint>
#include <string>

#include "rheo/result.hpp"

namespace rheo {

/// The bytes of the regular file `path`; `what` names it in errors
/// ("scenario file" gives "d.toml: cannot open scenario file (is a directory)").
/// Never throws.
Result<std::string> readInputFile(const std::string& path, const std::string& what);

/// An error when `path` cannot be written as a file: it is a directory, or
/// its folder is missing or not writable. Checked before a run so that an
/// unwritable output is found before the work, not after it. Creates nothing.
Status checkOutputFile(const std::string& path, const std::string& what);

}  // namespace rheo
