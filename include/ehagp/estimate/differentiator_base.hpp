#pragma once
// What Levant's differentiator and the high-gain observer share: the estimate
// vector z = (z_0, ..., z_n), the start on the first sample (z = (y, 0, ..., 0)),
// and the rejection of bad samples (differentiator.hpp). A derived class
// implements only advance(), one step on a good sample.

#include <array>
#include <cstdint>

#include "ehagp/estimate/differentiator.hpp"

namespace ehagp {

class DifferentiatorBase : public Differentiator {
 public:
  void update(double y, double tau) noexcept final;
  double estimate(int i) const noexcept final;
  int order() const noexcept final { return n_; }
  void reset() noexcept final;
  std::uint64_t rejected_samples() const noexcept final { return rejected_; }

 protected:
  using Vector = std::array<double, kMaxDifferentiatorOrder + 1>;

  explicit DifferentiatorBase(int order) noexcept : n_(order) {}

  // One sample after the first, with y finite and tau finite and > 0.
  virtual void advance(double y, double tau) noexcept = 0;
  // The differentiator (re)starts from y: the first sample, or reset() with y = 0.
  virtual void restart(double /*y*/) noexcept {}

  const int n_;
  Vector z_{};

 private:
  bool initialized_ = false;
  std::uint64_t rejected_ = 0;
};

}  // namespace ehagp
