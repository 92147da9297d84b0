#pragma once
// Gains of the sliding-mode law, eqs. (10) and (12), paper section 5 defaults.

#include "ehagp/control/controller_modes.hpp"

namespace ehagp {

struct SmcParams {
  double lambda = 25.0;      // lambda of eq. (10), 1/s
  double phi = 0.8;          // boundary-layer width of sat(s/phi), m/s^2 (units of s)
  double eta = 0.5;          // eta of Algorithm 1 line 12, m/s^3
  double b_hat = 1.0;        // b_hat of eq. (12), m/(s^3 V)
  double f_hat = 0.0;        // f_hat of eq. (12), m/s^3
  double kappa = 0.5;        // constant kappa of the plain SMC (no compensator), m/s^3
  // kFixed: phi as given (the paper). kSampled: phi_k = max(phi, kappa_k Tc), which
  // keeps the discrete boundary-layer gain kappa/phi <= 1/Tc (stable at the tick rate).
  // kBandwidth: phi_k = max(phi, kappa_k / sliding_bandwidth_rad_s), which keeps the
  // sliding pole kappa/phi at or below a chosen bandwidth at any rate (docs/rates.md).
  BoundaryLayer boundary_layer = BoundaryLayer::kFixed;
  double sliding_bandwidth_rad_s = 100.0;  // omega_s of kBandwidth, rad/s, > 0
  double u_max_V = 0.0;      // saturation |u| <= u_max_V; 0 = off (the paper)

  void validate() const;
};

}  // namespace ehagp
