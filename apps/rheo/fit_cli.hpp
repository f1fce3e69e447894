#pragma once
// Pieces of `rheo fit` and `rheo synth-test` shared by the single-element
// variant (cmd_fit.cpp) and the scenario variant (cmd_fit_scenario.cpp).
#include <cmath>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "rheo/fit.hpp"

namespace rheo::cli {

/// Options of `rheo fit` and `rheo synth-test`.
struct FitArgs {
  std::string data, model = "three-element", test, outDir, params;
  double force = NAN, displacement = NAN, speed = NAN, area = NAN, length = NAN;
  double duration = NAN, noise = 0.0;
  int terms = 2, samples = 200;
  unsigned seed = 1;
  bool json = false;
  RunArgs run;                     ///< --scenario, --engine, --threads, --set
  std::vector<std::string> fit;    ///< --fit names (scenario)
  std::string observe;             ///< --observe (scenario)
};

/// Adds --scenario, --observe, --engine, --threads, --set and (on
/// `fit` only, which has no --params) --fit.
void addScenarioFitOptions(CLI::App* cmd, FitArgs& a);
/// `rheo fit DATA.csv --scenario S.toml --fit ... --observe ...`.
int runFitScenario(const FitArgs& a);
/// `rheo synth-test OUT.csv --scenario S.toml --observe ... --params ...`.
int runSynthScenario(const FitArgs& a);

/// Writes fit.csv (t, measured, fitted, residual) and fit.png (gnuplot) in dir.
Status writePlot(const std::string& dir, const FitResult& r);
/// Prints the JSON of a fit: model, params, rms, r2, converged, simulations.
void printFitJson(const std::string& model, const FitResult& r);
/// Prints each parameter with its standard error, one a line.
void printParams(const FitResult& r);

/// Adds Gaussian noise of `relative` times each part's largest |value| to y,
/// which holds `parts` quantities one after the other.
void addNoise(std::vector<double>& y, std::size_t parts, double relative, unsigned seed);
/// Writes a CSV: header `columns` ("t,force"), then t[i] and part p of y
/// (y holds the parts one after the other); an Error when it cannot write.
Status writeCurve(const std::string& path, const std::string& columns, const std::vector<double>& t,
                  const std::vector<double>& y);

}  // namespace rheo::cli
