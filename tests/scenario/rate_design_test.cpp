// The rules of the rate-aware design (include/ehagp/scenario/rate_design.hpp),
// checked against quantities computed here from the printed plant parameters
// and against a Monte Carlo run of the observer on white noise.

#include "ehagp/scenario/rate_design.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "ehagp/estimate/differentiator.hpp"

namespace ehagp {
namespace {

// omega_h^2 ~ 4 beta_e Ap^2 / (Vt M), the hydraulic stiffness term of a1 (the others are 1e-4 of it).
double hydraulic_frequency(const EhaParams& p) {
  return std::sqrt(4.0 * p.bulk_modulus_Pa * p.piston_area_m2 * p.piston_area_m2 / (p.total_volume_m3 * p.load_mass_kg));
}

TEST(RateDesign, IdealSensorPutsTheObserverAtASixthOfTheHydraulicMode) {
  const Scenario base = builtin_scenario("cobem2019-tuned");
  for (double rate : {100.0, 500.0, 1000.0}) {
    const RateDesign d = design_for_rate(base.controller, rate, SensorParams{});
    const double w_h = hydraulic_frequency(base.controller.nominal);
    EXPECT_NEAR(d.omega_h_rad_s, w_h, 1e-3 * w_h);
    EXPECT_NEAR(d.observer_bandwidth_rad_s, w_h / 6.0, 1e-3 * w_h);
    EXPECT_DOUBLE_EQ(d.sim_rate_hz, 5.0 * rate);
    EXPECT_NEAR(d.sliding_bandwidth_rad_s, 4.0 * d.omega_h_rad_s * d.observer_bandwidth_rad_s / rate, 1e-9);
    EXPECT_EQ(d.noise_tv_V_per_s, 0.0);
  }
}

TEST(RateDesign, NoisySensorLowersTheObserverUntilTheNoiseBudgetHolds) {
  const Scenario base = builtin_scenario("cobem2019-tuned");
  SensorParams sensor;
  sensor.quantization_m = 2e-6;
  sensor.noise_std_m = 1e-6;
  const RateDesign d = design_for_rate(base.controller, 1000.0, sensor);
  EXPECT_NEAR(d.sensor_std_m, std::sqrt(4e-12 / 12.0 + 1e-12), 1e-15);
  EXPECT_LT(d.observer_bandwidth_rad_s, d.omega_h_rad_s / 6.0);
  EXPECT_NEAR(d.noise_tv_V_per_s, kNoiseTvBudgetVPerS, 1e-6);
  // More noise, lower bandwidth; the rule never raises it above omega_h / 6.
  sensor.noise_std_m = 4e-6;
  EXPECT_LT(design_for_rate(base.controller, 1000.0, sensor).observer_bandwidth_rad_s, d.observer_bandwidth_rad_s);
}

// E|du| per second from the impulse response vs the same quantity measured on 2e5 ticks of white noise.
TEST(RateDesign, PredictedNoiseVariationMatchesAMonteCarloRun) {
  const double w = 60.0, tc = 1e-3, lambda = 25.0, b_hat = 380.0, sigma = 1e-6;
  DifferentiatorParams p;
  p.kind = DifferentiatorKind::kHighGain;
  p.high_gain_bandwidth_rad_s = w;
  const auto observer = make_differentiator(p);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, sigma);
  const double ws = 1.0 / tc;
  double u_before = 0.0, tv = 0.0;
  const int ticks = 200000, settle = 1000;
  for (int k = 0; k < ticks + settle; ++k) {
    observer->update(noise(rng), tc);
    const double u = -((2.0 * lambda + ws) * observer->estimate(2) +
                       (lambda * lambda + 2.0 * lambda * ws) * observer->estimate(1) +
                       lambda * lambda * ws * observer->estimate(0)) / b_hat;
    if (k > settle) tv += std::abs(u - u_before);
    u_before = u;
  }
  const double measured = tv / ((ticks - 1) * tc);
  EXPECT_NEAR(predicted_noise_tv_V_per_s(w, tc, lambda, b_hat, sigma), measured, 0.02 * measured);
  EXPECT_NEAR(predicted_noise_tv_V_per_s(w, tc, lambda, b_hat, 2.0 * sigma),
              2.0 * predicted_noise_tv_V_per_s(w, tc, lambda, b_hat, sigma), 1e-12);
}

TEST(RateDesign, RejectsANonPositiveRate) {
  const Scenario base = builtin_scenario("cobem2019-tuned");
  EXPECT_THROW(design_for_rate(base.controller, 0.0, SensorParams{}), std::invalid_argument);
  EXPECT_THROW(predicted_noise_tv_V_per_s(60.0, 1e-3, 25.0, 0.0, 1e-6), std::invalid_argument);
}

TEST(RateDesign, ScenarioCarriesTheDesign) {
  const Scenario s = builtin_scenario("cobem2019-1khz-noisy");
  const RateDesign d = design_for_rate(builtin_scenario("cobem2019-tuned").controller, 1000.0, s.sensor);
  EXPECT_EQ(s.simulation.control_rate_hz, 1000.0);
  EXPECT_EQ(s.controller.differentiator.kind, DifferentiatorKind::kHighGain);
  EXPECT_EQ(s.controller.differentiator.high_gain_bandwidth_rad_s, d.observer_bandwidth_rad_s);
  EXPECT_EQ(s.controller.smc.boundary_layer, BoundaryLayer::kBandwidth);
  EXPECT_EQ(s.controller.gp.prior_mean, GpPriorMean::kHeldInput);
  EXPECT_NO_THROW(s.validate());
}

}  // namespace
}  // namespace ehagp
