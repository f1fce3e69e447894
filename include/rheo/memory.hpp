#pragma once
/// \file
/// Memory estimates checked before large allocations, so that an object too
/// big for the machine is refused as bad input (naming the bytes needed and
/// available) instead of grinding in swap or dying on std::bad_alloc.

#include <cstdint>
#include <string>

#include "rheo/result.hpp"

namespace rheo {

/// Bytes the system can still give this process: MemAvailable of
/// /proc/meminfo, else physical memory; UINT64_MAX when neither is known;
/// never more than the cap of limitMemory().
std::uint64_t availableMemoryBytes();

/// Caps availableMemoryBytes() at `bytes` for this process (0: no cap), so
/// that a host embedding rheo, or a fuzz target, refuses objects beyond a
/// budget of its own the way the machine's limit refuses them.
void limitMemory(std::uint64_t bytes);

/// An Error "<what> needs about 12.3 GB of memory, 4.5 GB available" when
/// `bytes` exceeds availableMemoryBytes().
Status checkMemory(double bytes, const std::string& what);

/// "12.3 GB", "456 MB", "789 kB", "12 B".
std::string formatBytes(double bytes);

}  // namespace rheo
