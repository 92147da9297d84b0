#include "ehagp/control/compensator.hpp"

#include <algorithm>
#include <cmath>

namespace ehagp {

bool GpCompensator::learn(std::span<const double> features, double label) noexcept {
  const GpAddResult r = gp_.add(features, label);  // Algorithm 1, line 16
  return r != GpAddResult::kAdded;
}

DisturbanceEstimate GpCompensator::estimate(std::span<const double> features, double /*oracle_d*/) noexcept {
  const GpPrediction p = gp_.predict(features);  // eqs. (7a), (7b)
  return {p.mean, std::sqrt(std::max(p.latent_variance, 0.0))};
}

bool OracleCompensator::learn(std::span<const double> features, double label) noexcept {
  return residual_ != nullptr && residual_->learn(features, label - last_oracle_d_);
}

DisturbanceEstimate OracleCompensator::estimate(std::span<const double> features, double oracle_d) noexcept {
  last_oracle_d_ = std::isfinite(oracle_d) ? oracle_d : 0.0;
  if (residual_ == nullptr) return {oracle_d, 0.0};
  const DisturbanceEstimate f = residual_->estimate(features, oracle_d);
  return {oracle_d + f.mean, f.std};
}

void OracleCompensator::reset() noexcept {
  last_oracle_d_ = 0.0;
  if (residual_ != nullptr) residual_->reset();
}

BasisCompensator::BasisCompensator(const BasisRegression& regression, std::unique_ptr<GpCompensator> residual)
    : regression_(regression), residual_(std::move(residual)) {}

void BasisCompensator::set_basis(std::span<const double> h) noexcept {
  for (std::size_t i = 0; i < regression_.dim(); ++i) h_[i] = i < h.size() ? h[i] : 0.0;
}

bool BasisCompensator::learn(std::span<const double> features, double label) noexcept {
  const std::span<const double> h(h_.data(), regression_.dim());
  const bool skipped = !regression_.update(h, label);
  if (residual_ == nullptr) return skipped;
  return residual_->learn(features, label - regression_.mean(h)) || skipped;  // f learns what h^T beta misses
}

DisturbanceEstimate BasisCompensator::estimate(std::span<const double> features, double oracle_d) noexcept {
  const std::span<const double> h(h_.data(), regression_.dim());
  double mean = regression_.mean(h);
  double variance = std::max(regression_.variance(h), 0.0);
  if (residual_ != nullptr) {
    const DisturbanceEstimate f = residual_->estimate(features, oracle_d);
    mean += f.mean;
    variance += f.std * f.std;
  }
  return {mean, std::sqrt(variance)};
}

void BasisCompensator::reset() noexcept {
  regression_.reset();
  if (residual_ != nullptr) residual_->reset();
}

}  // namespace ehagp
