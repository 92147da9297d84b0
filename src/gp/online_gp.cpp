#include "ehagp/gp/online_gp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "ehagp/common/validate.hpp"

namespace ehagp {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool all_finite(std::span<const double> x) noexcept {
  return std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); });
}


std::size_t checked_capacity(std::size_t capacity) {
  if (capacity == 0) throw std::invalid_argument("capacity = 0 is not allowed: it must be >= 1");
  return capacity;
}

}  // namespace

void GpNumericalOptions::validate() const {
  require_in_range("min_pivot_ratio", min_pivot_ratio, 0.0, 1.0);
}

OnlineGp::OnlineGp(std::size_t input_dim, std::size_t capacity,
                   const GpHyperparameters& hyperparameters, std::unique_ptr<WindowPolicy> policy,
                   PriorMean mean, const GpNumericalOptions& options)
    : kernel_(input_dim, hyperparameters),
      noise_variance_(hyperparameters.noise_std * hyperparameters.noise_std),
      policy_(policy ? std::move(policy) : std::make_unique<FifoPolicy>()),
      prior_mean_(std::move(mean)),
      options_(options),
      capacity_(checked_capacity(capacity)),
      track_inverse_diagonal_(policy_->needs_inverse_diagonal()),
      inputs_(capacity + 1, input_dim),
      targets_(capacity + 1, 1),
      jitter_(capacity + 1, 1),
      factor_(capacity + 1),
      weights_(capacity + 1),
      inverse_diagonal_(track_inverse_diagonal_ ? capacity + 1 : 0),
      query_input_(input_dim),
      query_storage_(capacity + 1 + SlidingCholesky::kLine),
      query_solve_(query_storage_.data(), capacity + 1),
      scratch_(capacity + 1) {
  options_.validate();
  if (options_.consistency_check_interval > 0) check_factor_.emplace(capacity + 1);
}

std::span<const double> OnlineGp::input(std::size_t i) const noexcept {
  return {inputs_.data() + i * input_dim(), input_dim()};
}

void OnlineGp::solve_at(std::span<const double> x) noexcept {
  const std::size_t n = size();
  std::copy(x.begin(), x.end(), query_input_.begin());
  query_prior_ = prior_mean_(x);
  query_solve_ = {query_storage_.data() + factor_.rhs_line_offset(), capacity_ + 1};
  kernel_.evaluate_against(x.data(), inputs_.data(), n, query_solve_.data());  // k(s, s*)
  // v = U^-1 k(s, s*). With K_N + sigma^2 I = U D U^T: k*^T (K + sigma^2 I)^-1 k*
  // = v^T D^-1 v and k*^T (K + sigma^2 I)^-1 h~ = v^T D^-1 U^-1 h~ = v.weights.
  SlidingCholesky::SolveProducts products;
  if (pending_eviction_) {  // the products summed, and the row that add() appends written, in the same pass
    products = factor_.remove(*pending_eviction_, weights_, query_solve_);
    query_row_written_from_ = *pending_eviction_;
    pending_eviction_.reset();
  } else {
    factor_.forward_solve(query_solve_);
    products = factor_.products(query_solve_, weights_);
    query_row_written_from_ = SlidingCholesky::kNoneWritten;
  }
  query_vv_ = products.vv;
  query_v_solved_ = products.v_weights;
  query_valid_ = true;
}

GpPrediction OnlineGp::predict(std::span<const double> x) noexcept {
  if (x.size() != input_dim() || !all_finite(x)) {
    ++diagnostics_.invalid_queries;
    query_valid_ = false;
    return {kNaN, kNaN};
  }
  solve_at(x);
  // eq. (7a): mu(s*) + k*^T (K + sigma^2 I)^-1 h~
  const double mean = query_prior_ + query_v_solved_;
  // eq. (7b): k(s*, s*) - k*^T (K + sigma^2 I)^-1 k*
  double variance = kernel_.signal_variance() - query_vv_;
  if (variance < 0.0) {
    variance = 0.0;
    ++diagnostics_.variance_clamps;
  }
  return {mean, variance};
}

