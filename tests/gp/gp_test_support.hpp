#pragma once
// Independent dense reference for the GP tests: eqs. (7a, 7b, 8, 14) written
// out with Eigen's LLT from the pairs the test itself fed in; and the reader
// of the scikit-learn reference files (tests/data/gp/lml/).

#include <Eigen/Dense>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "ehagp/gp/gp_hyperparameters.hpp"
#include "ehagp/gp/marginal_likelihood.hpp"

namespace ehagp::test {

inline double rbf(const std::vector<double>& a, const std::vector<double>& b,
                  const GpHyperparameters& hp) {
  double r2 = 0.0;
  for (std::size_t d = 0; d < a.size(); ++d) {
    const double l = hp.lengthscales.size() == 1 ? hp.lengthscales[0] : hp.lengthscales[d];
    r2 += (a[d] - b[d]) * (a[d] - b[d]) / (l * l);
  }
  return hp.signal_std * hp.signal_std * std::exp(-r2 / 2.0);
}

struct DenseGp {
  std::vector<std::vector<double>> x;
  std::vector<double> y;
  GpHyperparameters hp;

  Eigen::MatrixXd covariance() const {  // K_N + sigma_eps^2 I
    const int n = static_cast<int>(x.size());
    Eigen::MatrixXd k(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) k(i, j) = rbf(x[i], x[j], hp);
    k.diagonal().array() += hp.noise_std * hp.noise_std;
    return k;
  }
  Eigen::MatrixXd factor() const { return covariance().llt().matrixL(); }
  void predict(const std::vector<double>& q, double& mean, double& variance) const {
    const int n = static_cast<int>(x.size());
    Eigen::VectorXd ks(n), yy(n);
    for (int i = 0; i < n; ++i) ks(i) = rbf(x[i], q, hp), yy(i) = y[i];
    const Eigen::LLT<Eigen::MatrixXd> llt(covariance());
    mean = ks.dot(llt.solve(yy));
    variance = rbf(q, q, hp) - ks.dot(llt.solve(ks));
  }
};

// sigma_f, the lengthscales, sigma_eps.
inline GpHyperparameters hyperparameters(double signal, std::vector<double> lengthscales, double noise) {
  GpHyperparameters hp;
  hp.signal_std = signal;
  hp.lengthscales = std::move(lengthscales);
  hp.noise_std = noise;
  return hp;
}

// The numbers of a reference line "tag,v1,v2,...".
inline std::vector<double> numbers_after_tag(const std::string& line) {
  std::vector<double> out;
  std::stringstream ss(line.substr(line.find(',') + 1));
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(std::stod(item));
  return out;
}

// Reference "data" rows (x_1..x_dim, y) as a training set.
inline GpTrainingSet training_set_from_rows(const std::vector<std::vector<double>>& rows, Eigen::Index dim,
                                            const std::string& source) {
  GpTrainingSet data;
  data.inputs.resize(static_cast<Eigen::Index>(rows.size()), dim);
  data.targets.resize(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].size() != static_cast<std::size_t>(dim) + 1) throw std::runtime_error("bad data row in " + source);
    for (Eigen::Index d = 0; d < dim; ++d) data.inputs(static_cast<Eigen::Index>(i), d) = rows[i][d];
    data.targets(static_cast<Eigen::Index>(i)) = rows[i].back();
  }
  return data;
}

}  // namespace ehagp::test
