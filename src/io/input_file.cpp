// Reading input files and checking output paths (rheo/input_file.hpp).
#include "rheo/input_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace rheo {

namespace fs = std::filesystem;

Result<std::string> readInputFile(const std::string& path, const std::string& what) {
  const auto refuse = [&](const std::string& why) { return Error{path + ": cannot open " + what + " (" + why + ")"}; };
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) return refuse(ec ? ec.message() : std::strerror(ENOENT));
  if (fs::is_directory(st)) return refuse("is a directory");
  if (!fs::is_regular_file(st)) return refuse("not a regular file");
  try {
    std::ifstream in(path, std::ios::binary);
    if (!in) return refuse(std::strerror(errno));
    std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) return Error{path + ": cannot read " + what};
    return data;
  } catch (const std::exception& e) {  // bad_alloc for a huge file, ios_base::failure
    return Error{path + ": cannot read " + what + " (" + e.what() + ")"};
  }
}

Status checkOutputFile(const std::string& path, const std::string& what) {
  const auto refuse = [&](const std::string& why) { return Error{path + ": cannot write " + what + " (" + why + ")"}; };
  if (path.empty()) return refuse("empty path");
  std::error_code ec;
  if (fs::is_directory(path, ec)) return refuse("is a directory");
  const fs::path parent = fs::path(path).parent_path();
  const std::string folder = parent.empty() ? "." : parent.string();
  if (!fs::is_directory(folder, ec)) return refuse("folder " + folder + " does not exist");
  if (::access(folder.c_str(), W_OK) != 0) return refuse("folder " + folder + ": " + std::strerror(errno));
  return okStatus();
}

}  // namespace rheo
