#include "ehagp/ident/linear_estimate.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

namespace ehagp {
namespace {

// F(s) = lambda^4 / (s + lambda)^4 in scaled states xi_i = w^(i) / lambda^i, so
// xi' = lambda (A_n xi + e_4 v): entries of order lambda h in the exponential.
class StateVariableFilter {
 public:
  StateVariableFilter(double lambda, double h) : lambda_(lambda) {
    Eigen::Matrix<double, 5, 5> m = Eigen::Matrix<double, 5, 5>::Zero();
    for (int i = 0; i < 3; ++i) m(i, i + 1) = 1.0;
    m.block<1, 4>(3, 0) << -1.0, -4.0, -6.0, -4.0;  // (s + 1)^4 = s^4 + 4 s^3 + 6 s^2 + 4 s + 1
    m(3, 4) = 1.0;
    const Eigen::Matrix<double, 5, 5> e = (m * (lambda * h)).exp();
    ad_ = e.block<4, 4>(0, 0);
    bd_ = e.block<4, 1>(0, 4);
  }

  // F s^i v at every row for v held from each row to the next; out[i][k].
  std::array<std::vector<double>, 4> run(const std::vector<double>& v) const {
    std::array<std::vector<double>, 4> out;
    for (auto& o : out) o.resize(v.size());
    Eigen::Vector4d xi = Eigen::Vector4d::Constant(0.0);
    xi[0] = v.empty() ? 0.0 : v[0];  // start at rest on the first value
    for (std::size_t k = 0; k < v.size(); ++k) {
      double scale = 1.0;
      for (std::size_t i = 0; i < 4; ++i, scale *= lambda_) out[i][k] = scale * xi[static_cast<Eigen::Index>(i)];
      xi = ad_ * xi + bd_ * v[k];
    }
    return out;
  }

 private:
  double lambda_;
  Eigen::Matrix4d ad_;
  Eigen::Vector4d bd_;
};

}  // namespace

IdentifiedModel linear_estimate(const Experiment& e, std::size_t rows, const LinearEstimateOptions& options) {
  rows = std::min(rows, e.rows());
  const std::vector<double> y(e.y.begin(), e.y.begin() + static_cast<std::ptrdiff_t>(rows));
  const std::vector<double> u(e.u.begin(), e.u.begin() + static_cast<std::ptrdiff_t>(rows));
  const StateVariableFilter filter(2.0 * std::numbers::pi * options.filter_bandwidth_hz, e.sample_interval());
  const auto fy = filter.run(y);

  // Regression rows: skip the filter's start (10 time constants), then every stride-th.
  const double tau = 1.0 / (2.0 * std::numbers::pi * options.filter_bandwidth_hz);
  const auto skip = static_cast<std::size_t>(std::ceil(10.0 * tau / e.sample_interval()));
  if (rows <= skip + 100) throw IdentificationError("the estimation part of the log is too short for the filter");
  const std::size_t stride = std::max<std::size_t>(1, (rows - skip) / options.max_rows);
  std::vector<std::size_t> used;
  for (std::size_t k = skip; k < rows; k += stride) used.push_back(k);
  const auto m = static_cast<Eigen::Index>(used.size());
  const auto pick = [&](const std::vector<double>& v) {
    Eigen::VectorXd out(m);
    for (Eigen::Index j = 0; j < m; ++j) out[j] = v[used[static_cast<std::size_t>(j)]];
    return out;
  };
  const Eigen::VectorXd target = pick(fy[3]);
  const Eigen::VectorXd y2 = -pick(fy[2]);
  const Eigen::VectorXd y1 = -pick(fy[1]);

  // Candidate edges: the 0.05 V grid inside the range of u (coarser beyond max_edges points).
  const auto [ulo, uhi] = std::minmax_element(u.begin(), u.end());
  const double step =
      std::max(options.edge_step_V, (*uhi - *ulo) / static_cast<double>(std::max<std::size_t>(options.max_edges, 2) - 1));
  const double first = std::ceil(*ulo / step) * step;
  std::vector<double> edges;
  for (std::size_t i = 0; i < options.max_edges && first + static_cast<double>(i) * step <= *uhi; ++i) {
    edges.push_back(first + static_cast<double>(i) * step);
  }
  std::vector<Eigen::VectorXd> right(edges.size()), left(edges.size());
  std::vector<double> drive(rows);
  for (std::size_t i = 0; i < edges.size(); ++i) {
    for (std::size_t k = 0; k < rows; ++k) drive[k] = std::max(u[k] - edges[i], 0.0);
    right[i] = pick(filter.run(drive)[0]);
    for (std::size_t k = 0; k < rows; ++k) drive[k] = std::min(u[k] - edges[i], 0.0);
    left[i] = pick(filter.run(drive)[0]);
  }

  // Normal equations for [y2, y1, right_j, left_i]; every inner product once.
  const double tt = target.squaredNorm();
  Eigen::Matrix2d g_yy;
  g_yy << y2.dot(y2), y2.dot(y1), y1.dot(y2), y1.dot(y1);
  const Eigen::Vector2d g_yt(y2.dot(target), y1.dot(target));
  // Per edge: its inner products with y2, y1, itself and the target (once, not once per pair).
  struct EdgeDots {
    double y2, y1, self, target;
  };
  const auto dots = [&](const Eigen::VectorXd& v) { return EdgeDots{y2.dot(v), y1.dot(v), v.squaredNorm(), v.dot(target)}; };
  std::vector<EdgeDots> rd(edges.size()), ld(edges.size());
  for (std::size_t i = 0; i < edges.size(); ++i) {
    rd[i] = dots(right[i]);
    ld[i] = dots(left[i]);
  }
  double best_ssr = std::numeric_limits<double>::infinity();
  IdentifiedModel best;
  bool found = false;
  for (std::size_t j = 0; j < edges.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {  // delta_l = edges[i] < delta_r = edges[j]
      Eigen::Matrix4d g;
      Eigen::Vector4d b;
      g.block<2, 2>(0, 0) = g_yy;
      g(0, 2) = g(2, 0) = rd[j].y2;
      g(1, 2) = g(2, 1) = rd[j].y1;
      g(0, 3) = g(3, 0) = ld[i].y2;
      g(1, 3) = g(3, 1) = ld[i].y1;
      g(2, 2) = rd[j].self;
      g(3, 3) = ld[i].self;
      g(2, 3) = g(3, 2) = right[j].dot(left[i]);
      b << g_yt, rd[j].target, ld[i].target;
      const Eigen::LDLT<Eigen::Matrix4d> ldlt(g);
      if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) continue;
      const Eigen::Vector4d theta = ldlt.solve(b);
      const double ssr = tt - theta.dot(b);
      if (!(theta[0] > 0.0 && theta[1] > 0.0 && theta[2] > 0.0 && theta[3] > 0.0) || !(ssr < best_ssr)) continue;
      best_ssr = ssr;
      best = IdentifiedModel{theta[1], theta[0], theta[3], theta[2], edges[i], edges[j]};
      found = true;
    }
  }
  if (!found) {
    throw IdentificationError("the linear estimate found no physical model (a1, a2 and both gains > 0) for any "
                              "dead-zone edges: the log does not excite the plant's dynamics");
  }
  return best;
}

}  // namespace ehagp
