#pragma once
// The rate-aware design (docs/rates.md): the controller of cobem2019-tuned at
// any control rate and for a given position sensor, with the differentiator and
// the boundary layer chosen by rules that follow from the nominal plant, the
// rate and the sensor, not from a search. The paper's Algorithm 1 is kept (same
// label, GP on s, kappa rule); what changes:
//   - x', x'' from a linear high-gain observer (a predictable gain and phase,
//     unlike Levant's differentiator whose effective gain depends on the error
//     per tick), bandwidth omega_o = omega_h / 6: half the measured stability
//     limit omega_h / 3.3 of the GP loop around the hydraulic mode;
//   - omega_o lowered, when the sensor is noisy, until the total variation that
//     the sensor noise adds to u stays within kNoiseTvBudgetVPerS;
//   - the GP's prior mean is the held input (gp.prior_mean = held-input), so the
//     GP learns only jerk - f_hat and d_hat = GP - b_hat u[k-1] (an incremental law);
//   - the boundary layer keeps the sliding pole kappa/phi at
//     omega_s = kSlidingGainFactor omega_h omega_o Tc ("bandwidth" rule): the
//     incremental law is stable up to about twice that (measured at 500 Hz and
//     1 kHz, docs/rates.md); the rule ignores 1/Tc (at 100 Hz omega_s is 10/Tc);
//   - a rig's amplifier: u is saturated at the base's controller.u_max_V, or at
//     kAssumedAmplifierLimitV = 10 V when the base sets none (envelope_check.hpp).

#include <string>

#include "ehagp/plant/eha_params.hpp"
#include "ehagp/scenario/scenario.hpp"
#include "ehagp/sim/sensor.hpp"

