#pragma once
// A small bound-constrained L-BFGS (projected; Nocedal & Wright 2006,
// alg. 7.4/7.5) for smooth objectives of a few variables:
//   - a variable at a bound whose gradient points out of the box is held
//     (active); the two-loop recursion runs on the free variables only;
//   - trial points are projected onto the box, x(a) = P(x + a d), and accepted
//     by the weak Wolfe conditions measured along the projected step
//     (bisection/doubling, Lewis & Overton 2013); a step that reaches a bound
//     is accepted on sufficient decrease alone;
//   - a curvature pair (s, y) is kept only if s^T y > 0, so H stays positive;
//   - converged when the projected gradient ||P(x - g) - x||_inf <=
//     gradient_tolerance max(1, |f|) (relative: a log marginal likelihood and
//     its gradient grow with N, and so does their rounding noise) or the
//     relative decrease of f in an iteration is <= relative_tolerance.
// Kept over NLopt's LD_LBFGS (libnlopt-cxx-dev, bounded): on the fit problems of
// tests/gp/hyperparameter_fit_test.cpp both reach the same optimum from the same
// starts, with evaluations within 10% of each other; this one keeps fit-gp's
// published numbers (docs/results.md) bit for bit and needs no library.

#include <cstddef>
#include <functional>

#include <Eigen/Dense>

namespace ehagp {

struct BoxLbfgsOptions {
  std::size_t memory = 10;             // curvature pairs kept
  std::size_t max_iterations = 200;
  double gradient_tolerance = 1e-7;    // on the projected gradient, inf-norm, times max(1, |f|)
  double relative_tolerance = 1e-12;   // on (f_k - f_k+1) / max(|f_k|, |f_k+1|, 1)
};

struct BoxLbfgsResult {
  Eigen::VectorXd x;
  double value = 0.0;
  Eigen::VectorXd gradient;
  std::size_t iterations = 0;
  std::size_t evaluations = 0;
  bool converged = false;  // false: iteration limit or no acceptable step
};

// f(x, gradient) returns the value and fills the gradient; +inf (or NaN) marks
// a point where f is undefined, which the line search steps back from.
using BoxObjective = std::function<double(const Eigen::VectorXd& x, Eigen::VectorXd& gradient)>;

// Minimizes f over lower <= x <= upper from x0 (clamped into the box).
// Throws std::invalid_argument for mismatched sizes, lower > upper, or f not
// finite at the clamped start.
BoxLbfgsResult minimize_box_lbfgs(const BoxObjective& f, const Eigen::VectorXd& x0, const Eigen::VectorXd& lower,
                                  const Eigen::VectorXd& upper, const BoxLbfgsOptions& options = {});

}  // namespace ehagp
