#pragma once
/// \file
/// The three-element edge law, written once for every number type
/// (double, float, a fixed-point type). SPEC section 2.

#include "rheo/model.hpp"

namespace rheo {

/// Rates of one edge.
template <class T>
struct EdgeRates {
  T dlv{};    ///< dl_v/dt, m/s
  T force{};  ///< f, N; negative while the edge is stretched faster than its Voigt part
};

/// The three-element model (Voigt k1 || c1, in series with damper c2):
///   (4) dl_v/dt = A (l_v - L) + B dl/dt,   A = -k1/(c1+c2), B = c2/(c1+c2)
///   (3) f = -c2 dl_d/dt = -c2 (dl/dt - dl_v/dt)
/// The end vertex of the edge receives f e, the start vertex -f e, so a
/// stretched edge pulls its ends together (SPEC section 2, physical reading).
template <class T>
constexpr EdgeRates<T> threeElementRates(T lv, T restLength, T dldt, const EdgeCoefficients<T>& k) {
  const T dlv = k.a * (lv - restLength) + k.b * dldt;
  return {dlv, -k.c2 * (dldt - dlv)};
}

}  // namespace rheo
