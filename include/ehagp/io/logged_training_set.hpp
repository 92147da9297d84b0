#pragma once
// The data set `ehagp fit-gp` fits (and ehagp.fit_gp in Python): the GP pairs
// of a log, scaled, thinned to at most max_points evenly spaced in time.

#include <Eigen/Dense>
#include <cstddef>
#include <string>
#include <vector>

#include "ehagp/gp/marginal_likelihood.hpp"
#include "ehagp/io/log_table.hpp"

namespace ehagp {

// 1 / (population) std of each feature column; InputError naming source and the
// feature when one is constant over the log.
std::vector<double> standardizing_scales(const LoggedGpPairs& pairs, const std::vector<std::string>& features,
                                         const std::string& source);

// At most max_points pairs, evenly spaced in time (pair i * n / m), each feature
// times its scale; targets label + prior_shift u[k-1] (prior_shift = b_hat for the
// held-input prior mean, else 0), d_true shifted the same way.
GpTrainingSet logged_training_set(const LoggedGpPairs& pairs, const std::vector<double>& scales,
                                  std::size_t max_points, double prior_shift, Eigen::VectorXd& d_true);

}  // namespace ehagp
