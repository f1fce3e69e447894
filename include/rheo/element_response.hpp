#pragma once
/// \file
/// One element of any family driven by a prescribed elongation or tension,
/// with no mass: the laboratory tests (creep, relaxation, ramp, load-unload)
/// that `rheo fit` reproduces and the tests check against closed forms
/// (docs/materials.md).

#include <functional>
#include <span>
#include <vector>

#include "rheo/element.hpp"

namespace rheo {

/// What is prescribed at time t: the elongation u (m) or the tension sigma (N).
struct ElementDrive {
  bool force = false;  ///< true: `value` is sigma; false: `value` is u
  double value = 0.0;
};

/// Elongation and tension of the element at the sample times.
struct ElementResponse {
  std::vector<double> u;      ///< m
  std::vector<double> sigma;  ///< N
};

/// What the test prescribes at time t given the tension of the last step
/// computed (N): a drive may switch on it (load-unload: free once the
/// element would pull on the tool).
using ElementDriveFn = std::function<ElementDrive(double t, double lastSigma)>;

/// Integrates the element law of family f from rest (u = 0, q = 0) with step h
/// up to the last of `times` (increasing, >= 0) and samples u and sigma there
/// (linear interpolation between steps). Under a prescribed u the rate of step
/// n is (u(t_n+1) - u(t_n)) / h, so a jump at t = 0 loads the element at once;
/// under a prescribed sigma the step's rate is the one that gives sigma(t_n+1)
/// at n+1 (the law is affine in the rate), so the instantaneous elastic
/// response appears in the first step.
ElementResponse driveElement(Family f, const ElementParams& p, const ElementDriveFn& drive,
                             std::span<const double> times, double h);

}  // namespace rheo
