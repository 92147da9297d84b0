#pragma once
// The sliding law's gains scheduled on the tracking error (controller.gain_floor < 1, docs/envelope.md,
// session 10): lambda of eq. (10) and omega_s of the boundary layer become g_k lambda and g_k omega_s, with
//
//   z_k = z_(k-1) + min(1, Tc / tau_a) (e_k - z_(k-1))                  the error low-passed (attack tau_a)
//   p_k = max(|z_k|, p_(k-1) (1 - min(1, Tc / tau_r)))                  its peak, released over tau_r
//   g_k = g_min + (1 - g_min) min(1, p_k / e_full)                      in [g_min, 1]
//
// e_k the estimated tracking error. Where the model (the feed-forward plus what the learners give) tracks
// within the sensor's noise, the loop's gain on that noise is what sets the error: a third of the gains
// carries a third of the noise bandwidth (the feedback polynomial (p + g omega_s)(p + g lambda)^2). Where the
// error grows past e_full (a reversal through a dead-zone edge not yet learned, a reference faster than the
// learned model) the full gains return within tau_a and hold for about tau_r. The low-pass of the signed
// error averages the sensor's noise out of the detector; its peak's slow release keeps the gain from
// following each period of a fast error. Plain values; allocation-free, noexcept. g_min = 1: fixed gains.

namespace ehagp {

class ErrorGainSchedule {
 public:
  // floor = g_min in (0, 1]; full_gain_error = e_full > 0 (m); attack = tau_a > 0, release = tau_r > 0 (s).
  ErrorGainSchedule(double floor, double full_gain_error, double attack, double release) noexcept
      : floor_(floor), full_gain_error_(full_gain_error), attack_(attack), release_(release) {}

  // One tick of the error estimate e (m) after dt (s); returns g_k. Fixed gains (floor 1) return 1 untouched.
  double update(double error, double dt) noexcept;
  double scale() const noexcept { return scale_; }
  void reset() noexcept { low_passed_ = peak_ = 0.0; scale_ = 1.0; }

 private:
  double floor_;
  double full_gain_error_;
  double attack_;
  double release_;
  double low_passed_ = 0.0;
  double peak_ = 0.0;
  double scale_ = 1.0;
};

}  // namespace ehagp
