#include "ehagp/gp/marginal_likelihood.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "ehagp/gp/rbf_kernel.hpp"

namespace ehagp {
namespace {

void check(const GpTrainingSet& data, const GpHyperparameters& hp) {
  if (data.size() == 0 || data.dim() == 0) {
    throw std::invalid_argument("GP training set is empty: it needs at least one input of dimension >= 1");
  }
  if (static_cast<std::size_t>(data.inputs.rows()) != data.size()) {
    throw std::invalid_argument("GP training set has " + std::to_string(data.inputs.rows()) + " inputs and " +
                                std::to_string(data.size()) + " targets: they must match");
  }
  if (!data.inputs.allFinite() || !data.targets.allFinite() || !std::isfinite(data.prior_mean)) {
    throw std::invalid_argument("GP training set contains a non-finite value");
  }
  hp.validate(data.dim());
  if (!(hp.noise_std > 0.0)) {
    throw std::invalid_argument("noise_std = 0 is not allowed for the marginal likelihood: it must be > 0");
  }
}

// K_f of eq. (14) over the training inputs.
Eigen::MatrixXd signal_covariance(const GpTrainingSet& data, const RbfKernel& kernel) {
  const Eigen::Index n = data.inputs.rows();
  Eigen::MatrixXd k(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double* xj = data.inputs.row(j).data();
    for (Eigen::Index i = j; i < n; ++i) k(i, j) = k(j, i) = kernel(data.inputs.row(i).data(), xj);
  }
  return k;
}

// K_y = K_f + sigma_eps^2 I, factored; throws std::domain_error if not positive definite.
Eigen::LLT<Eigen::MatrixXd> factor(const Eigen::MatrixXd& k_f, double noise_std) {
  Eigen::MatrixXd k_y = k_f;
  k_y.diagonal().array() += noise_std * noise_std;
  Eigen::LLT<Eigen::MatrixXd> llt(k_y);
  if (llt.info() != Eigen::Success) {
    throw std::domain_error("K_f + sigma_eps^2 I is not numerically positive definite (noise_std = " +
                            std::to_string(noise_std) + " too small for these inputs)");
  }
  return llt;
}

// What the likelihood and the training posterior share: the checked inputs,
// K_f, the factor of K_y, r = y - m and alpha = K_y^-1 r (eq. 7a).
struct SolvedSystem {
  RbfKernel kernel;
  Eigen::MatrixXd k_f;
  Eigen::LLT<Eigen::MatrixXd> llt;
  Eigen::VectorXd r;
  Eigen::VectorXd alpha;
};

SolvedSystem solve_system(const GpTrainingSet& data, const GpHyperparameters& hp) {
  check(data, hp);
  RbfKernel kernel(data.dim(), hp);
  Eigen::MatrixXd k_f = signal_covariance(data, kernel);
  Eigen::LLT<Eigen::MatrixXd> llt = factor(k_f, hp.noise_std);
  Eigen::VectorXd r = data.targets.array() - data.prior_mean;
  Eigen::VectorXd alpha = llt.solve(r);
  return {std::move(kernel), std::move(k_f), std::move(llt), std::move(r), std::move(alpha)};
}

}  // namespace

Eigen::VectorXd to_log_parameters(const GpHyperparameters& hp) {
  const auto l = static_cast<Eigen::Index>(hp.lengthscales.size());
  Eigen::VectorXd theta(l + 2);
  theta(0) = std::log(hp.signal_std);
  for (Eigen::Index d = 0; d < l; ++d) theta(1 + d) = std::log(hp.lengthscales[static_cast<std::size_t>(d)]);
  theta(l + 1) = std::log(hp.noise_std);
  return theta;
}

GpHyperparameters from_log_parameters(const Eigen::VectorXd& theta) {
  if (theta.size() < 3) {
    throw std::invalid_argument("log-hyperparameter vector has " + std::to_string(theta.size()) +
                                " entries: it needs >= 3 (log sigma_f, log gamma..., log sigma_eps)");
  }
  const Eigen::Index l = theta.size() - 2;
  GpHyperparameters hp;
  hp.signal_std = std::exp(theta(0));
  hp.lengthscales.resize(static_cast<std::size_t>(l));
  for (Eigen::Index d = 0; d < l; ++d) hp.lengthscales[static_cast<std::size_t>(d)] = std::exp(theta(1 + d));
  hp.noise_std = std::exp(theta(l + 1));
  return hp;
}

MarginalLikelihood log_marginal_likelihood(const GpTrainingSet& data, const GpHyperparameters& hp,
                                           bool with_gradient) {
  const SolvedSystem sys = solve_system(data, hp);
  const auto& [kernel, k_f, llt, r, alpha] = sys;
  const auto n = static_cast<double>(data.size());

  MarginalLikelihood out;
  const Eigen::MatrixXd l = llt.matrixL();
  out.value = -0.5 * r.dot(alpha) - l.diagonal().array().log().sum() - 0.5 * n * std::log(2.0 * std::numbers::pi);
  if (!with_gradient) return out;

  // W = alpha alpha^T - K_y^-1 (symmetric), so each gradient is 1/2 sum_ij W_ij dK_ij.
  const Eigen::Index size = r.size();
  Eigen::MatrixXd w = -llt.solve(Eigen::MatrixXd::Identity(size, size));
  w.noalias() += alpha * alpha.transpose();

  const std::size_t dim = data.dim();
  const std::size_t count = hp.lengthscales.size();  // 1 or dim
  const auto scales = kernel.lengthscales();
  out.gradient = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(count) + 2);
  out.gradient(0) = (w.array() * k_f.array()).sum();                                // 1/2 tr(W 2 K_f)
  out.gradient(static_cast<Eigen::Index>(count) + 1) = hp.noise_std * hp.noise_std * w.trace();  // 1/2 tr(W 2 s^2 I)
  for (Eigen::Index j = 0; j < size; ++j) {
    const double* xj = data.inputs.row(j).data();
    for (Eigen::Index i = j + 1; i < size; ++i) {  // the diagonal has s = s': no term
      const double* xi = data.inputs.row(i).data();
      const double wk = w(i, j) * k_f(i, j);  // twice (i, j and j, i), times the 1/2 of eq. 5.9
      for (std::size_t d = 0; d < dim; ++d) {
        const double t = (xi[d] - xj[d]) / scales[d];
        out.gradient(1 + static_cast<Eigen::Index>(count == 1 ? 0 : d)) += wk * t * t;
      }
    }
  }
  return out;
}

TrainingPosterior training_posterior(const GpTrainingSet& data, const GpHyperparameters& hp) {
  const SolvedSystem sys = solve_system(data, hp);
  const Eigen::VectorXd& alpha = sys.alpha;
  const Eigen::Index size = alpha.size();
  const Eigen::MatrixXd k_inv = sys.llt.solve(Eigen::MatrixXd::Identity(size, size));

  // Eqs. (7a, 7b) at the training inputs, with K_f = K_y - s^2 I so that no large
  // terms cancel when sigma_f >> sigma_eps: K_f alpha = r - s^2 alpha and
  // K_f - K_f K_y^-1 K_f = s^2 I - s^4 K_y^-1.
  const double s2 = hp.noise_std * hp.noise_std;
  TrainingPosterior out;
  out.mean = data.targets - s2 * alpha;
  out.latent_variance = s2 - s2 * s2 * k_inv.diagonal().array();
  out.loo_variance = k_inv.diagonal().cwiseInverse();
  out.loo_mean = data.targets.array() - alpha.array() * out.loo_variance.array();
  return out;
}

}  // namespace ehagp