double OnlineGp::predictive_variance(std::span<const double> x) noexcept {
  return predict(x).latent_variance + noise_variance_;  // V(h-bar*) = V(h*) + sigma_eps^2, eq. (6)
}

GpAddResult OnlineGp::add(std::span<const double> x, double y) noexcept {
  if (x.size() != input_dim()) {
    ++diagnostics_.rejected;
    ++diagnostics_.rejected_wrong_dimension;
    return GpAddResult::kRejectedWrongDimension;
  }
  if (!all_finite(x) || !std::isfinite(y)) {
    ++diagnostics_.rejected;
    ++diagnostics_.rejected_non_finite;
    return GpAddResult::kRejectedNonFinite;
  }
  if (size() == capacity_ && !policy_->admits_when_full()) {
    ++diagnostics_.rejected;
    ++diagnostics_.rejected_full;
    return GpAddResult::kRejectedFull;
  }
  if (!query_valid_ || !std::equal(x.begin(), x.end(), query_input_.begin())) solve_at(x);

  // New pivot d_n: Schur complement of K + sigma^2 I for the new pair.
  const double prior_diagonal = kernel_.signal_variance() + noise_variance_;
  double pivot_sq = prior_diagonal - query_vv_;
  const double floor = options_.min_pivot_ratio * prior_diagonal;
  double jitter = 0.0;
  if (!(pivot_sq >= floor)) {
    if (!options_.repair_with_jitter || !std::isfinite(pivot_sq)) {
      ++diagnostics_.rejected;
      ++diagnostics_.rejected_ill_conditioned;
      return GpAddResult::kRejectedIllConditioned;
    }
    jitter = floor - pivot_sq;
    pivot_sq = floor;
    ++diagnostics_.jitter_repairs;
  }
  const std::size_t n = size();
  if (track_inverse_diagonal_) update_inverse_diagonal_for_append(pivot_sq);

  inputs_.push_back(x);  // row n
  targets_.push_back({&y, 1});
  jitter_.push_back({&jitter, 1});
  const double residual = y - query_prior_;                  // h~_n
  weights_[n] = (residual - query_v_solved_) / pivot_sq;     // last entry of D^-1 U^-1 h~
  factor_.append(query_solve_, pivot_sq, query_row_written_from_);
  query_valid_ = false;
  ++diagnostics_.added;

  if (size() > capacity_) {
    const WindowView view{size(), std::span<const double>(inverse_diagonal_.data(),
                                                          track_inverse_diagonal_ ? size() : 0)};
    evict(policy_->select_eviction(view));
  }
  if (options_.consistency_check_interval > 0 &&
      ++adds_since_check_ >= options_.consistency_check_interval) {
    adds_since_check_ = 0;
    record_consistency();
  }
  return jitter > 0.0 ? GpAddResult::kAddedWithJitter : GpAddResult::kAdded;
}

void OnlineGp::update_inverse_diagonal_for_append(double pivot) noexcept {
  // (K+)^-1 = [A^-1 + w w^T / d, -w / d; -w^T / d, 1 / d], w = A^-1 k = U^-T D^-1 v, d the new pivot.
  const std::size_t n = size();
  const std::span<const double> inverse_pivots = factor_.inverse_pivots();
  for (std::size_t i = 0; i < n; ++i) scratch_[i] = query_solve_[i] * inverse_pivots[i];
  factor_.backward_solve(scratch_);
  const double inv_pivot = 1.0 / pivot;
  for (std::size_t i = 0; i < n; ++i) inverse_diagonal_[i] += scratch_[i] * scratch_[i] * inv_pivot;
  inverse_diagonal_[n] = inv_pivot;
}

