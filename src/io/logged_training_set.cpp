#include "ehagp/io/logged_training_set.hpp"

#include <algorithm>
#include <cmath>

#include "ehagp/control/training_pair.hpp"
#include "ehagp/io/errors.hpp"

namespace ehagp {

std::vector<double> standardizing_scales(const LoggedGpPairs& pairs, const std::vector<std::string>& features,
                                         const std::string& source) {
  std::vector<double> scales;
  for (Eigen::Index d = 0; d < pairs.features.cols(); ++d) {
    const auto col = pairs.features.col(d).array();
    const double std = std::sqrt((col - col.mean()).square().mean());
    if (!(std > 0.0)) {
      throw InputError(source + ": feature " + features[static_cast<std::size_t>(d)] +
                       " is constant over the log: drop it from --features");
    }
    scales.push_back(1.0 / std);
  }
  return scales;
}

GpTrainingSet logged_training_set(const LoggedGpPairs& pairs, const std::vector<double>& scales,
                                  std::size_t max_points, double prior_shift, Eigen::VectorXd& d_true) {
  const auto n = static_cast<std::size_t>(pairs.labels.size());
  const std::size_t m = std::min(n, max_points);
  GpTrainingSet data;
  data.inputs.resize(static_cast<Eigen::Index>(m), pairs.features.cols());
  data.targets.resize(static_cast<Eigen::Index>(m));
  d_true.resize(static_cast<Eigen::Index>(m));
  for (std::size_t i = 0; i < m; ++i) {
    const auto src = static_cast<Eigen::Index>(i * n / m);
    const auto dst = static_cast<Eigen::Index>(i);
    for (Eigen::Index d = 0; d < pairs.features.cols(); ++d) {
      data.inputs(dst, d) = scales[static_cast<std::size_t>(d)] * pairs.features(src, d);
    }
    data.targets(dst) = gp_target(pairs.labels(src), pairs.held_u(src), prior_shift);
    d_true(dst) = gp_target(pairs.d_true(src), pairs.held_u(src), prior_shift);
  }
  return data;
}

}  // namespace ehagp
