#pragma once
// The output-error fit of an identification: simulate the plant that
// plant_from_identified() builds from (a1, a2, b_l, b_r, delta_l, delta_r)
// under the recorded u (held from row to row, RK4 at most 0.5 ms a step,
// from rest at a fitted initial position: the first y is off by its noise and
// quantization, an offset the integrating plant keeps) and minimize sum (y - x_sim)^2 over the estimation
// rows with Ceres Solver (Levenberg-Marquardt, central-difference Jacobian,
// bounds that keep the model physical). Confidence intervals are the
// Gauss-Newton ones at the optimum: cov = s^2 (J^T J)^-1, s^2 = SSR / (n - p).

#include <array>
#include <string>
#include <vector>

#include "ehagp/ident/experiment.hpp"
#include "ehagp/ident/identified_model.hpp"

namespace ehagp {

struct FitQuality {
  double nrmse = 0.0;        // ||y - y_sim|| / ||y - mean(y)|| on the rows it is computed on
  double vaf_percent = 0.0;  // 100 (1 - var(y - y_sim) / var(y))
};

struct OutputErrorFit {
  IdentifiedModel model;
  EhaParams plant;                     // plant_from_identified(model, known)
  std::array<double, 6> ci95{};        // half-widths for a1, a2, b_left, b_right, deadzone_left_V, deadzone_right_V
  double omega_h_hz = 0.0;             // sqrt(a1) / (2 pi)
  double omega_h_ci95_hz = 0.0;
  double residual_std_m = 0.0;         // s, on the estimation rows
  double x0_m = 0.0;                   // the fitted initial position
  FitQuality estimation;
  FitQuality validation;               // on rows [estimation_rows, rows); zeros when there are none
  std::size_t estimation_rows = 0;
  int iterations = 0;
  std::vector<double> y_sim;           // the fitted model's position over the whole log
};

// Names of the six fitted quantities, in the order of ci95.
inline constexpr std::array<const char*, 6> kFittedNames{"a1", "a2", "b_left", "b_right", "deadzone_left_V",
                                                         "deadzone_right_V"};

// The simulated position of the plant over the whole log (x at each row's time), from rest at x0. Allocates.
std::vector<double> simulate_experiment(const EhaParams& plant, const Experiment& e, double x0);

FitQuality fit_quality(const std::vector<double>& y, const std::vector<double>& y_sim, std::size_t begin,
                       std::size_t end);

// Fits from initial over rows [0, estimation_rows). Throws IdentificationError
// when the fit cannot run (no physical model near initial) or the Jacobian is
// singular (a quantity the log does not determine).
OutputErrorFit output_error_fit(const Experiment& e, std::size_t estimation_rows, const IdentifiedModel& initial,
                                const KnownParams& known);

}  // namespace ehagp