namespace ehagp {

// Observer bandwidth as a fraction of the hydraulic natural frequency omega_h.
inline constexpr double kObserverFractionOfHydraulicMode = 1.0 / 6.0;
// Total variation of u per second of run that sensor noise may add, V/s.
inline constexpr double kNoiseTvBudgetVPerS = 1.0;
// omega_s = kSlidingGainFactor omega_h omega_o Tc: about half the measured stability
// limit (9..10 omega_h omega_o Tc at 500 Hz and 1 kHz, docs/rates.md).
inline constexpr double kSlidingGainFactor = 4.0;
// Plant integration rate / control rate of the rate-aware scenarios.
inline constexpr double kSimRatePerControlRate = 5.0;

struct RateDesign {
  double control_rate_hz = 0.0;
  double sim_rate_hz = 0.0;
  double omega_h_rad_s = 0.0;              // sqrt(a1) of the nominal plant
  double sensor_std_m = 0.0;               // sqrt(q^2/12 + sigma^2)
  double observer_bandwidth_rad_s = 0.0;   // the chosen omega_o
  double noise_tv_V_per_s = 0.0;           // predicted noise-added total variation of u at omega_o
  double sliding_bandwidth_rad_s = 0.0;    // omega_s of the "bandwidth" boundary layer
};

// Predicted total variation per second that white position noise of std sensor_std_m
// adds to u (eq. 12) with an order-2 high-gain observer of bandwidth_rad_s at
// period_s, lambda of eq. (10), input gain b_hat, and the sampled boundary layer at
// its limit kappa/phi = 1/Tc: u_noise = -[(2 lambda + 1/Tc) dx'' + (lambda^2 + 2 lambda/Tc) dx'
// + (lambda^2/Tc) dx] / b_hat, its tick increments Gaussian, so E|du| = sqrt(2/pi) std(du)
// with std(du) from the observer's impulse response (exact for the discrete observer).
// Throws std::invalid_argument for a non-positive bandwidth, period or lambda, or b_hat = 0.
// Allocates one observer.
double predicted_noise_tv_V_per_s(double bandwidth_rad_s, double period_s, double lambda, double b_hat,
                                  double sensor_std_m);

// The rules above for `controller` (its nominal plant gives omega_h; its lambda and
// b_hat the noise gain) at control_rate_hz, reading `sensor`. Throws std::invalid_argument
// for a non-positive rate.
RateDesign design_for_rate(const ControllerParams& controller, double control_rate_hz, const SensorParams& sensor);

// `base` with the rate, the sensor, the differentiator, the held-input prior and the
// boundary layer of design_for_rate, and the amplifier limit, named `name`. Everything else is kept.
Scenario rate_aware_scenario(const Scenario& base, const std::string& name, double control_rate_hz,
                             const SensorParams& sensor);

// The envelope design (docs/envelope.md, issue 22): a two-degree-of-freedom SMC+GP on a
// +-kEnvelopeAmplifierV amplifier. The model-inverse feed-forward of the reference from
// [nominal] (f_hat = -a^T x_d, the dead-zone inverse) carries the motion; the SMC of eq. (12)
// is the feedback with gains scaled to the hydraulic mode, measured on the envelope grid at 1 kHz,
// 500 Hz and 100 Hz (r = control rate / kEnvelopeReferenceRateHz, between kEnvelopeObserverRateFloor and 1):
//   lambda = omega_h / 3, omega_o = r omega_h / 4, omega_s = omega_h / 5, the label's observer 3 omega_h / 8;
// the observer differentiates the tracking error y - x_d (controller.differentiate), so its lag acts
// on the error alone; the valve basis (gp.basis = valve, valve_basis.hpp) learns the valve's gain,
// edge and bulk-modulus errors from the feedback-error label, what the loop adds beyond the model,
// and the GP (on s, zero prior) what the basis misses;
// kappa = eta + beta sigma with beta calibrated online (gain_rule = conformal, calibrated_gain.hpp).
inline constexpr double kEnvelopeAmplifierV = 10.0;
inline constexpr double kEnvelopeReferenceRateHz = 1000.0;
// Below 500 Hz the observer keeps omega_h / 8 (at 100 Hz, omega_o Tc = 0.49): measured at 100 Hz on the nominal
// plant, r = 0.1 (9.8 rad/s) left 3 of the 14 grid points within 1.5x of the tuned baselines, 20-30 rad/s 12,
// 40-49 rad/s all 14 (docs/envelope.md, session 9).
inline constexpr double kEnvelopeObserverRateFloor = 0.5;
inline constexpr double kEnvelopeLambdaPerOmegaH = 1.0 / 3.0;
inline constexpr double kEnvelopeObserverPerOmegaH = 0.25;
inline constexpr double kEnvelopeSlidingPerOmegaH = 0.2;
// The feedback-error label's own observer (controller.label_observer_bandwidth_rad_s): fast enough that the label's
// e' and e'' keep their phase up to the envelope's 10 Hz (147 rad/s: e'' lags 3 atan(63 / 147) = 70 degrees there,
// against 156 degrees for the feedback's observer at 500 Hz), not so fast that its noise swamps the learners
// (measured on the grid: 120-150 rad/s best; 250 rad/s loses 12 of the 14 nominal points).
inline constexpr double kEnvelopeLabelObserverPerOmegaH = 3.0 / 8.0;
// Every feed-forward of the design (and of the servo baselines tune writes for it) takes the reference half a
// tick ahead, the middle of the zero-order hold that applies it (controller.feedforward_lead_ticks).
inline constexpr double kEnvelopeFeedforwardLeadTicks = 0.5;
// The smallest boundary layer phi, m/s^2: below kappa / omega_s for every kappa the conformal rule gives.
inline constexpr double kEnvelopeMinimumLayer = 0.01;
// The basis regression (docs/envelope.md): sigma_n, m/s^3 (its gain per pair h'Ph / (h'Ph + sigma_n^2)); the
// prior std of the relative gain errors (0.3: a valve 30 % off is one sigma, the +-20 % of the Monte Carlo set
// well inside); a slow random walk per sqrt(s), which lets beta follow a plant that drifts. sigma_n = 500 since
// the scheduled gains (session 10: the quieter label lets the basis learn faster; at 1 kHz 10 of 14 mismatched
// points >= 3x against 9 with 1000, 300 gives 10 too with the Monte Carlo's 10 Hz p95 at 18 % of A, 500 at 14 %).
inline constexpr double kEnvelopeBasisNoiseStd = 500.0;
inline constexpr double kEnvelopeBasisPriorStd = 0.3;
inline constexpr double kEnvelopeBasisDrift = 0.01;
// The dead-zone inverse's hold margin as a share of the [nominal] dead zone's width (docs/envelope.md design item 9):
// the relay it stops jumps by that width, so a valve without a dead zone needs none. On the paper's 2 V dead zone
// 0.1 V, above the feedback's noise in u at a hold at every rate (0.05 V leaves the narrower valve's holds relaying
// at 100 Hz).
inline constexpr double kEnvelopeHoldMarginShare = 0.05;
// The gains scheduled on the error (controller.gain_floor, error_gain_schedule.hpp): down to 0.3 x lambda and omega_s
// where the error stays within the sensor's noise std (full_gain_error_m = sqrt(q^2/12 + sigma^2)), the full gains
// past it. Measured at 1 kHz (docs/envelope.md, session 10): the nominal plant's error 0.38-0.41 -> 0.14-0.20 um
// (the noise through the loop), the mismatched plant's fast cosines within 1.15x; floors 0.25-0.5 and e_full
// 0.3-3 um tried.
inline constexpr double kEnvelopeGainFloor = 0.3;

// The std of the sensor's noise, sqrt(q^2/12 + sigma^2), m: quantization and white noise.
double sensor_noise_std_m(const SensorParams& sensor) noexcept;

// rate_aware_scenario(base, ...) with the envelope design above, named `name`.
Scenario envelope_scenario(const Scenario& base, const std::string& name, double control_rate_hz,
                           const SensorParams& sensor);

}  // namespace ehagp
