#include "ehagp/gp/hyperparameter_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "ehagp/common/random.hpp"

namespace ehagp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kRefinedRestarts = 2;  // screened maxima refined on the whole set

using Vector = Eigen::VectorXd;

double standard_deviation(const Vector& v) {
  const double mean = v.mean();
  return std::sqrt((v.array() - mean).square().mean());
}

void check_bounds(const GpFitBounds& b, std::size_t count, std::size_t dim) {
  b.lower.validate(dim, "fit bounds: lower");
  b.upper.validate(dim, "fit bounds: upper");
  if (b.lower.lengthscales.size() != count || b.upper.lengthscales.size() != count) {
    throw std::invalid_argument("fit bounds have " + std::to_string(b.lower.lengthscales.size()) + " and " +
                                std::to_string(b.upper.lengthscales.size()) + " lengthscales: they need " +
                                std::to_string(count) + " (1 if isotropic, D if ARD)");
  }
  if (!(b.lower.noise_std > 0.0)) throw std::invalid_argument("fit bounds: lower noise_std must be > 0");
  const Vector lo = to_log_parameters(b.lower), hi = to_log_parameters(b.upper);
  for (Eigen::Index i = 0; i < lo.size(); ++i) {
    if (!(lo(i) <= hi(i))) {
      throw std::invalid_argument("fit bounds: lower > upper for log-hyperparameter " + std::to_string(i) +
                                  " (layout: sigma_f, gamma..., sigma_eps)");
    }
  }
}

// Restart 0: sigma_f = y_std, gamma_d = x_std_d (isotropic: their geometric mean), sigma_eps = 0.2 y_std.
GpHyperparameters data_guess(const GpTrainingSet& data, bool ard) {
  const double y_std = standard_deviation(data.targets);
  GpHyperparameters hp;
  hp.signal_std = y_std;
  hp.noise_std = 0.2 * y_std;
  hp.lengthscales.clear();
  double log_sum = 0.0;
  for (Eigen::Index d = 0; d < data.inputs.cols(); ++d) {
    const double x_std = standard_deviation(data.inputs.col(d));
    hp.lengthscales.push_back(x_std);
    log_sum += std::log(x_std);
  }
  if (!ard) hp.lengthscales = {std::exp(log_sum / static_cast<double>(data.dim()))};
  return hp;
}

// Rows i N / m, i < m, of the set.
GpTrainingSet evenly_spaced(const GpTrainingSet& data, std::size_t m) {
  GpTrainingSet out;
  out.prior_mean = data.prior_mean;
  out.inputs.resize(static_cast<Eigen::Index>(m), data.inputs.cols());
  out.targets.resize(static_cast<Eigen::Index>(m));
  for (std::size_t i = 0; i < m; ++i) {
    const auto src = static_cast<Eigen::Index>(i * data.size() / m), dst = static_cast<Eigen::Index>(i);
    out.inputs.row(dst) = data.inputs.row(src);
    out.targets(dst) = data.targets(src);
  }
  return out;
}

// -L(theta) and its gradient; +inf where K_y is not positive definite. Holds a reference to data.
BoxObjective negative_log_marginal_likelihood(const GpTrainingSet& data) {
  return [&data](const Vector& theta, Vector& gradient) {
    try {
      const MarginalLikelihood m = log_marginal_likelihood(data, from_log_parameters(theta));
      gradient = -m.gradient;
      return -m.value;
    } catch (const std::domain_error&) {
      return kInf;
    }
  };
}

}  // namespace

GpFitBounds default_fit_bounds(const GpTrainingSet& data, bool ard) {
  if (data.size() < 2 || data.dim() == 0) throw std::invalid_argument("GP fit needs at least 2 training pairs");
  const double y_std = standard_deviation(data.targets);
  if (!(y_std > 0.0) || !std::isfinite(y_std)) {
    throw std::invalid_argument("GP fit: the targets are constant (or not finite): nothing to fit");
  }
  GpFitBounds b;
  b.lower.signal_std = 1e-3 * y_std, b.upper.signal_std = 10.0 * y_std;
  b.lower.noise_std = 1e-4 * y_std, b.upper.noise_std = 10.0 * y_std;
  b.lower.lengthscales.clear(), b.upper.lengthscales.clear();
  double lo = kInf, hi = 0.0;
  for (Eigen::Index d = 0; d < data.inputs.cols(); ++d) {
    const double x_std = standard_deviation(data.inputs.col(d));
    if (!(x_std > 0.0) || !std::isfinite(x_std)) {
      throw std::invalid_argument("GP fit: input " + std::to_string(d) + " is constant (or not finite): drop it");
    }
    b.lower.lengthscales.push_back(1e-2 * x_std), b.upper.lengthscales.push_back(1e2 * x_std);
    lo = std::min(lo, 1e-2 * x_std), hi = std::max(hi, 1e2 * x_std);
  }
  if (!ard) b.lower.lengthscales = {lo}, b.upper.lengthscales = {hi};
  return b;
}

