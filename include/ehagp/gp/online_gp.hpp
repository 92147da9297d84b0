#pragma once
// Online GP regression (paper, section 3; Algorithm 1, lines 9-11 and 16) over
// a bounded window of training pairs, updated exactly in O(N^2) per pair: the
// factorization U D U^T of K_N + sigma_eps^2 I (eq. 8; U D^1/2 is its Cholesky
// factor) and the weights D^-1 U^-1 h~ of the targets are kept and updated,
// never refactorized in steady state.
//
// Hot path: predict() and add() allocate nothing, throw nothing, print nothing;
// every storage is allocated by the constructor.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "ehagp/gp/gp_hyperparameters.hpp"
#include "ehagp/gp/mirrored_rows.hpp"
#include "ehagp/gp/sliding_cholesky.hpp"
#include "ehagp/gp/prior_mean.hpp"
#include "ehagp/gp/rbf_kernel.hpp"
#include "ehagp/gp/window_policy.hpp"

namespace ehagp {

struct GpPrediction {
  double mean;             // E(h* | D_N), eq. (7a)
  double latent_variance;  // V(h* | D_N), eq. (7b), clamped at >= 0; no sigma_eps^2
};

enum class GpAddResult {
  kAdded,
  kAddedWithJitter,          // the new pivot was too small and was raised by jitter
  kRejectedNonFinite,        // NaN or infinite input or target; model unchanged
  kRejectedWrongDimension,   // x.size() != input_dim(); model unchanged
  kRejectedIllConditioned,   // pivot too small and jitter repair disabled; model unchanged
  kRejectedFull,             // window full and the policy admits no more pairs
};

struct GpNumericalOptions {
  // A new pivot d^2 below min_pivot_ratio * (sigma_f^2 + sigma_eps^2) is
  // repaired (raised to that floor by a jitter on the pair's own diagonal
  // entry) or, if repair_with_jitter is false, the pair is rejected.
  double min_pivot_ratio = 1e-10;
  bool repair_with_jitter = true;
  // Every this many accepted pairs add() runs check_consistency() (O(N^3));
  // 0 = never.
  std::size_t consistency_check_interval = 0;

  void validate() const;  // throws std::invalid_argument
};

struct GpDiagnostics {
  std::uint64_t added = 0;            // pairs accepted (including jitter-repaired ones)
  std::uint64_t evicted = 0;          // pairs dropped by the window policy
  std::uint64_t jitter_repairs = 0;
  std::uint64_t rejected = 0;         // sum of the four counts below
  std::uint64_t rejected_non_finite = 0;
  std::uint64_t rejected_wrong_dimension = 0;
  std::uint64_t rejected_ill_conditioned = 0;
  std::uint64_t rejected_full = 0;
  std::uint64_t invalid_queries = 0;  // predict() with a non-finite or wrong-size input
  std::uint64_t variance_clamps = 0;  // latent variance came out < 0 and was set to 0
  std::uint64_t consistency_checks = 0;
  double last_consistency_drift = 0.0;
  double max_consistency_drift = 0.0;
};

class OnlineGp {
 public:
  // Throws std::invalid_argument on input_dim == 0, capacity == 0, invalid
  // hyperparameters or options. A null policy means FIFO.
  OnlineGp(std::size_t input_dim, std::size_t capacity, const GpHyperparameters& hyperparameters,
           std::unique_ptr<WindowPolicy> policy = nullptr, PriorMean mean = {},
           const GpNumericalOptions& options = {});

  // Posterior mean and latent variance at x, eqs. (7a, 7b). A non-finite or
  // wrong-size x gives NaN for both (counted in invalid_queries).
  GpPrediction predict(std::span<const double> x) noexcept;
  // Variance of a noisy observation at x: latent variance + sigma_eps^2.
  double predictive_variance(std::span<const double> x) noexcept;
  // Adds the pair (x, y), evicting one pair by the policy when the window is
  // full. If x equals the input of the last predict() and the model has not
  // changed since, that predict's triangular solve is reused.
  GpAddResult add(std::span<const double> x, double y) noexcept;

