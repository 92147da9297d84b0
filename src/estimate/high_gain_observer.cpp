#include "ehagp/estimate/high_gain_observer.hpp"

#include <cmath>
#include <utility>

#include "taylor_flow.hpp"

namespace ehagp {

HighGainObserver::HighGainObserver(int order, double bandwidth_rad_s)
    : DifferentiatorBase(order), bandwidth_(bandwidth_rad_s) {
  // Solve O v = e_n by Gaussian elimination with partial pivoting (size n+1 <= 6).
  constexpr int kSize = kMaxDifferentiatorOrder + 1;
  std::array<std::array<double, kSize + 1>, kSize> m{};
  const int size = n_ + 1;
  for (int r = 0; r < size; ++r) {
    double entry = 1.0;  // (r+1)^j / j!
    for (int j = 0; j < size; ++j) {
      if (j > 0) entry *= (r + 1.0) / j;
      m[r][j] = entry;
    }
    m[r][size] = r == n_ ? 1.0 : 0.0;
  }
  for (int col = 0; col < size; ++col) {
    int pivot = col;
    for (int r = col + 1; r < size; ++r) {
      if (std::abs(m[r][col]) > std::abs(m[pivot][col])) pivot = r;
    }
    std::swap(m[col], m[pivot]);
    for (int r = col + 1; r < size; ++r) {
      const double f = m[r][col] / m[col][col];
      for (int j = col; j <= size; ++j) m[r][j] -= f * m[col][j];
    }
  }
  for (int r = size - 1; r >= 0; --r) {
    double acc = m[r][size];
    for (int j = r + 1; j < size; ++j) acc -= m[r][j] * ackermann_[j];
    ackermann_[r] = acc / m[r][r];
  }
}

HighGainObserver::Vector HighGainObserver::gains(double tau) const noexcept {
  const double theta = std::exp(-bandwidth_ * tau);
  Vector k = ackermann_;
  for (int p = 0; p <= n_; ++p) {  // k <- (Phi(1) - theta I) k, n+1 times
    const Vector before = k;
    detail::taylor_flow(k, n_, 1.0);
    for (int i = 0; i <= n_; ++i) k[i] -= theta * before[i];
  }
  double scale = 1.0;
  for (int i = 0; i <= n_; ++i) {
    k[i] /= scale;  // undo the scaling D = diag(tau^i)
    scale *= tau;
  }
  return k;
}

void HighGainObserver::advance(double y, double tau) noexcept {
  if (tau != gain_tau_) {
    gain_ = gains(tau);
    gain_tau_ = tau;
  }
  detail::taylor_flow(z_, n_, tau);
  const double innovation = y - z_[0];
  for (int i = 0; i <= n_; ++i) z_[i] += gain_[i] * innovation;
}

}  // namespace ehagp
