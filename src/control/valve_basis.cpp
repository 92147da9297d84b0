#include "ehagp/control/valve_basis.hpp"

#include "ehagp/common/sign.hpp"

namespace ehagp {

ValveBasis::ValveBasis(const EhaParams& nominal) {
  const LinearCoefficients a = linear_coefficients(nominal);
  c0_ = a.a0;
  c1_ = a.a1 - nominal.load_stiffness_N_m / nominal.load_mass_kg;
  c2_ = a.a2 - nominal.load_damping_Ns_m / nominal.load_mass_kg;
}

std::array<double, kValveBasisSize> ValveBasis::operator()(const ReferenceSample& ref, double r_hat,
                                                           const ModelFeedforward::Gains& gains) const noexcept {
  const double h_beta = c0_ * ref.position + c1_ * ref.velocity + c2_ * ref.acceleration;
  if (r_hat > 0.0) return {r_hat, -gains.right, 0.0, 0.0, h_beta, 0.0};
  if (r_hat < 0.0) return {0.0, 0.0, r_hat, -gains.left, 0.0, h_beta};
  return {};
}

std::array<double, kValveBasisSize * kValveBasisSize> valve_prior_covariance(const EhaParams& nominal, double gain_std,
                                                                             double spool_share) noexcept {
  // Order of h: right gain, right edge, left gain, left edge, right bulk modulus, left bulk modulus.
  const std::array<double, kValveBasisSize> sd{gain_std, gain_std, gain_std, gain_std, gain_std / 1.5, gain_std / 1.5};
  std::array<std::array<double, kValveBasisSize>, kValveBasisSize> corr{};
  for (std::size_t i = 0; i < kValveBasisSize; ++i) corr[i][i] = 1.0;
  auto set = [&corr](std::size_t i, std::size_t j, double c) {
    corr[i][j] = c;
    corr[j][i] = c;
  };
  const double s = spool_share;
  const double right = sign_of(nominal.deadzone_right_V);
  const double left = sign_of(nominal.deadzone_left_V);
  set(0, 2, (1.25 + s) / 2.25);
  set(1, 3, right * left * s);
  for (const std::size_t g : {0u, 2u}) {
    for (const std::size_t b : {4u, 5u}) set(g, b, -1.0 / 1.5);
    set(1, g, -right * s / 1.5);
    set(3, g, -left * s / 1.5);
  }
  set(4, 5, 0.95);
  std::array<double, kValveBasisSize * kValveBasisSize> cov{};
  std::size_t k = 0;  // row by row
  for (std::size_t i = 0; i < kValveBasisSize; ++i) {
    for (std::size_t j = 0; j < kValveBasisSize; ++j) cov[k++] = corr[i][j] * (sd[i] * sd[j]);  // symmetric to the bit
  }
  return cov;
}

}  // namespace ehagp
