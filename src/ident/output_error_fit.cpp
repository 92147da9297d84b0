#include "ehagp/ident/output_error_fit.hpp"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "ehagp/integrate/rk4.hpp"
#include "ehagp/plant/eha_plant.hpp"

namespace ehagp {
namespace {

constexpr int kParams = 7;     // the six of kFittedNames and the initial position
constexpr double kX0Unit_m = 1e-6;  // the initial position's parameter is in um from the first y
constexpr double kMaxStep_s = 0.5e-3;

// Fitted parameters relative to the initial estimate (gains and coefficients) or in volts (edges),
// so every Ceres parameter is of order one.
IdentifiedModel model_of(const double* p, const IdentifiedModel& scale) {
  return IdentifiedModel{p[0] * scale.a1, p[1] * scale.a2, p[2] * scale.b_left, p[3] * scale.b_right, p[4], p[5]};
}

// Simulates rows [0, rows) into x_out; false when the model or the run is not finite.
bool simulate_rows(const EhaParams& params, const Experiment& e, double x0, std::size_t rows, double* x_out) {
  const EhaPlant plant(params);
  const double dt = e.sample_interval();
  const int sub = std::max(1, static_cast<int>(std::ceil(dt / kMaxStep_s - 1e-9)));
  const double h = dt / sub;
  State x(x0, 0.0, 0.0);
  for (std::size_t k = 0; k < rows; ++k) {
    x_out[k] = x[0];
    const double u = e.u[k];
    const auto f = [&plant, u](double, const State& s) { return plant.derivatives(s, u); };
    for (int i = 0; i < sub; ++i) x = rk4_step(f, 0.0, x, h);
    if (!x.allFinite() || std::abs(x[0]) > 1e3) return false;
  }
  return true;
}

class PositionError {
 public:
  PositionError(const Experiment& e, std::size_t rows, const IdentifiedModel& scale, const KnownParams& known)
      : e_(e), rows_(rows), scale_(scale), known_(known) {}

  bool operator()(double const* const* p, double* residuals) const {
    const IdentifiedModel m = model_of(p[0], scale_);
    if (!(m.deadzone_left_V < m.deadzone_right_V)) return false;
    EhaParams plant;
    try {
      plant = plant_from_identified(m, known_);
    } catch (const std::invalid_argument&) {
      return false;
    }
    if (!simulate_rows(plant, e_, e_.y[0] + kX0Unit_m * p[0][6], rows_, residuals)) return false;
    for (std::size_t k = 0; k < rows_; ++k) residuals[k] = e_.y[k] - residuals[k];
    return true;
  }

