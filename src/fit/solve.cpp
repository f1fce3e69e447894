// `rheo fit` of one element (rheo/fit.hpp): least squares on the element
// simulation (fit/least_squares.hpp) from three closed-form starts.
#include <algorithm>
#include <cmath>

#include "fit/least_squares.hpp"
#include "fit/start.hpp"
#include "rheo/fit.hpp"

namespace rheo {
namespace {

struct Problem {
  const FitData& data;
  const FitRequest& request;
  const fit::FreeParams& free;
  std::vector<double> p0;        // starting values (the scales of x)
  std::vector<double> observed;  // [m]
  std::vector<double> weight;    // [m]
  int* simulations;

  ElementParams params(const double* x) const {
    ElementParams p = free.fixed;
    for (std::size_t i = 0; i < free.slot.size(); ++i) p[free.slot[i]] = p0[i] * x[i];
    return p;
  }
  void residuals(const double* x, double* r) const {
    ++*simulations;
    const std::vector<double> pred = predictTest(data, request, params(x));
    for (std::size_t j = 0; j < observed.size(); ++j) r[j] = weight[j] * (pred[j] - observed[j]);
  }
  fit::LeastSquares leastSquares() const {
    fit::LeastSquares ls;
    ls.parameters = p0.size();
    ls.residuals = observed.size();
    ls.residual = [this](const double* x, double* r) {
      residuals(x, r);
      return true;
    };
    return ls;
  }
};

Status checkRequest(const FitData& d, const FitRequest& r, std::size_t freeCount) {
  auto need = [&](double v, const char* opt) -> Status {
    if (std::isnan(v)) return Error{std::string("--test ") + fitTestName(r.test) + " needs " + opt};
    if (!(v > 0) || !std::isfinite(v)) return Error{std::string(opt) + " must be finite and > 0"};
    return okStatus();
  };
  auto column = [&](const std::vector<double>& c, const char* name) -> Status {
    if (c.empty()) return Error{d.origin + ":1: missing column '" + name + "' (needed by --test " + fitTestName(r.test) + ")"};
    return okStatus();
  };
  Status s = okStatus();
  switch (r.test) {
    case FitTest::Creep: s = need(r.force, "--force"); if (s) s = column(d.displacement, "displacement"); break;
    case FitTest::Relaxation: s = need(r.displacement, "--displacement"); if (s) s = column(d.force, "force"); break;
    case FitTest::Ramp: s = need(r.speed, "--speed"); if (s) s = column(d.force, "force"); break;
    case FitTest::LoadUnload:
      s = need(r.speed, "--speed");
      if (s) s = need(r.displacement, "--displacement");
      if (s) s = column(d.force, "force");
      if (s) s = column(d.displacement, "displacement");
      break;
  }
  if (!s) return s;
  if (std::isnan(r.area) != std::isnan(r.length)) return Error{"--area and --length go together"};
  if (!std::isnan(r.area)) {
    if (auto a = need(r.area, "--area"); !a) return a;
    if (auto l = need(r.length, "--length"); !l) return l;
  }
  if (r.family == Family::Prony && (r.terms < 1 || r.terms > kMaxPronyTerms)) return Error{"--terms must be 1 to 6"};
  if (r.family == Family::FiveElement && r.test != FitTest::LoadUnload)
    return Error{"model five-element: its unloading viscosities c2u, c3u show only in --test load-unload"};
  if (r.family == Family::KelvinVoigt && r.test == FitTest::Relaxation)
    return Error{"model kelvin-voigt: c has no effect on a relaxation test (the force is k X after t = 0)"};
  const std::size_t minRows = std::max<std::size_t>(5, freeCount + 2);
  if (d.t.size() < minRows)
    return Error{d.origin + ": " + std::to_string(d.t.size()) + " data rows; fitting " + std::to_string(freeCount) +
                 " parameters needs at least " + std::to_string(minRows)};
  return okStatus();
}

}  // namespace

Result<FitResult> fitElement(const FitData& data, const FitRequest& request) {
  const fit::FreeParams free = fit::freeParams(request);
  if (auto s = checkRequest(data, request, free.names.size()); !s) return s.error();
  FitResult out;
  Problem pr{data, request, free, {}, observedValues(data, request), fit::observationWeights(data, request),
             &out.simulations};
  double best = INFINITY;
  std::vector<double> bestP0, bestX;
  for (double tauScale : {1.0, 0.2, 5.0}) {  // closed-form start, then two other time scales
    pr.p0 = fit::startingValues(data, request, free, tauScale);
    const fit::Solution s = fit::solveLeastSquares(pr.leastSquares());
    out.iterations += s.iterations;
    if (s.cost < best) {
      best = s.cost;
      bestP0 = pr.p0;
      bestX = s.x;
      out.converged = s.converged;
    }
  }
  pr.p0 = bestP0;
  out.names = free.names;
  for (std::size_t i = 0; i < bestX.size(); ++i) out.value.push_back(bestP0[i] * bestX[i]);
  out.stdError = fit::standardErrors(pr.leastSquares(), bestX);
  for (std::size_t i = 0; i < bestX.size(); ++i) out.stdError[i] *= bestP0[i];
  out.params = pr.params(bestX.data());
  // RMS and R^2 of the weighted residuals (data units unless load-unload).
  const std::vector<double> pred = predictTest(data, request, pr.params(bestX.data()));
  const std::size_t groups = request.test == FitTest::LoadUnload ? 2 : 1, n = data.t.size();
  double ssr = 0, sst = 0, count = 0;
  for (std::size_t g = 0; g < groups; ++g) {
    double mean = 0, wsum = 0;
    for (std::size_t i = g * n; i < (g + 1) * n; ++i) { mean += pr.weight[i] * pr.observed[i]; wsum += pr.weight[i] > 0; }
    mean /= std::max(wsum, 1.0);
    for (std::size_t i = g * n; i < (g + 1) * n; ++i) {
      if (pr.weight[i] == 0) continue;
      const double o = pr.weight[i] * pr.observed[i];
      ssr += std::pow(pr.weight[i] * (pred[i] - pr.observed[i]), 2);
      sst += std::pow(o - mean, 2);
      ++count;
      out.time.push_back(data.t[i - g * n]);
      out.fitted.push_back(pr.weight[i] * pred[i]);
      out.observed.push_back(o);
    }
  }
  out.rms = std::sqrt(ssr / std::max(count, 1.0));
  out.r2 = sst > 0 ? 1.0 - ssr / sst : 0.0;
  return out;
}

}  // namespace rheo
