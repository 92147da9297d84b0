#pragma once
// Disturbance compensators of the control law (eq. 12) behind one small
// interface: none (plain SMC), the online GP (the paper), and the oracle
// (the simulator's true d: the best any compensator could do); and the explicit
// basis of GPML 2.7 with the GP on what it misses (gp.basis).

#include <array>
#include <cstdint>
#include <memory>
#include <span>

#include "ehagp/gp/basis_regression.hpp"
#include "ehagp/gp/online_gp.hpp"

namespace ehagp {

struct DisturbanceEstimate {
  double mean = 0.0;  // d_hat, m/s^3
  double std = 0.0;   // sigma_d, m/s^3
};

class Compensator {
 public:
  virtual ~Compensator() = default;
  // Trains on a completed pair (features of an earlier tick, observed d of that tick).
  // Returns true when the pair needed a numerical repair or was rejected.
  virtual bool learn(std::span<const double> features, double label) noexcept = 0;
  // Estimate at this tick's features; oracle_d is the simulator's true d (NaN on a rig).
  virtual DisturbanceEstimate estimate(std::span<const double> features, double oracle_d) noexcept = 0;
  // This tick's basis functions h, set before estimate() (a compensator without a basis ignores them).
  virtual void set_basis(std::span<const double> /*h*/) noexcept {}
  // Forgets what was learned.
  virtual void reset() noexcept {}
};

class NoCompensator final : public Compensator {
 public:
  bool learn(std::span<const double>, double) noexcept override { return false; }
  DisturbanceEstimate estimate(std::span<const double>, double) noexcept override { return {}; }
};

// Paper, Algorithm 1 lines 9-10 and 16: GP mean and latent std at the current input.
class GpCompensator final : public Compensator {
 public:
  GpCompensator(std::size_t input_dim, std::size_t window, const GpHyperparameters& hyper,
                std::unique_ptr<WindowPolicy> policy)
      : gp_(input_dim, window, hyper, std::move(policy)) {}
  bool learn(std::span<const double> features, double label) noexcept override;
  DisturbanceEstimate estimate(std::span<const double> features, double oracle_d) noexcept override;
  void reset() noexcept override { gp_.clear(); }
  const OnlineGp& gp() const noexcept { return gp_; }
  OnlineGp& gp() noexcept { return gp_; }

 private:
  OnlineGp gp_;
};

// The simulator's true d (the best any compensator could do), optionally with a GP on what it leaves.
class OracleCompensator final : public Compensator {
 public:
  // residual: null for the truth alone; else a window GP that learns label - oracle_d of the label's
  // tick and is added to it (controller.oracle_learns).
  explicit OracleCompensator(std::unique_ptr<GpCompensator> residual = nullptr) : residual_(std::move(residual)) {}
  bool learn(std::span<const double> features, double label) noexcept override;
  DisturbanceEstimate estimate(std::span<const double> features, double oracle_d) noexcept override;
  void reset() noexcept override;

 private:
  std::unique_ptr<GpCompensator> residual_;
  double last_oracle_d_ = 0.0;  // the truth of the last estimate(): the tick whose label comes next
};

// GPML section 2.7, g = f + h^T beta: the mean h^T beta_bar with beta's posterior from the recursion
// of basis_regression.hpp, plus (when given) a window GP f that learns label - h^T beta_bar, what the
// basis misses; sigma^2 = h^T P h + the GP's latent variance (eq. 2.41's two parts, the GP's
// correlation with beta neglected). A label is paired with the h set before the previous estimate(),
// the tick whose label it is (gp.label_lead_ticks = 0, gp.subsample = 1).
class BasisCompensator final : public Compensator {
 public:
  BasisCompensator(const BasisRegression& regression, std::unique_ptr<GpCompensator> residual);
  bool learn(std::span<const double> features, double label) noexcept override;
  DisturbanceEstimate estimate(std::span<const double> features, double oracle_d) noexcept override;
  void set_basis(std::span<const double> h) noexcept override;
  void reset() noexcept override;
  GpCompensator* residual() noexcept { return residual_.get(); }
  const BasisRegression& regression() const noexcept { return regression_; }

 private:
  BasisRegression regression_;
  std::unique_ptr<GpCompensator> residual_;  // may be null: the basis alone
  std::array<double, kMaxBasis> h_{};
};

}  // namespace ehagp
