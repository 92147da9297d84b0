#pragma once
// Algorithm 1 line 16: how the ticks of a run become the GP's training pairs.
// The one statement of the rule, used by the controller as it runs
// (controller.cpp) and by fit-gp's log reader (io/log_table.cpp).
//
// At tick k the controller observes the disturbance of the period that began at
// tick k-1, d_k = x'''_k - f_hat_(k-1) - b_hat u_(k-1) (eq. 11), and trains on the
// pair (features of tick k-1, d_k - mu), mu the prior mean at tick k-1: 0, or
// -b_hat u_(k-1) with gp.prior_mean = held-input. Plain values, no allocation.

#include <cstddef>

namespace ehagp {

// The label of tick k pairs with the features of tick k - kLabelLag.
inline constexpr std::size_t kLabelLag = 1;

// d_k of eq. (11) from the observed jerk and the previous tick's f_hat, b_hat u.
inline double observed_disturbance(double jerk, double f_hat_prev, double b_hat, double u_prev) noexcept {
  return jerk - f_hat_prev - b_hat * u_prev;
}

// The GP's target for a label: label - mu, mu = -held_input_gain u_prev, where
// held_input_gain is b_hat with the held-input prior mean and 0 with the zero prior.
inline double gp_target(double label, double u_prev, double held_input_gain) noexcept {
  return label + held_input_gain * u_prev;
}

}  // namespace ehagp