void OnlineGp::update_inverse_diagonal_for_removal(std::size_t index) noexcept {
  // With a = A^-1 e_r = U^-T D^-1 U^-1 e_r: (A without r)^-1 = (A^-1 without r) - a a^T / a_r.
  const std::size_t n = size();
  std::fill(scratch_.begin(), scratch_.end(), 0.0);
  scratch_[index] = 1.0;
  factor_.forward_solve(scratch_);
  const std::span<const double> inverse_pivots = factor_.inverse_pivots();
  for (std::size_t i = 0; i < n; ++i) scratch_[i] *= inverse_pivots[i];
  factor_.backward_solve(scratch_);
  const double ar = scratch_[index];
  for (std::size_t i = 0; i < n; ++i) inverse_diagonal_[i] -= scratch_[i] * scratch_[i] / ar;
  std::copy(inverse_diagonal_.begin() + static_cast<std::ptrdiff_t>(index + 1),
            inverse_diagonal_.begin() + static_cast<std::ptrdiff_t>(n),
            inverse_diagonal_.begin() + static_cast<std::ptrdiff_t>(index));
}

void OnlineGp::complete_eviction() noexcept {
  if (!pending_eviction_) return;
  factor_.remove(*pending_eviction_, weights_);
  pending_eviction_.reset();
  query_valid_ = false;
}

const SlidingCholesky& OnlineGp::factor() noexcept {
  complete_eviction();
  return factor_;
}

void OnlineGp::evict(std::size_t index) noexcept {
  if (track_inverse_diagonal_) update_inverse_diagonal_for_removal(index);
  pending_eviction_ = index;  // factor_ and weights_: at the next solve
  inputs_.erase(index);
  targets_.erase(index);
  jitter_.erase(index);
  ++diagnostics_.evicted;
}

double OnlineGp::consistency_drift() noexcept {
  complete_eviction();
  return drift_between(factor_, *check_factor_);
}

double OnlineGp::consistency_error() const {
  SlidingCholesky current = factor_;
  if (pending_eviction_) {
    std::vector<double> weights = weights_;
    current.remove(*pending_eviction_, weights);
  }
  SlidingCholesky fresh(capacity_ + 1);
  return drift_between(current, fresh);
}

double OnlineGp::drift_between(const SlidingCholesky& current, SlidingCholesky& fresh) const noexcept {
  const std::size_t n = size();
  const std::size_t d = input_dim();
  fresh.resize(n);
  for (std::size_t j = 0; j < n; ++j) {  // K_N + sigma^2 I + diag(jitter), eq. (8)
    double* c = fresh.column(j);
    const double* xj = inputs_.data() + j * d;
    kernel_.evaluate_against(xj, xj, n - j, c);
    c[0] += noise_variance_ + jitter_.data()[j];
  }
  if (!fresh.factorize()) return std::numeric_limits<double>::infinity();
  double max_diff = 0.0;
  double max_entry = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = j; i < n; ++i) {
      max_diff = std::max(max_diff, std::abs(current(i, j) - fresh(i, j)));
      max_entry = std::max(max_entry, std::abs(fresh(i, j)));
    }
  }
  return n == 0 ? 0.0 : max_diff / max_entry;
}

double OnlineGp::check_consistency() {
  if (!check_factor_) check_factor_.emplace(capacity_ + 1);
  return record_consistency();
}

double OnlineGp::record_consistency() noexcept {
  const double drift = consistency_drift();
  diagnostics_.last_consistency_drift = drift;
  diagnostics_.max_consistency_drift = std::max(diagnostics_.max_consistency_drift, drift);
  ++diagnostics_.consistency_checks;
  return drift;
}

void OnlineGp::clear() noexcept {
  factor_.clear();
  inputs_.clear();
  targets_.clear();
  jitter_.clear();
  pending_eviction_.reset();
  query_valid_ = false;
  adds_since_check_ = 0;
  diagnostics_ = GpDiagnostics{};
}

}  // namespace ehagp