 private:
  const Experiment& e_;
  std::size_t rows_;
  IdentifiedModel scale_;
  KnownParams known_;
};

}  // namespace

std::vector<double> simulate_experiment(const EhaParams& plant, const Experiment& e, double x0) {
  std::vector<double> x(e.rows(), std::numeric_limits<double>::quiet_NaN());
  simulate_rows(plant, e, x0, e.rows(), x.data());
  return x;
}

FitQuality fit_quality(const std::vector<double>& y, const std::vector<double>& y_sim, std::size_t begin,
                       std::size_t end) {
  FitQuality q;
  if (end <= begin + 1) return q;
  const auto n = static_cast<double>(end - begin);
  double mean_y = 0.0, mean_e = 0.0;
  for (std::size_t k = begin; k < end; ++k) {
    mean_y += y[k];
    mean_e += y[k] - y_sim[k];
  }
  mean_y /= n;
  mean_e /= n;
  double ss_e = 0.0, ss_y = 0.0, var_e = 0.0;
  for (std::size_t k = begin; k < end; ++k) {
    const double err = y[k] - y_sim[k];
    ss_e += err * err;
    ss_y += (y[k] - mean_y) * (y[k] - mean_y);
    var_e += (err - mean_e) * (err - mean_e);
  }
  q.nrmse = ss_y > 0.0 ? std::sqrt(ss_e / ss_y) : std::numeric_limits<double>::infinity();
  q.vaf_percent = ss_y > 0.0 ? 100.0 * (1.0 - var_e / ss_y) : 0.0;
  return q;
}

OutputErrorFit output_error_fit(const Experiment& e, std::size_t estimation_rows, const IdentifiedModel& initial,
                                const KnownParams& known) {
  if (estimation_rows < std::size_t{2} * kParams || estimation_rows > e.rows()) {
    throw IdentificationError("the estimation part of the log has too few rows for the output-error fit");
  }
  std::array<double, kParams> p{1.0, 1.0, 1.0, 1.0, initial.deadzone_left_V, initial.deadzone_right_V, 0.0};
  {
    std::vector<double> r(estimation_rows);
    const double* blocks[] = {p.data()};
    if (!PositionError(e, estimation_rows, initial, known)(blocks, r.data())) {
      throw IdentificationError("the linear estimate does not simulate (no physical plant or a diverging run): "
                                "the log does not identify the plant");
    }
  }
  auto* cost = new ceres::DynamicNumericDiffCostFunction<PositionError, ceres::CENTRAL>(
      new PositionError(e, estimation_rows, initial, known));
  cost->AddParameterBlock(kParams);
  cost->SetNumResiduals(static_cast<int>(estimation_rows));
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, p.data());
  for (int i = 0; i < 4; ++i) {
    problem.SetParameterLowerBound(p.data(), i, 0.2);  // within a factor of 5 of the linear estimate
    problem.SetParameterUpperBound(p.data(), i, 5.0);
  }
  for (int i = 4; i < 6; ++i) {  // the edges; the initial position (i = 6) is free
    problem.SetParameterLowerBound(p.data(), i, p[static_cast<std::size_t>(i)] - 1.0);  // within 1 V
    problem.SetParameterUpperBound(p.data(), i, p[static_cast<std::size_t>(i)] + 1.0);
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 100;
  options.function_tolerance = 1e-12;
  options.parameter_tolerance = 1e-12;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (!summary.IsSolutionUsable()) {
    throw IdentificationError("the output-error fit failed: " + summary.message);
  }

  // Confidence intervals from the Jacobian at the optimum.
  double ssr2 = 0.0;  // Ceres' cost is SSR / 2
  ceres::CRSMatrix jac;
  problem.Evaluate(ceres::Problem::EvaluateOptions(), &ssr2, nullptr, nullptr, &jac);
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(jac.num_rows, jac.num_cols);
  for (int r = 0; r < jac.num_rows; ++r) {
    for (int idx = jac.rows[static_cast<std::size_t>(r)]; idx < jac.rows[static_cast<std::size_t>(r) + 1]; ++idx) {
      j(r, jac.cols[static_cast<std::size_t>(idx)]) = jac.values[static_cast<std::size_t>(idx)];
    }
  }
  const Eigen::MatrixXd jtj = j.transpose() * j;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(jtj);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive() || ldlt.rcond() < 1e-14) {
    throw IdentificationError("the log does not determine every parameter (singular Jacobian of the output-error "
                              "fit): excite both sides of the dead zone and the hydraulic mode");
  }
  const Eigen::MatrixXd cov_p = ldlt.solve(Eigen::MatrixXd::Identity(kParams, kParams));
  const double s2 = 2.0 * ssr2 / static_cast<double>(estimation_rows - kParams);

  OutputErrorFit fit;
  fit.model = model_of(p.data(), initial);
  fit.plant = plant_from_identified(fit.model, known);
  const std::array<double, 6> scale{initial.a1, initial.a2, initial.b_left, initial.b_right, 1.0, 1.0};
  for (int i = 0; i < 6; ++i) {
    fit.ci95[static_cast<std::size_t>(i)] = 1.959964 * scale[static_cast<std::size_t>(i)] * std::sqrt(s2 * cov_p(i, i));
  }
  fit.omega_h_hz = std::sqrt(fit.model.a1) / (2.0 * std::numbers::pi);
  fit.omega_h_ci95_hz = 0.5 * fit.omega_h_hz * fit.ci95[0] / fit.model.a1;  // d sqrt(a1) = d a1 / (2 sqrt(a1))
  fit.residual_std_m = std::sqrt(s2);
  fit.estimation_rows = estimation_rows;
  fit.iterations = static_cast<int>(summary.iterations.size());
  fit.x0_m = e.y[0] + kX0Unit_m * p[6];
  fit.y_sim = simulate_experiment(fit.plant, e, fit.x0_m);
  fit.estimation = fit_quality(e.y, fit.y_sim, 0, estimation_rows);
  fit.validation = fit_quality(e.y, fit.y_sim, estimation_rows, e.rows());
  return fit;
}

}  // namespace ehagp
