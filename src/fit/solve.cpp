// `rheo fit`: least squares with Ceres Solver (rheo/fit.hpp). The free
// parameters are scaled by their starting values (x = p / p0, x0 = 1) and
// bounded below, so every parameter stays positive; the Jacobian is by
// central differences of the element simulation.
#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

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
};

struct Functor {
  const Problem* problem;
  bool operator()(double const* const* x, double* r) const {
    problem->residuals(x[0], r);
    return std::all_of(r, r + problem->observed.size(), [](double v) { return std::isfinite(v); });
  }
};

struct Solved {
  std::vector<double> x;
  ceres::Solver::Summary summary;
};

Solved solveFrom(const Problem& pr) {
  Solved s{std::vector<double>(pr.p0.size(), 1.0), {}};
  ceres::Problem problem;
  auto* cost = new ceres::DynamicNumericDiffCostFunction<Functor, ceres::CENTRAL>(new Functor{&pr});
  cost->AddParameterBlock(static_cast<int>(s.x.size()));
  cost->SetNumResiduals(static_cast<int>(pr.observed.size()));
  problem.AddResidualBlock(cost, nullptr, s.x.data());
  for (int i = 0; i < static_cast<int>(s.x.size()); ++i) {
    problem.SetParameterLowerBound(s.x.data(), i, 1e-6);
    problem.SetParameterUpperBound(s.x.data(), i, 1e6);
  }
  ceres::Solver::Options o;
  o.max_num_iterations = 200;
  o.function_tolerance = 1e-10;
  o.parameter_tolerance = 1e-10;
  o.logging_type = ceres::SILENT;
  ceres::Solve(o, &problem, &s.summary);
  return s;
}

// Standard errors of p from J at the optimum: cov = s^2 (J^T J)^-1, s^2 = SSR / (m - n).
std::vector<double> standardErrors(const Problem& pr, const std::vector<double>& x) {
  const std::size_t n = x.size(), m = pr.observed.size();
  Eigen::MatrixXd jac(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(n));
  std::vector<double> r0(m), r1(m), r2(m), xs = x;
  pr.residuals(x.data(), r0.data());
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = 1e-6 * std::max(std::abs(x[i]), 1e-3);
    xs[i] = x[i] + dx;
    pr.residuals(xs.data(), r1.data());
    xs[i] = x[i] - dx;
    pr.residuals(xs.data(), r2.data());
    xs[i] = x[i];
    for (std::size_t j = 0; j < m; ++j)
      jac(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(i)) = (r1[j] - r2[j]) / (2 * dx);
  }
  double ssr = 0;
  for (double v : r0) ssr += v * v;
  const Eigen::MatrixXd jtj = jac.transpose() * jac;
  Eigen::FullPivLU<Eigen::MatrixXd> lu(jtj);
  std::vector<double> se(n, std::numeric_limits<double>::quiet_NaN());
  if (!lu.isInvertible() || m <= n) return se;
  const Eigen::MatrixXd cov = lu.inverse() * (ssr / static_cast<double>(m - n));
  for (std::size_t i = 0; i < n; ++i) {
    const double v = cov(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i));
    if (v >= 0) se[i] = pr.p0[i] * std::sqrt(v);
  }
  return se;
}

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
    Solved s = solveFrom(pr);
    out.iterations += static_cast<int>(s.summary.iterations.size());
    if (s.summary.final_cost < best) {
      best = s.summary.final_cost;
      bestP0 = pr.p0;
      bestX = s.x;
      out.converged = s.summary.termination_type == ceres::CONVERGENCE;
    }
  }
  pr.p0 = bestP0;
  out.names = free.names;
  for (std::size_t i = 0; i < bestX.size(); ++i) out.value.push_back(bestP0[i] * bestX[i]);
  out.stdError = standardErrors(pr, bestX);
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
