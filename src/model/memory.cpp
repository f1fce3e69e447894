// Memory estimates before large allocations (rheo/memory.hpp).
#include "rheo/memory.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

namespace rheo {

namespace {
std::atomic<std::uint64_t> memoryCap{0};

std::uint64_t systemAvailableBytes() {
  std::ifstream in("/proc/meminfo");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string key;
    std::uint64_t kb = 0;
    if (fields >> key >> kb && key == "MemAvailable:") return kb * 1024;
  }
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
  if (pages > 0 && size > 0) return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(size);
  return std::numeric_limits<std::uint64_t>::max();
}
}  // namespace

void limitMemory(std::uint64_t bytes) { memoryCap.store(bytes); }

std::uint64_t availableMemoryBytes() {
  const std::uint64_t cap = memoryCap.load();
  const std::uint64_t system = systemAvailableBytes();
  return cap == 0 ? system : std::min(cap, system);
}

std::string formatBytes(double bytes) {
  static const char* const kUnits[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (bytes >= 1000 && u < 6) bytes /= 1000, ++u;
  char text[32];
  std::snprintf(text, sizeof text, u == 0 ? "%.0f %s" : "%.3g %s", bytes, kUnits[u]);
  return text;
}

Status checkMemory(double bytes, const std::string& what) {
  const std::uint64_t available = availableMemoryBytes();
  if (bytes <= static_cast<double>(available)) return okStatus();
  return Error{what + " needs about " + formatBytes(bytes) + " of memory, " +
               formatBytes(static_cast<double>(available)) + " available"};
}

}  // namespace rheo
