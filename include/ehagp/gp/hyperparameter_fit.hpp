#pragma once
// Hyperparameters (sigma_f, gamma_d of eq. 14, sigma_eps of eq. 6) by
// maximizing the log marginal likelihood (marginal_likelihood.hpp) over a
// batch of logged pairs, offline.
//
// The search is in theta = log-hyperparameters, inside a box [lower, upper]
// (by default from the spread of the data, see default_fit_bounds), by the
// projected L-BFGS of lbfgsb.hpp on -L.
// Restart 0 starts from a guess from the data; restarts 1.. start from
// uniform draws of theta inside the box, from the SplitMix64 stream of
// common/random.hpp seeded by `seed` (the same on every platform). The best maximum is returned.
// Screening: with more than screening_points pairs, the restarts run on an
// evenly spaced subset of that many (each step O(M^3) instead of O(N^3)), and
// the best two of them are then refined on the whole set by L-BFGS (the
// likelihood can have several maxima, whose order a subset may not keep).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Dense>

#include "ehagp/gp/gp_hyperparameters.hpp"
#include "ehagp/gp/lbfgsb.hpp"
#include "ehagp/gp/marginal_likelihood.hpp"

namespace ehagp {

// Box of the search, in hyperparameter units (lengthscales of size 1 or D).
struct GpFitBounds {
  GpHyperparameters lower;
  GpHyperparameters upper;
};

// With y_std the std of the targets and x_std_d of input d:
//   sigma_f in [1e-3, 10] y_std, sigma_eps in [1e-4, 10] y_std (so cond(K_y) <= 1e10 N),
//   gamma_d in [1e-2, 1e2] x_std_d (isotropic: [1e-2 min_d, 1e2 max_d] x_std_d).
// Throws std::invalid_argument if the targets or an input are constant.
GpFitBounds default_fit_bounds(const GpTrainingSet& data, bool ard);

// What a fit has done so far, for progress output.
struct GpFitProgress {
  std::size_t done = 0;   // searches finished: the restarts, then the refinements of a screened fit
  std::size_t total = 0;  // restarts + refinements (the number of refinements is known after the restarts)
  bool refining = false;  // the last one finished was a refinement on the whole set
};

struct GpFitOptions {
  bool ard = true;             // one lengthscale per input; false: one for all
  std::size_t restarts = 5;    // >= 1 starting points
  std::uint64_t seed = 1;
  GpFitBounds bounds;          // used if use_bounds; else default_fit_bounds
  bool use_bounds = false;
  std::size_t screening_points = 300;  // 0: every restart on the whole set
  BoxLbfgsOptions lbfgs;
  // Called after each search (empty: none); the fit's thread, so it should be quick.
  std::function<void(const GpFitProgress&)> progress;
};

struct GpFitRestart {
  GpHyperparameters start;
  GpHyperparameters hyperparameters;
  double log_marginal_likelihood = 0.0;  // on the set searched (screened: the subset); -inf if undefined at the start
  std::size_t iterations = 0;
  bool converged = false;
};

struct GpFitResult {
  GpHyperparameters hyperparameters;  // the best maximum
  double log_marginal_likelihood = 0.0;  // on the whole set
  Eigen::VectorXd gradient;           // dL/dtheta there (layout of marginal_likelihood.hpp)
  std::size_t iterations = 0;         // of the run that ended there (screened: the refinement)
  bool converged = false;             // of that run
  std::size_t best_restart = 0;
  bool screened = false;              // restarts on a subset, then refined
  GpFitBounds bounds;                 // the box searched
  std::vector<GpFitRestart> restarts;
};

// Throws std::invalid_argument for an invalid data set, options or bounds,
// and std::runtime_error if no restart found a point where L is defined.
GpFitResult fit_hyperparameters(const GpTrainingSet& data, const GpFitOptions& options = {});

}  // namespace ehagp
