#pragma once
/// \file
/// Conversions between the SI State and a circuit's state words, shared by
/// every engine that holds such words (the fixed engine, the Verilated
/// circuits): x words are m, v words m/rs (the velocity times the unit
/// scaling r), u words l_v - L in m; F_ext words N r^2 (Table 1 scaling).

#include <array>
#include <cstdint>
#include <vector>

#include "rheo/fixed/datapath.hpp"
#include "rheo/model.hpp"

namespace rheo::fixed {

/// The SI state of a circuit's state words. The callables give the words:
/// x(vertex, component), v(vertex, component), u(edge).
template <class XWord, class VWord, class UWord>
void stateFromWords(const Model& model, const DatapathConfig& config, XWord&& x, VWord&& v, UWord&& u, State& s) {
  const std::size_t nm = model.vertexCount(), ne = model.edgeCount();
  s.x.resize(nm);
  s.v.resize(nm);
  s.lv.resize(ne);
  for (std::size_t i = 0; i < nm; ++i) {
    for (int c = 0; c < 3; ++c) {
      s.x[i][c] = toDouble(x(i, c), config.format(Reg::X));
      s.v[i][c] = toDouble(v(i, c), config.format(Reg::V)) / config.r;
    }
  }
  for (std::size_t k = 0; k < ne; ++k) s.lv[k] = model.restLength[k] + toDouble(u(k), config.format(Reg::U));
}

/// Three words of one vertex (x, y, z) or one edge (u in [0]).
using Words3 = std::array<std::int64_t, 3>;

/// The inverse of stateFromWords: the words of an SI state, rounded by the
/// configuration's input rounding, handed to callables per vertex and edge:
/// x(vertex, Words3), v(vertex, Words3) (x then v for each vertex in turn),
/// then u(edge, word).
template <class XPut, class VPut, class UPut>
void wordsFromState(const Model& model, const DatapathConfig& config, const State& s, XPut&& x, VPut&& v, UPut&& u) {
  const Rounding in = config.inputRounding;
  for (std::size_t i = 0; i < model.vertexCount(); ++i) {
    Words3 xw{}, vw{};
    for (int c = 0; c < 3; ++c) {
      xw[c] = fromDouble(s.x[i][c], config.format(Reg::X), in);
      vw[c] = fromDouble(s.v[i][c] * config.r, config.format(Reg::V), in);
    }
    x(i, xw);
    v(i, vw);
  }
  for (std::size_t k = 0; k < model.edgeCount(); ++k)
    u(k, fromDouble(s.lv[k] - model.restLength[k], config.format(Reg::U), in));
}

/// Words of the external forces active at time t, per vertex and component,
/// as the host loads them into the circuit's F_ext RAM: N r^2 in the F_ext
/// format, rounded by the configuration's input rounding. `overflows`, when
/// given, receives the number of words that overflowed the F_ext format.
std::vector<Words3> externalForceWords(const Model& model, const DatapathConfig& config, double t,
                                       std::uint64_t* overflows = nullptr);

}  // namespace rheo::fixed
