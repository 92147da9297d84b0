#pragma once
// Online differentiators: from samples y_k of a signal f, estimates z_i of
// f^(i)(t_k), i = 0..n. One virtual update per controller tick.
//
// Sampling convention (all kinds): update(y, tau) is called with the sample
// y = f(t_k) and tau = t_k - t_{k-1}, the time elapsed since the previous
// sample (it may vary from call to call; it is ignored on the first call,
// which initializes z_0 = y and z_i = 0 for i > 0). Afterwards estimate(i)
// refers to the time t_k of the latest sample. The explicit Levant schemes
// inject the output error of the previous sample (their z(t_k) depends on
// y_0..y_{k-1}); the implicit scheme and both baselines use y_k itself.
// The equations of every scheme are in docs/differentiator.md.

#include <cstdint>
#include <memory>
#include <string_view>

#include "ehagp/common/name_table.hpp"

namespace ehagp {

inline constexpr int kMaxDifferentiatorOrder = 5;

// differentiator.kind.
enum class DifferentiatorKind {
  kLevant,              // "levant": LevantDifferentiator
  kBackwardDifference,  // "backward-difference": BackwardDifference
  kHighGain,            // "high-gain": HighGainObserver
};
std::span<const Named<DifferentiatorKind>> mode_names(DifferentiatorKind) noexcept;

// differentiator.discretization (levant only).
enum class LevantDiscretization {
  kExplicitEuler,  // "euler"
  kProper,         // "proper": Livne-Levant
  kImplicit,       // "implicit"
};
std::span<const Named<LevantDiscretization>> mode_names(LevantDiscretization) noexcept;

struct DifferentiatorParams {
  DifferentiatorKind kind = DifferentiatorKind::kLevant;
  int order = 2;                // n: estimates f, f', ..., f^(n); 1..kMaxDifferentiatorOrder
  // L (levant): bound on |f^(n+1)|, units of f per s^(n+1). The default is for
  // the actuator position (m) with n = 2: about 50 times the jerk bound
  // 0.2 (pi/15)^3 = 1.8e-3 m/s^3 of the reference trajectory, leaving room for
  // closed-loop transients; see docs/differentiator.md on choosing L.
  double lipschitz = 0.1;
  LevantDiscretization discretization = LevantDiscretization::kProper;
  // Integration sub-steps per sample with the error injection held (explicit
  // levant schemes only; must be 1 otherwise). 1..1000.
  int substeps = 1;
  // High-gain observer: all n+1 error poles at -bandwidth (rad/s), mapped to
  // exp(-bandwidth tau) in discrete time.
  double high_gain_bandwidth_rad_s = 50.0;

  // Throws FieldError naming section.field, the value and the allowed range.
  void validate(std::string_view section = "differentiator") const;
};

class Differentiator {
 public:
  virtual ~Differentiator() = default;

  // Allocation-free and exception-free. A sample with a non-finite y, or a
  // non-finite or non-positive tau after the first call, is rejected: the
  // state is left unchanged and rejected_samples() is incremented.
  virtual void update(double y, double tau) noexcept = 0;
  // z_i ~ f^(i)(t_k), i = 0..order(); NaN for other i or before the first update.
  virtual double estimate(int i) const noexcept = 0;
  virtual int order() const noexcept = 0;
  // Forget all samples; the next update initializes again.
  virtual void reset() noexcept = 0;
  virtual std::uint64_t rejected_samples() const noexcept = 0;
};

// Validates params, then builds the differentiator of params.kind.
std::unique_ptr<Differentiator> make_differentiator(const DifferentiatorParams& params);

}  // namespace ehagp
