#pragma once
// x and v of vertices as six doubles each (SI): the vertex words of the
// reference engine and of Engine's default packVertices/unpackVertices, and
// the hash of such a state.
#include <cstddef>
#include <cstring>
#include <span>

#include "rheo/engine.hpp"
#include "rheo/model.hpp"

namespace rheo::detail {

/// Copies x[ids[i]], v[ids[i]] into out (48 bytes per vertex).
inline void packDoubles(const State& s, std::span<const std::uint32_t> ids, std::span<std::byte> out) {
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const double w[6] = {s.x[ids[i]].x, s.x[ids[i]].y, s.x[ids[i]].z, s.v[ids[i]].x, s.v[ids[i]].y, s.v[ids[i]].z};
    std::memcpy(out.data() + i * sizeof w, w, sizeof w);
  }
}

/// The inverse of packDoubles.
inline void unpackDoubles(State& s, std::span<const std::uint32_t> ids, std::span<const std::byte> in) {
  for (std::size_t i = 0; i < ids.size(); ++i) {
    double w[6];
    std::memcpy(w, in.data() + i * sizeof w, sizeof w);
    s.x[ids[i]] = Vec3{w[0], w[1], w[2]};
    s.v[ids[i]] = Vec3{w[3], w[4], w[5]};
  }
}

/// The state hash of double engines: x, v, then l_v, then the other
/// families' internal variables q, in vertex and edge order.
inline std::uint64_t hashDoubles(const State& s) {
  StateHasher h;
  for (const Vec3& p : s.x) h.add(p.x), h.add(p.y), h.add(p.z);
  for (const Vec3& p : s.v) h.add(p.x), h.add(p.y), h.add(p.z);
  for (double l : s.lv) h.add(l);
  for (double q : s.q) h.add(q);
  return h.value();
}

}  // namespace rheo::detail