GpFitResult fit_hyperparameters(const GpTrainingSet& data, const GpFitOptions& options) {
  if (options.restarts == 0) throw std::invalid_argument("GP fit: restarts = 0 is not allowed: it must be >= 1");
  const std::size_t count = options.ard ? data.dim() : 1;
  GpFitResult result;
  result.bounds = options.use_bounds ? options.bounds : default_fit_bounds(data, options.ard);
  check_bounds(result.bounds, count, data.dim());
  const Vector lower = to_log_parameters(result.bounds.lower), upper = to_log_parameters(result.bounds.upper);

  result.screened = options.screening_points > 0 && data.size() > options.screening_points;
  const GpTrainingSet subset = result.screened ? evenly_spaced(data, options.screening_points) : GpTrainingSet{};
  const BoxObjective whole = negative_log_marginal_likelihood(data);
  const BoxObjective search = result.screened ? negative_log_marginal_likelihood(subset) : whole;

  SplitMix64 rng(options.seed);
  std::vector<BoxLbfgsResult> searches;  // per restart
  for (std::size_t r = 0; r < options.restarts; ++r) {
    Vector start = to_log_parameters(data_guess(data, options.ard));
    if (r > 0) {
      for (Eigen::Index i = 0; i < start.size(); ++i) {
        start(i) = lower(i) + rng.uniform_from_zero() * (upper(i) - lower(i));
      }
    }
    start = start.cwiseMax(lower).cwiseMin(upper);
    GpFitRestart run;
    run.start = run.hyperparameters = from_log_parameters(start);
    run.log_marginal_likelihood = -kInf;
    Vector gradient(start.size());
    BoxLbfgsResult opt;
    if (std::isfinite(search(start, gradient))) {
      opt = minimize_box_lbfgs(search, start, lower, upper, options.lbfgs);
      run.hyperparameters = from_log_parameters(opt.x);
      run.log_marginal_likelihood = -opt.value;
      run.iterations = opt.iterations;
      run.converged = opt.converged;
    }
    searches.push_back(std::move(opt));
    result.restarts.push_back(std::move(run));
    if (options.progress) options.progress({r + 1, options.restarts + (result.screened ? kRefinedRestarts : 0), false});
  }

  // The restarts by likelihood; without screening the first is the answer, with
  // it the best kRefinedRestarts are refined on the whole set.
  std::vector<std::size_t> order;
  for (std::size_t r = 0; r < options.restarts; ++r) {
    if (std::isfinite(result.restarts[r].log_marginal_likelihood)) order.push_back(r);
  }
  if (order.empty()) throw std::runtime_error("GP fit: the marginal likelihood is undefined at every starting point");
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return result.restarts[a].log_marginal_likelihood > result.restarts[b].log_marginal_likelihood;
  });
  const std::size_t candidates = result.screened ? std::min(order.size(), kRefinedRestarts) : 1;
  result.log_marginal_likelihood = -kInf;
  for (std::size_t c = 0; c < candidates; ++c) {
    const std::size_t r = order[c];
    BoxLbfgsResult opt = searches[r];
    if (result.screened) {
      Vector gradient(opt.x.size());
      if (!std::isfinite(whole(opt.x, gradient))) continue;
      opt = minimize_box_lbfgs(whole, opt.x, lower, upper, options.lbfgs);
      if (options.progress) options.progress({options.restarts + c + 1, options.restarts + candidates, true});
    }
    if (-opt.value <= result.log_marginal_likelihood) continue;
    result.hyperparameters = from_log_parameters(opt.x);
    result.log_marginal_likelihood = -opt.value;
    result.gradient = -opt.gradient;
    result.iterations = opt.iterations;
    result.converged = opt.converged;
    result.best_restart = r;
  }
  if (!std::isfinite(result.log_marginal_likelihood)) {
    throw std::runtime_error("GP fit: the marginal likelihood of the whole set is undefined at the screened maxima");
  }
  return result;
}

}  // namespace ehagp
