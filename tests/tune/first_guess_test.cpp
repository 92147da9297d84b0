// The first guess of ehagp tune (first_guess.hpp) against the rules of docs/rates.md
// computed here from the printed formulas: omega_h^2 = 4 beta_e Ap^2 / (Vt M) + ... (a1, eq. 2b).

#include "ehagp/tune/first_guess.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "ehagp/scenario/rate_design.hpp"
#include "tune/tune_test_support.hpp"

namespace ehagp {
namespace {

TEST(TuneFirstGuess, IdentifiedPlantGainAndRateRules) {
  const IdentifiedPlant id = test::synthetic_identified();
  TuneTarget target;
  target.control_rate_hz = 500.0;
  const Scenario s = first_guess(builtin_scenario("cobem2019"), id, target);
  EXPECT_DOUBLE_EQ(s.controller.smc.b_hat, 0.5 * (id.b_left + id.b_right));
  EXPECT_EQ(s.plant.bulk_modulus_Pa, id.plant.bulk_modulus_Pa);
  EXPECT_EQ(s.controller.nominal.load_mass_kg, id.plant.load_mass_kg);
  EXPECT_DOUBLE_EQ(s.simulation.control_rate_hz, 500.0);
  EXPECT_DOUBLE_EQ(s.simulation.sim_rate_hz, 2500.0);
  // a1 of eq. (2b) from the printed parameters: 4 beta_e Ap^2 / (Vt M) + (K + ...) / M; the
  // leakage and damping terms are < 1 % here, so omega_h ~ sqrt(4 beta_e Ap^2 / (Vt M)).
  const EhaParams& p = id.plant;
  const double omega_h = std::sqrt(4.0 * p.bulk_modulus_Pa * p.piston_area_m2 * p.piston_area_m2 /
                                   (p.total_volume_m3 * p.load_mass_kg));
  EXPECT_NEAR(s.controller.differentiator.high_gain_bandwidth_rad_s, omega_h / 6.0, 0.01 * omega_h / 6.0);
  EXPECT_EQ(s.controller.differentiator.kind, DifferentiatorKind::kHighGain);
  EXPECT_EQ(s.controller.gp.prior_mean, GpPriorMean::kHeldInput);
  EXPECT_EQ(s.controller.smc.boundary_layer, BoundaryLayer::kBandwidth);
  const double w_o = s.controller.differentiator.high_gain_bandwidth_rad_s;
  EXPECT_NEAR(s.controller.smc.sliding_bandwidth_rad_s, 4.0 * std::sqrt(id.a1) * w_o / 500.0, 1e-9);
}

// For the envelope family: the envelope design, its valve prior with the edges independent of the gains
// (the identified plant's errors are the fit's; tune's mismatch set draws them independently).
TEST(TuneFirstGuess, TheEnvelopeFamilysValvePriorKeepsTheEdgesIndependent) {
  const IdentifiedPlant id = test::synthetic_identified();
  TuneTarget target;
  target.control_rate_hz = 1000.0;
  target.references = ReferenceFamily::kEnvelope;
  const Scenario s = first_guess(builtin_scenario("cobem2019"), id, target);
  EXPECT_EQ(s.controller.gp.basis, GpBasis::kValve);
  EXPECT_EQ(s.controller.gp.basis_spool_share, 0.0);
  EXPECT_GT(builtin_scenario("cobem2019-1khz-envelope").controller.gp.basis_spool_share, 0.0);
}

TEST(TuneFirstGuess, RejectsBadRates) {
  const IdentifiedPlant id = test::synthetic_identified();
  TuneTarget target;
  target.control_rate_hz = 0.0;
  EXPECT_THROW(first_guess(builtin_scenario("cobem2019"), id, target), std::invalid_argument);
  target.control_rate_hz = 1000.0;
  target.sim_rate_hz = 3000.0;  // 3x
  try {
    first_guess(builtin_scenario("cobem2019"), id, target);
    FAIL() << "3x accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at least 5x"), std::string::npos) << e.what();
  }
  target.sim_rate_hz = 5500.0;  // 5.5x: not an integer multiple
  EXPECT_THROW(first_guess(builtin_scenario("cobem2019"), id, target), std::invalid_argument);
  target.sim_rate_hz = 10000.0;
  EXPECT_DOUBLE_EQ(first_guess(builtin_scenario("cobem2019"), id, target).simulation.sim_rate_hz, 10000.0);
}

}  // namespace
}  // namespace ehagp
