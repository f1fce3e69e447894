#pragma once
// The fast engine's kernels: plain-pointer argument blocks and a table of
// per-target entry points chosen at run time (kernels.cpp, Google Highway).
// All arrays are float32 SI (m, m/s, N, s) unless noted; "padded" arrays
// are indexed by vertex id + LatticeArgs::pad.

#include <cstdint>

namespace rheo::fast {

/// Lanes of the widest target (AVX-512: 16 floats); ranges, paddings and
/// ring sizes are multiples of it so every target sees whole vectors.
inline constexpr std::int64_t kBlock = 16;
/// Most edge directions of a lattice (3D: 3 axes + 6 face diagonals).
inline constexpr int kMaxClasses = 9;

/// The three-element coefficients of one edge or of all edges.
struct Coefficients {
  float a = 0, b = 0, c2 = 0;  ///< A (1/s), B, c2 (N s/m); SPEC eq. (4)
};

/// One lattice step: edge slots (class c, start vertex v) end at v + offset[c].
struct LatticeArgs {
  std::int64_t pad = 0;          ///< front padding of every padded array (>= halo)
  std::int64_t halo = 0;         ///< vertices below a range whose edges are recomputed (>= max offset)
  int classes = 0;
  std::int64_t offset[kMaxClasses] = {};  ///< index offset of class c
  const float* x[3] = {};        ///< [padded n] positions at step n
  const float* v[3] = {};        ///< [padded n] velocities at step n
  float* xOut[3] = {};           ///< [padded n] positions at n+1
  float* vOut[3] = {};           ///< [padded n] velocities at n+1
  const float* hm = nullptr;     ///< [padded n] h/m in s/kg; 0 = fixed vertex or padding
  const float* fext[3] = {};     ///< [padded n] loads in N; null = no load active
  const std::uint32_t* mask = nullptr;        ///< [padded n] bit c set: slot (c, v) is an edge
  const float* lvIn[kMaxClasses] = {};        ///< [padded n] Voigt lengths at n, m
  float* lvOut[kMaxClasses] = {};             ///< [padded n] Voigt lengths at n+1, m
  const float* rest[kMaxClasses] = {};        ///< [padded n] rest length, m; null = restConst[c]
  float restConst[kMaxClasses] = {};
  const float* coef[kMaxClasses][3] = {};     ///< [padded n] A, B, c2 per slot; null = coefConst
  Coefficients coefConst;
  float h = 0;                   ///< step, s
  bool symplectic = false;
  bool approxSqrt = false;       ///< 1/|x_rel| by approximate rsqrt + one Newton step
  /// Write x, v and l_v of step n+1 with non-temporal stores (objects larger
  /// than the caches: saves the read-for-ownership of every written line).
  bool stream = false;
  /// Per thread: for class c, 3 components of ringSize[c] + kBlock edge forces (N)
  /// at ring + ringStart[c]; ringSize[c] is a power of two >= offset[c] + kBlock.
  float* ring = nullptr;
  std::int64_t ringStart[kMaxClasses] = {};
  std::int64_t ringSize[kMaxClasses] = {};
};

/// The general path: endpoints fetched by index, per-edge forces, CSR incidence.
/// Vertex state is one 32-byte record per vertex (x, y, z, 0, vx, vy, vz, 0), so
/// an endpoint is two 128-bit loads; the edge pass de-interleaves a block of
/// records into lanes (hardware gathers are slow on the machines we measured).
struct GeneralArgs {
  float* xv = nullptr;           ///< [n][8] positions and velocities (updated in place by the mass pass)
  const float* hm = nullptr;     ///< [n] h/m; 0 = fixed
  const float* fext = nullptr;   ///< [n][4] loads, N; null = none active
  const std::int32_t* ea = nullptr;  ///< [padded e] start vertex (padding: 0)
  const std::int32_t* eb = nullptr;  ///< [padded e] end vertex (padding: 0)
  std::int64_t edges = 0;        ///< real edge count (the rest is padding)
  float* lv = nullptr;           ///< [padded e] Voigt lengths, m (in place)
  const float* rest = nullptr;   ///< [padded e] rest lengths, m
  const float* coef[3] = {};     ///< [padded e] A, B, c2; null = coefConst
  Coefficients coefConst;
  float* force = nullptr;        ///< [padded e][4] f e of each edge (x, y, z, 0), N, on its end vertex
  /// Incidence: vertex v's edges are inc[incBegin[v] .. incBegin[v + 1]), those
  /// ending at v first (up to incSplit[v]), then those starting there, each
  /// part in increasing edge id.
  const std::uint32_t* incBegin = nullptr;  ///< [n + 1]
  const std::uint32_t* incSplit = nullptr;  ///< [n]
  const std::uint32_t* inc = nullptr;
  float h = 0;
  bool symplectic = false;
  bool approxSqrt = false;
};

/// Entry points of one SIMD target. Each returns true when a value it
/// produced is not finite (the caller then locates it).
struct KernelTable {
  const char* target = "";
  /// Edge and mass work of vertices [begin, end) (multiples of kBlock), with
  /// the halo below `begin` recomputed into this thread's ring.
  bool (*latticeStep)(const LatticeArgs&, std::int64_t begin, std::int64_t end) = nullptr;
  /// Edge pass over edges [e0, e1) (multiples of kBlock).
  bool (*generalEdges)(const GeneralArgs&, std::int64_t e0, std::int64_t e1) = nullptr;
  /// Mass pass (gather and integrate) over vertices [v0, v1).
  bool (*generalMasses)(const GeneralArgs&, std::int64_t v0, std::int64_t v1) = nullptr;
};

/// The table of the best target this CPU supports, or of the named one
/// (Highway target names: "AVX3_DL", "AVX3", "AVX2", "SSE4", "EMU128", ...).
/// Null when the name is not compiled in or not supported here.
const KernelTable* kernelTable(const char* target);

}  // namespace rheo::fast
