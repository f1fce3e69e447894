#pragma once
/// \file
/// `rheo fit`: the parameters of one element family from a laboratory test
/// (creep, relaxation, ramp, load-unload), by least squares with Ceres Solver
/// (docs/materials.md). Measured data are read from CSV; the model side is
/// rheo::driveElement on the family's own law.

#include <cmath>
#include <string>
#include <vector>

#include "rheo/element.hpp"
#include "rheo/result.hpp"

namespace rheo {

/// The test the data come from.
enum class FitTest {
  Creep,       ///< constant force F from t = 0; measured displacement
  Relaxation,  ///< displacement X held from t = 0; measured force
  Ramp,        ///< displacement V t; measured force
  LoadUnload,  ///< pressed at speed V to X, then the tool withdraws at V; measured force and displacement
};

/// Measured curves: `t` (s) increasing, `force` (N) and/or `displacement` (m).
struct FitData {
  std::string origin;               ///< file name, for messages
  std::vector<double> t;
  std::vector<double> force;        ///< empty when the file has no `force` column
  std::vector<double> displacement; ///< empty when the file has no `displacement` column
};

/// Reads a CSV with a header naming `t` and `force` and/or `displacement`
/// (other columns ignored). An Error names the file, line and column: a
/// missing column, a value that is not a finite number, t not increasing.
Result<FitData> readFitCsv(const std::string& path);

/// What is fitted and how the test was run (SI; NaN = not given).
struct FitRequest {
  Family family = Family::ThreeElement;
  int terms = 2;          ///< Prony terms to fit (1..6)
  FitTest test = FitTest::Ramp;
  double force = NAN;         ///< N, creep
  double displacement = NAN;  ///< m, relaxation; load-unload: depth
  double speed = NAN;         ///< m/s, ramp and load-unload
  double area = NAN;          ///< m^2: with `length`, fit stress (Pa) against strain
  double length = NAN;        ///< m
};

/// The outcome of a fit.
struct FitResult {
  std::vector<std::string> names;  ///< parameter names (rheo/element.hpp)
  std::vector<double> value;       ///< fitted parameters, SI (moduli with --area/--length)
  std::vector<double> stdError;    ///< standard errors from the Jacobian at the optimum (NaN: singular)
  ElementParams params{};          ///< every parameter of the family at the optimum
  double rms = 0;   ///< root mean square residual (data units; load-unload: normalized, see docs)
  double r2 = 0;    ///< coefficient of determination
  bool converged = false;
  int iterations = 0;
  int simulations = 0;             ///< element simulations the optimizer ran
  std::vector<double> time;        ///< [observations] t of each observation used, s
  std::vector<double> fitted;      ///< [observations] model at the optimum
  std::vector<double> observed;    ///< [observations] measured (normalized like the residuals)
};

/// Checks the data and the request (columns the test needs, enough points,
/// the options the test needs) and fits. An Error (exit 2) for bad input;
/// a fit that does not converge is a result with converged = false.
Result<FitResult> fitElement(const FitData& data, const FitRequest& request);

/// The model's prediction of the measured quantities at the data times
/// ([observations]: the force column, or the displacement column, or both
/// for load-unload, scaled by --area/--length), for parameters p.
std::vector<double> predictTest(const FitData& data, const FitRequest& request, const ElementParams& p);

/// The measured quantities in the order predictTest returns them.
std::vector<double> observedValues(const FitData& data, const FitRequest& request);

/// Test names as the command line spells them ("creep", ...).
const char* fitTestName(FitTest t);

}  // namespace rheo