  std::size_t size() const noexcept { return factor_.size() - (pending_eviction_ ? 1 : 0); }
  std::size_t capacity() const noexcept { return capacity_; }
  std::size_t input_dim() const noexcept { return kernel_.input_dim(); }
  const GpDiagnostics& diagnostics() const noexcept { return diagnostics_; }
  const RbfKernel& kernel() const noexcept { return kernel_; }
  const WindowPolicy& policy() const noexcept { return *policy_; }

  // Stored pair i (oldest first), and the factor of K_N + sigma_eps^2 I in
  // the same order. An eviction reaches the factor at the next triangular
  // solve; factor() applies a pending one first.
  std::span<const double> input(std::size_t i) const noexcept;
  double target(std::size_t i) const noexcept { return targets_.data()[i]; }
  const SlidingCholesky& factor() noexcept;

  // Refactorizes K_N + sigma_eps^2 I from the stored pairs and returns
  // max |L - L_fresh| / max |L_fresh| (infinite if the fresh factorization
  // fails); records it in the diagnostics. The model itself is not changed.
  // Allocates a workspace on first use unless consistency_check_interval > 0.
  double check_consistency();
  // The same drift, without recording it: for read-only holders (SmcController::gp()).
  // Allocates two factor-sized workspaces; may throw std::bad_alloc.
  double consistency_error() const;

  // Drops every pair and resets the diagnostics.
  void clear() noexcept;

 private:
  void solve_at(std::span<const double> x) noexcept;  // fills the query cache
  void complete_eviction() noexcept;                  // without a solve to share
  void evict(std::size_t index) noexcept;
  void update_inverse_diagonal_for_append(double pivot) noexcept;
  void update_inverse_diagonal_for_removal(std::size_t index) noexcept;
  double consistency_drift() noexcept;
  // max |current - fresh| / max |fresh| for fresh = the factor of the stored pairs (computed into it).
  double drift_between(const SlidingCholesky& current, SlidingCholesky& fresh) const noexcept;
  double record_consistency() noexcept;  // consistency_drift() into the diagnostics

  RbfKernel kernel_;
  double noise_variance_;
  std::unique_ptr<WindowPolicy> policy_;
  PriorMean prior_mean_;
  GpNumericalOptions options_;
  std::size_t capacity_;
  bool track_inverse_diagonal_;

  // Window, oldest first, capacity + 1 rows (one pair beyond a full window
  // while the policy chooses which pair to drop); dropping the oldest moves nothing.
  MirroredRows inputs_;            // D per pair
  MirroredRows targets_;           // h-bar(s_i), eq. (6)
  MirroredRows jitter_;            // extra diagonal of a repaired pair
  SlidingCholesky factor_;         // U D U^T = K_N + sigma_eps^2 I + diag(jitter)
  // An eviction leaves the pair's row and column in factor_ (and its entry in
  // weights_) until the next triangular solve, which removes them in the same
  // pass over L (one pass per control tick instead of two).
  std::optional<std::size_t> pending_eviction_;
  std::vector<double> weights_;    // D^-1 U^-1 h~, h~_i = h-bar(s_i) - mu(s_i)
  std::vector<double> inverse_diagonal_;  // diag((L L^T)^-1) if the policy needs it

  // The last query: v = U^-1 k(s, s*), shared by mean, variance and the next add().
  std::vector<double> query_input_;
  // In query_storage_ (cache-line aligned, a line longer), where the factor's
  // remove() solves it in place (SlidingCholesky::rhs_line_offset()).
  std::vector<double, CacheLineAllocator<double>> query_storage_;
  std::span<double> query_solve_;
  std::vector<double> scratch_;
  bool query_valid_ = false;
  double query_prior_ = 0.0;      // mu(s*)
  double query_vv_ = 0.0;         // v^T D^-1 v
  double query_v_solved_ = 0.0;   // v.weights
  std::size_t query_row_written_from_ = SlidingCholesky::kNoneWritten;  // see SlidingCholesky::append()

  std::optional<SlidingCholesky> check_factor_;  // fresh factor for check_consistency()
  GpDiagnostics diagnostics_;
  std::size_t adds_since_check_ = 0;
};

}  // namespace ehagp
