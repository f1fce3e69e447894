#pragma once
// Load-time preparation of the fast engine's storage: recognising a box
// lattice's edge classes (edges at fixed index offsets) and ordering a
// general mesh for locality (reverse Cuthill-McKee) with CSR incidence.

#include <cstddef>
#include <cstdint>
#include <new>
#include <optional>
#include <vector>

#include "fast/kernels.hpp"
#include "rheo/model.hpp"

namespace rheo::fast {

/// kAlign-byte aligned allocation (default 64, so every vector load starts on a cache line).
template <class T, std::size_t kAlign = 64>
struct AlignedAllocator {
  using value_type = T;
  template <class U>
  struct rebind {  // NOLINT(readability-identifier-naming): the name std::allocator_traits looks for
    using other = AlignedAllocator<U, kAlign>;
  };
  AlignedAllocator() = default;
  template <class U>
  AlignedAllocator(const AlignedAllocator<U, kAlign>&) {}  // NOLINT(google-explicit-constructor)
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t{kAlign})); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, std::align_val_t{kAlign}); }
  template <class U>
  bool operator==(const AlignedAllocator<U, kAlign>&) const { return true; }
};
template <class T>
using AlignedVector = std::vector<T, AlignedAllocator<T>>;

/// A thread's scratch (the kernels' rings): whole 4 KiB pages of its own.
/// Two threads' rings in one page cost the general path 24 % of its step
/// on 60x60x52 with 2 threads: each core's prefetchers fetch lines of the
/// other's ring, which its next write must then take back.
using ThreadScratch = std::vector<float, AlignedAllocator<float, 4096>>;

/// A ThreadScratch of n floats (+0), rounded up to whole pages.
inline ThreadScratch threadScratch(std::int64_t n) {
  constexpr std::int64_t kPage = 4096 / sizeof(float);
  return ThreadScratch(static_cast<std::size_t>((n + kPage - 1) / kPage * kPage), 0.0f);
}

/// The edges of a lattice as classes of slots: slot (c, v) is the edge from
/// v to v + offset[c], present when bit c of mask[v] is set.
struct LatticeClasses {
  int classes = 0;
  std::int64_t offset[kMaxClasses] = {};
  std::vector<std::uint32_t> mask;        ///< [n] bit c: slot (c, v) is an edge
  std::vector<std::uint8_t> edgeClass;    ///< [n_e] class of model edge k (its slot is (class, a))
  std::int64_t maxOffset = 0;
};

/// The classes of a mesh generated as a box lattice (mesh.lattice set, ids
/// i + nx (j + ny k)): every edge joins lattice neighbours, at most
/// kMaxClasses directions. Empty when the mesh is not such a lattice.
std::optional<LatticeClasses> latticeClasses(const Mesh& mesh);

/// A general mesh reordered for locality: vertices in a banded order (every
/// edge joins ids at most `maxOffset` apart), edges sorted by (start, end).
struct GeneralOrder {
  std::vector<std::uint32_t> newId;       ///< [n] new id of model vertex i
  std::vector<std::uint32_t> oldId;       ///< [n] model vertex of new id
  std::vector<std::int32_t> ea, eb;       ///< [n_e] edges in new ids, ea < eb, sorted
  std::vector<std::uint32_t> modelEdge;   ///< [n_e] model edge of new edge k
  std::vector<std::uint32_t> startBegin;  ///< [n + 1] edges starting at v: [startBegin[v], startBegin[v + 1])
  std::int64_t maxOffset = 0;             ///< largest eb - ea (the bandwidth)
  std::int64_t maxOutDegree = 0;          ///< most edges starting at one vertex
  const char* orderName = "";             ///< "RCM order" or "slab order"
};

/// The vertices in reverse Cuthill-McKee order or sorted along the longest
/// axis (slab order), whichever gives the narrower band; edges sorted in it.
GeneralOrder generalOrder(const Mesh& mesh);

}  // namespace rheo::fast
