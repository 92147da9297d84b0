// A synthetic experiment of a known plant (not the paper's: beta_e, M, Ps, the
// valve gains and the dead zone changed by up to 30%), recorded through a
// 2 um / 1 um sensor inside the weak position hold, is identified back: input
// gains within 2%, hydraulic natural frequency within 1%, dead-zone edges
// within 0.05 V (issue 13). The truth comes from derived_quantities() of the
// simulated plant, never from the identification code.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "ehagp/ident/excitation.hpp"
#include "ehagp/ident/experiment.hpp"
#include "ehagp/ident/linear_estimate.hpp"
#include "ehagp/ident/output_error_fit.hpp"
#include "ehagp/ident/quality_gate.hpp"
#include "ehagp/plant/eha_plant.hpp"
#include "support/vector_source.hpp"

namespace ehagp {
namespace {

using test::VectorSource;

Experiment record(const EhaParams& truth, double u_offset = 0.0) {
  ExcitationParams ex;
  ex.duration_s = 30.0;
  ex.rate_hz = 1000.0;
  std::vector<VoltageSample> u = excitation(ex);
  for (auto& s : u) s.u += u_offset;
  VectorSource src(u);
  SimulationParams sim;
  sim.sim_rate_hz = 1000.0;
  OpenLoopOptions opt;
  opt.sensor.quantization_m = 2e-6;
  opt.sensor.noise_std_m = 1e-6;
  opt.sensor.seed = 11;
  opt.hold_gain_V_m = 60.0;
  Experiment e;
  replay_open_loop(EhaPlant(truth), sim, src, [&](const OpenLoopRow& r) {
    e.t.push_back(r.t);
    e.u.push_back(r.u);
    e.y.push_back(r.y);
  }, nullptr, opt);
  return e;
}

TEST(Identification, RecoversAChangedPlant) {
  EhaParams truth;
  truth.bulk_modulus_Pa *= 1.25;
  truth.load_mass_kg *= 0.8;
  truth.supply_pressure_Pa *= 1.2;
  truth.valve_gain_left_m_V *= 0.75;
  truth.valve_gain_right_m_V *= 1.15;
  truth.deadzone_left_V = -0.85;
  truth.deadzone_right_V = 1.1;
  const Experiment e = record(truth);
  check_identifiable(e, "synthetic");
  const auto est = static_cast<std::size_t>(0.7 * static_cast<double>(e.rows()));
  const IdentifiedModel initial = linear_estimate(e, est);
  KnownParams known;
  known.load_mass_kg = truth.load_mass_kg;
  known.supply_pressure_Pa = truth.supply_pressure_Pa;
  const OutputErrorFit fit = output_error_fit(e, est, initial, known);

  const DerivedQuantities q = derived_quantities(truth);
  EXPECT_NEAR(fit.model.b_left, q.b_at_rest_left, 0.02 * q.b_at_rest_left);
  EXPECT_NEAR(fit.model.b_right, q.b_at_rest_right, 0.02 * q.b_at_rest_right);
  EXPECT_NEAR(fit.omega_h_hz, q.omega_h_hz, 0.01 * q.omega_h_hz);
  EXPECT_NEAR(fit.model.deadzone_left_V, truth.deadzone_left_V, 0.05);
  EXPECT_NEAR(fit.model.deadzone_right_V, truth.deadzone_right_V, 0.05);
  EXPECT_LT(fit.validation.nrmse, 0.05);
  for (const double ci : fit.ci95) EXPECT_TRUE(std::isfinite(ci) && ci > 0.0);

  // Issue 24, item 7: a good identification passes the quality gate.
  const QualityFigures gate = quality_figures(e, fit);
  const std::vector<std::string> failures = quality_failures(gate);
  EXPECT_TRUE(failures.empty()) << failures.front();
  EXPECT_NEAR(gate[3], 1000.0 / q.omega_h_hz, 0.01 * 1000.0 / q.omega_h_hz);  // rate / omega_h

  // The same fit against a y that does not belong to this u: the gate fails on VAF and correlation.
  Experiment other = e;
  for (std::size_t k = 0; k < other.rows(); ++k) other.y[k] = e.y[other.rows() - 1 - k];
  OutputErrorFit stale = fit;
  stale.validation = fit_quality(other.y, fit.y_sim, fit.estimation_rows, other.rows());
  const std::vector<std::string> bad = quality_failures(quality_figures(other, stale));
  ASSERT_GE(bad.size(), 2U);
  EXPECT_EQ(bad.front().rfind("gate_vaf_percent = ", 0), 0U) << bad.front();
  EXPECT_EQ(bad.back().rfind("gate_u_velocity_correlation = ", 0), 0U) << bad.back();
}

// Issue 24, item 7: each check fails alone at its documented threshold (docs/identify.md).
TEST(QualityGate, EachCheckAtItsThreshold) {
  const QualityFigures pass{99.0, 0.01, 0.001, 30.0, 0.2, 0.6};
  EXPECT_TRUE(quality_failures(pass).empty());
  const QualityFigures fail{89.9, 0.26, 0.051, 3.9, 0.0099, 0.099};
  const char* keys[] = {"gate_vaf_percent", "gate_ci95_relative", "gate_edge_ci95_V", "gate_rate_per_omega_h",
                        "gate_excitation_share", "gate_u_velocity_correlation"};
  for (std::size_t i = 0; i < kQualityCheckCount; ++i) {
    QualityFigures f = pass;
    f[i] = fail[i];
    const std::vector<std::string> failures = quality_failures(f);
    ASSERT_EQ(failures.size(), 1U) << keys[i];
    EXPECT_EQ(failures[0].rfind(std::string(keys[i]) + " = ", 0), 0U) << failures[0];
    f[i] = std::nan("");  // a figure that could not be computed fails, never passes silently
    EXPECT_EQ(quality_failures(f).size(), 1U) << keys[i];
  }
}

// Issue 24, item 6: the dead-zone grid stays bounded for any range of u (no unbounded loop or allocation).
TEST(Identification, LinearEstimateWorkIsBoundedForAnyVoltageRange) {
  EhaParams truth;
  Experiment e = record(truth);
  const auto est = static_cast<std::size_t>(0.7 * static_cast<double>(e.rows()));
  for (double& u : e.u) u *= 1e300;
  try {
    linear_estimate(e, est);
  } catch (const IdentificationError&) {
    // no physical model on that grid: a clean rejection
  }
  SUCCEED();
}

TEST(Identification, RejectsALogWithoutExcitation) {
  Experiment e;
  for (int k = 0; k < 20000; ++k) {
    e.t.push_back(1e-3 * k);
    e.u.push_back(0.3);  // inside the dead zone: the rod never moves
    e.y.push_back(0.0);
  }
  EXPECT_THROW(check_identifiable(e, "flat"), IdentificationError);
}

}  // namespace
}  // namespace ehagp
