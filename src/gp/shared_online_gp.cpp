#include "ehagp/gp/shared_online_gp.hpp"

#include <cmath>

namespace ehagp {

std::size_t SharedOnlineGp::predict(std::span<const double> X, std::span<double> mean, std::span<double> std_dev,
                                    const std::atomic<bool>* stop) {
  const std::lock_guard lock(mutex_);
  const std::size_t d = gp_.input_dim();
  const std::size_t rows = X.size() / d;
  for (std::size_t i = 0; i < rows; ++i) {
    if (stop != nullptr && i % kStopCheckRows == 0 && stop->load(std::memory_order_relaxed)) return i;
    const GpPrediction p = gp_.predict(X.subspan(i * d, d));
    mean[i] = p.mean;
    std_dev[i] = std::sqrt(p.latent_variance);
  }
  return rows;
}

GpAddResult SharedOnlineGp::add(std::span<const double> x, double y) {
  const std::lock_guard lock(mutex_);
  return gp_.add(x, y);
}

}  // namespace ehagp
