// SlidingCholesky (A = U D U^T) against Eigen's dense LLT (A = L L^T, so
// U = L diag(L)^-1 and D = diag(L)^2): append, remove at every position (with
// the carried weights and the fused solve), many slides around the circular
// slots, solves and the fresh factorization.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "ehagp/gp/sliding_cholesky.hpp"

namespace ehagp {
namespace {

Eigen::MatrixXd random_spd(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd b(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) b(i, j) = normal(rng);
  return b * b.transpose() + n * Eigen::MatrixXd::Identity(n, n);
}

// The pivot of appending column a(0:n, n) to the factor of a(0:n, 0:n):
// row = U^-1 a(0:n, n) on return, pivot = a_nn - row^T D^-1 row.
double append_pivot(const SlidingCholesky& f, const Eigen::MatrixXd& a, int n, std::vector<double>& row) {
  for (int i = 0; i < n; ++i) row[i] = a(i, n);
  f.forward_solve(row);
  double rr = 0.0;
  for (int i = 0; i < n; ++i) rr += row[i] * row[i] * f.inverse_pivots()[i];
  return a(n, n) - rr;
}

// Builds the factor of a by appends.
SlidingCholesky factor_by_appends(const Eigen::MatrixXd& a, std::size_t capacity) {
  SlidingCholesky f(capacity);
  std::vector<double> row(capacity);
  for (int n = 0; n < a.rows(); ++n) f.append(row, append_pivot(f, a, n, row));
  return f;
}

// The factor of the first `window` rows of big, slid one row at a time to its last `window` rows
// (append the next row, remove the oldest, the solve fused with the removal).
SlidingCholesky slid_to_the_end(const Eigen::MatrixXd& big, int window) {
  const int total = static_cast<int>(big.rows());
  SlidingCholesky f = factor_by_appends(big.topLeftCorner(window, window), window + 1);
  std::vector<double> row(window + 1), weights(window + 1, 0.0);
  for (int start = 1; start + window <= total; ++start) {
    const Eigen::MatrixXd grown = big.block(start - 1, start - 1, window + 1, window + 1);
    f.append(row, append_pivot(f, grown, window, row));
    f.remove(0, weights, row);
  }
  return f;
}

Eigen::MatrixXd last_window_factor(const Eigen::MatrixXd& big, int window) {
  const int start = static_cast<int>(big.rows()) - window;
  return big.block(start, start, window, window).llt().matrixL();
}

// U = L diag(L)^-1 of Eigen's Cholesky factor.
Eigen::MatrixXd unit_factor(const Eigen::MatrixXd& l) {
  return l * l.diagonal().cwiseInverse().asDiagonal();
}

double max_factor_error(const SlidingCholesky& f, const Eigen::MatrixXd& l) {
  EXPECT_EQ(f.size(), static_cast<std::size_t>(l.rows()));
  double err = 0.0;
  for (int j = 0; j < l.cols(); ++j)
    for (int i = j; i < l.rows(); ++i) err = std::max(err, std::abs(f(i, j) - l(i, j)));
  return err / l.cwiseAbs().maxCoeff();
}

Eigen::MatrixXd without(const Eigen::MatrixXd& a, int r) {
  const int n = static_cast<int>(a.rows());
  Eigen::MatrixXd out(n - 1, n - 1);
  for (int i = 0, ii = 0; i < n; ++i) {
    if (i == r) continue;
    for (int j = 0, jj = 0; j < n; ++j) {
      if (j == r) continue;
      out(ii, jj++) = a(i, j);
    }
    ++ii;
  }
  return out;
}

TEST(SlidingCholesky, AppendsBuildTheCholeskyFactor) {
  const Eigen::MatrixXd a = random_spd(12, 1);
  const SlidingCholesky f = factor_by_appends(a, 15);
  EXPECT_EQ(f.capacity(), 15u);
  const Eigen::MatrixXd l = a.llt().matrixL();
  EXPECT_LT(max_factor_error(f, l), 1e-14);
  const Eigen::MatrixXd u = unit_factor(l);
  for (int j = 0; j < 12; ++j) {
    EXPECT_NEAR(f.inverse_pivots()[j], 1.0 / (l(j, j) * l(j, j)), 1e-14 * f.inverse_pivots()[j]);
    for (int i = j; i < 12; ++i) EXPECT_NEAR(f.column(j)[i - j], u(i, j), 1e-14) << i << ", " << j;
  }
}

TEST(SlidingCholesky, SolvesMatchEigen) {
  const Eigen::MatrixXd a = random_spd(9, 2);
  const SlidingCholesky f = factor_by_appends(a, 9);
  const Eigen::MatrixXd u = unit_factor(a.llt().matrixL());
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(9, -2.0, 3.0);
  std::vector<double> x(b.data(), b.data() + 9);
  f.forward_solve(x);
  const Eigen::VectorXd fx = u.triangularView<Eigen::UnitLower>().solve(b);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(x[i], fx(i), 1e-14 * fx.cwiseAbs().maxCoeff());
  std::vector<double> y(b.data(), b.data() + 9);
  f.backward_solve(y);
  const Eigen::VectorXd bx = u.transpose().triangularView<Eigen::UnitUpper>().solve(b);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(y[i], bx(i), 1e-14 * bx.cwiseAbs().maxCoeff());
}

TEST(SlidingCholesky, RemoveAnyIndexGivesTheFactorOfTheReducedMatrix) {
  const int n = 11;
  const Eigen::MatrixXd a = random_spd(n, 3);
  const Eigen::VectorXd y = Eigen::VectorXd::LinSpaced(n, 1.0, 5.0);
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(n, -3.0, 2.0);
  for (int shift = 0; shift < 3; ++shift) {  // start the columns at different slots
    for (int r = 0; r < n; ++r) {
      for (bool fused : {false, true}) {
        SCOPED_TRACE(testing::Message() << "shift " << shift << " r " << r << " fused " << fused);
        SlidingCholesky f(n + 1);
        std::vector<double> weights(n + 1, 0.0), row(n + 1);
        for (int s = 0; s < shift; ++s) {  // a dummy pair, appended and removed
          f.append(row, 1.0);
          f.remove(0, weights);
        }
        for (int k = 0; k < n; ++k) f.append(row, append_pivot(f, a, k, row));
        std::copy(y.data(), y.data() + n, weights.begin());  // D^-1 U^-1 y
        f.forward_solve(weights);
        for (int i = 0; i < n; ++i) weights[i] *= f.inverse_pivots()[i];
        const Eigen::MatrixXd ar = without(a, r);
        Eigen::VectorXd yr(n - 1), qr(n - 1);
        for (int i = 0, k = 0; i < n; ++i)
          if (i != r) yr(k) = y(i), qr(k++) = q(i);
        std::vector<double> b(qr.data(), qr.data() + n - 1);
        b.push_back(0.0);
        if (fused) {
          f.remove(static_cast<std::size_t>(r), weights, b);
        } else {
          f.remove(static_cast<std::size_t>(r), weights);
          f.forward_solve(b);
        }
        const Eigen::MatrixXd lr = ar.llt().matrixL();
        EXPECT_LT(max_factor_error(f, lr), 1e-14);
        // D^-1 U^-1 y = diag(L)^-1 L^-1 y and U^-1 q = diag(L) L^-1 q.
        const Eigen::VectorXd expected =
            lr.triangularView<Eigen::Lower>().solve(yr).cwiseQuotient(lr.diagonal());
        const Eigen::VectorXd expected_b =
            lr.triangularView<Eigen::Lower>().solve(qr).cwiseProduct(lr.diagonal());
        for (int i = 0; i < n - 1; ++i) {
          EXPECT_NEAR(weights[i], expected(i), 1e-14) << i;
          EXPECT_NEAR(b[i], expected_b(i), 1e-13) << i;
          EXPECT_NEAR(f.inverse_pivots()[i], 1.0 / (lr(i, i) * lr(i, i)), 1e-14 * f.inverse_pivots()[i]);
        }
      }
    }
  }
}

TEST(SlidingCholesky, RepeatedRemoveAndAppendStaysExact) {
  // A sliding window over the rows of one big SPD matrix, several times
  // around the circular slots, for an odd and an even window.
  for (int window : {12, 13}) {
    SCOPED_TRACE(window);
    const int total = 80;
    const Eigen::MatrixXd big = random_spd(total, 4);
    const SlidingCholesky f = slid_to_the_end(big, window);
    EXPECT_LT(max_factor_error(f, last_window_factor(big, window)), 1e-13);
  }
}

TEST(SlidingCholesky, AFactorOnHugePagesSlidesLikeASmallOne) {
  // From 2 MiB of storage on (here 600 slots: 2.9 MB) the factor is allocated
  // 2 MiB aligned and advised onto huge pages; it factors and slides as a
  // small one does, and a copy (OnlineGp::consistency_error) is a factor too.
  const int window = 599;
  const Eigen::MatrixXd big = random_spd(604, 6);
  const SlidingCholesky fresh(window + 1);  // column 0 in the first slot
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(fresh.column(0)) % (std::uintptr_t{2} << 20), 0u);
  const SlidingCholesky f = slid_to_the_end(big, window);
  const Eigen::MatrixXd l = last_window_factor(big, window);
  EXPECT_LT(max_factor_error(f, l), 1e-13);
  const SlidingCholesky copy = f;
  EXPECT_LT(max_factor_error(copy, l), 1e-13);
}

TEST(SlidingCholesky, EveryRowStartsACacheLineInAllColumnsAtOnce) {
  // The storage the update's loops rely on: entry (i, j) sits at the same
  // place within a 64-byte line for every column j <= i, at every head
  // position around the circular slots (capacity 13: 16 slots).
  const std::size_t n = 12;
  SlidingCholesky f(n + 1);
  std::vector<double> row(n + 1, 0.0), weights(n + 1, 0.0);
  for (std::size_t k = 0; k < n; ++k) f.append(row, 1.0);
  for (int slide = 0; slide < 40; ++slide) {
    for (std::size_t i = 0; i < n; ++i) {
      const auto line_offset = [&](std::size_t j) {
        return reinterpret_cast<std::uintptr_t>(f.column(j) + (i - j)) % 64;
      };
      for (std::size_t j = 0; j <= i; ++j) EXPECT_EQ(line_offset(j), line_offset(0)) << slide << ": " << i << ", " << j;
    }
    f.append(row, 1.0);
    f.remove(0, weights);
  }
}

TEST(SlidingCholesky, BothPassWidthsGiveTheBitsOfAPlainSolve) {
  // Orders below and from kWidePassFrom (the pass in 256- and 512-bit vectors
  // on AVX-512 CPUs): the solve fused with remove(0) and its products equal,
  // bit for bit, remove(0) followed by forward_solve() and products(), on a
  // squared-exponential kernel matrix (inputs 0.01 apart, lengthscale 1, noise 0.1).
  for (const std::size_t order : {std::size_t{61}, SlidingCholesky::kWidePassFrom + 5}) {
    SCOPED_TRACE(order);
    SlidingCholesky fused(order);
    fused.resize(order);
    for (std::size_t j = 0; j < order; ++j) {
      double* c = fused.column(j);
      for (std::size_t i = j; i < order; ++i) {
        const double d = 0.01 * static_cast<double>(i - j);
        c[i - j] = std::exp(-0.5 * d * d) + (i == j ? 0.01 : 0.0);
      }
    }
    ASSERT_TRUE(fused.factorize());
    SlidingCholesky plain = fused;
    std::vector<double> weights_fused(order), b_fused(order);
    for (std::size_t i = 0; i < order; ++i) {
      weights_fused[i] = std::sin(0.1 * static_cast<double>(i));
      b_fused[i] = std::cos(0.07 * static_cast<double>(i));
    }
    std::vector<double> weights_plain = weights_fused, b_plain = b_fused;
    const SlidingCholesky::SolveProducts p_fused = fused.remove(0, weights_fused, b_fused);
    plain.remove(0, weights_plain);
    plain.forward_solve(b_plain);
    const SlidingCholesky::SolveProducts p_plain = plain.products(b_plain, weights_plain);
    for (std::size_t i = 0; i + 1 < order; ++i) {
      ASSERT_EQ(b_fused[i], b_plain[i]) << i;
      ASSERT_EQ(weights_fused[i], weights_plain[i]) << i;
    }
    EXPECT_EQ(p_fused.vv, p_plain.vv);
    EXPECT_EQ(p_fused.v_weights, p_plain.v_weights);
    EXPECT_TRUE(std::isfinite(p_fused.vv) && p_fused.vv > 0.0);
  }
}

TEST(SlidingCholesky, FactorizeMatchesEigenAndRejectsIndefinite) {
  const int n = 8;
  Eigen::MatrixXd a = random_spd(n, 5);
  SlidingCholesky f(n + 2);
  f.resize(n);
  for (int j = 0; j < n; ++j)
    for (int i = j; i < n; ++i) f.column(j)[i - j] = a(i, j);
  ASSERT_TRUE(f.factorize());
  EXPECT_LT(max_factor_error(f, Eigen::MatrixXd(a.llt().matrixL())), 1e-14);

  a(3, 3) = -1.0;
  f.resize(n);
  for (int j = 0; j < n; ++j)
    for (int i = j; i < n; ++i) f.column(j)[i - j] = a(i, j);
  EXPECT_FALSE(f.factorize());
}

}  // namespace
}  // namespace ehagp
