#include "ehagp/gp/lbfgsb.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>
#include <vector>

namespace ehagp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kArmijo = 1e-4;     // c1 of the sufficient-decrease condition
constexpr double kCurvature = 0.9;   // c2 of the weak Wolfe curvature condition
constexpr int kMaxLineSearchSteps = 60;
constexpr double kMinStep = 1e-10;  // shortest trial move (inf-norm): below, f is at its rounding noise

using Vector = Eigen::VectorXd;

struct Point {
  Vector x;
  double f = 0.0;
  Vector g;
};

struct CurvaturePair {
  Vector s;
  Vector y;
};

Vector project(const Vector& x, const Vector& lower, const Vector& upper) {
  return x.cwiseMax(lower).cwiseMin(upper);
}

// 1 for a free variable, 0 for one held at a bound by a gradient pointing out of the box.
Vector free_mask(const Point& p, const Vector& lower, const Vector& upper) {
  Vector mask = Vector::Ones(p.x.size());
  for (Eigen::Index i = 0; i < p.x.size(); ++i) {
    const bool at_lower = p.x(i) <= lower(i), at_upper = p.x(i) >= upper(i);
    if ((at_lower && at_upper) || (at_lower && p.g(i) > 0.0) || (at_upper && p.g(i) < 0.0)) mask(i) = 0.0;
  }
  return mask;
}

// -H g on the free variables, by the two-loop recursion (Nocedal & Wright alg. 7.4)
// over the pairs restricted to them; pairs without positive curvature there are skipped.
Vector lbfgs_direction(const Vector& g, const Vector& mask, const std::deque<CurvaturePair>& pairs) {
  const std::size_t m = pairs.size();
  std::vector<double> rho(m, 0.0), a(m, 0.0);
  Vector q = g.cwiseProduct(mask);
  double h0 = 1.0;
  bool scaled = false;
  for (std::size_t k = m; k-- > 0;) {
    const Vector s = pairs[k].s.cwiseProduct(mask), y = pairs[k].y.cwiseProduct(mask);
    const double sy = s.dot(y);
    if (!(sy > 0.0)) continue;
    if (!scaled) h0 = sy / y.squaredNorm(), scaled = true;  // eq. (7.20) from the newest pair
    rho[k] = 1.0 / sy;
    a[k] = rho[k] * s.dot(q);
    q -= a[k] * y;
  }
  Vector r = h0 * q;
  for (std::size_t k = 0; k < m; ++k) {
    if (rho[k] == 0.0) continue;
    const double b = rho[k] * pairs[k].y.cwiseProduct(mask).dot(r);
    r += (a[k] - b) * pairs[k].s.cwiseProduct(mask);
  }
  return -r.cwiseProduct(mask);
}

// Weak Wolfe search along the projected path P(x + a d); false if no acceptable point.
bool line_search(const BoxObjective& f, const Point& p, const Vector& d, double step, const Vector& lower,
                 const Vector& upper, Point& out, std::size_t& evaluations) {
  double lo = 0.0, hi = kInf;
  bool have_fallback = false;
  Point trial;
  for (int k = 0; k < kMaxLineSearchSteps; ++k) {
    const Vector unprojected = p.x + step * d;
    trial.x = project(unprojected, lower, upper);
    const Vector s = trial.x - p.x;
    const double slope = p.g.dot(s);
    if (s.cwiseAbs().maxCoeff() < kMinStep) break;
    trial.g.resize(p.x.size());
    trial.f = kInf;  // a step that does not descend (possible after projection) counts as a failure
    if (slope < 0.0) trial.f = f(trial.x, trial.g), ++evaluations;
    if (!std::isfinite(trial.f) || trial.f > p.f + kArmijo * slope) {
      hi = step;
      step = 0.5 * (lo + hi);
      continue;
    }
    const bool reached_bound = (trial.x - unprojected).cwiseAbs().maxCoeff() > 0.0;
    if (reached_bound || trial.g.dot(s) >= kCurvature * slope) {
      out = trial;
      return true;
    }
    out = trial, have_fallback = true;  // sufficient decrease, step too short: go further
    lo = step;
    step = std::isinf(hi) ? 2.0 * step : 0.5 * (lo + hi);
  }
  return have_fallback;
}

}  // namespace

BoxLbfgsResult minimize_box_lbfgs(const BoxObjective& f, const Vector& x0, const Vector& lower, const Vector& upper,
                                  const BoxLbfgsOptions& options) {
  if (x0.size() == 0 || lower.size() != x0.size() || upper.size() != x0.size()) {
    throw std::invalid_argument("minimize_box_lbfgs: x0, lower and upper must have the same size >= 1");
  }
  if (!(lower.array() <= upper.array()).all()) throw std::invalid_argument("minimize_box_lbfgs: lower > upper");
  if (options.memory == 0) throw std::invalid_argument("minimize_box_lbfgs: memory must be >= 1");

  BoxLbfgsResult result;
  Point p;
  p.x = project(x0, lower, upper);
  p.g.resize(p.x.size());
  p.f = f(p.x, p.g);
  result.evaluations = 1;
  if (!std::isfinite(p.f)) throw std::invalid_argument("minimize_box_lbfgs: the objective is not finite at the start");

  std::deque<CurvaturePair> pairs;
  for (;;) {
    const Vector mask = free_mask(p, lower, upper);
    const double projected_gradient = (project(p.x - p.g, lower, upper) - p.x).cwiseAbs().maxCoeff();
    if (projected_gradient <= options.gradient_tolerance * std::max(1.0, std::abs(p.f))) {
      result.converged = true;
      break;
    }
    if (result.iterations >= options.max_iterations) break;
    Vector d = lbfgs_direction(p.g, mask, pairs);
    if (!(p.g.dot(d) < 0.0)) {  // not a descent direction: forget the memory
      pairs.clear();
      d = -p.g.cwiseProduct(mask);
    }
    // Without memory the scale of d is unknown: the first step moves theta by at most 1.
    const double step = pairs.empty() ? std::min(1.0, 1.0 / d.cwiseAbs().maxCoeff()) : 1.0;
    Point next;
    if (!line_search(f, p, d, step, lower, upper, next, result.evaluations)) {
      if (pairs.empty()) break;  // even steepest descent found no acceptable step
      pairs.clear();
      continue;
    }
    ++result.iterations;
    CurvaturePair pair{next.x - p.x, next.g - p.g};
    if (pair.s.dot(pair.y) > 0.0) {
      pairs.push_back(std::move(pair));
      if (pairs.size() > options.memory) pairs.pop_front();
    }
    const double decrease = (p.f - next.f) / std::max({std::abs(p.f), std::abs(next.f), 1.0});
    p = std::move(next);
    if (decrease <= options.relative_tolerance) {
      result.converged = true;
      break;
    }
  }
  result.x = p.x;
  result.value = p.f;
  result.gradient = p.g;
  return result;
}

}  // namespace ehagp
