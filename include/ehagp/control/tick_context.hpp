#pragma once
// What every law does the same way with a sample before its own work: the time to
// integrate over (TickClock, kJitterTolerance) and the reference to track
// (ReferenceSource: the law's trajectory, or the sample streamed by a rig).
// Both never throw and never allocate after construction.

#include <cmath>
#include <cstdint>

#include "ehagp/control/control_law.hpp"
#include "ehagp/control/trajectory.hpp"

namespace ehagp {

class TickClock {
 public:
  explicit TickClock(double control_period_s) noexcept : tc_(control_period_s) {}
  struct Time {
    double t;   // the sample's time (a non-finite one replaced by the expected t_prev + Tc)
    double dt;  // the period to integrate over (Tc within kJitterTolerance)
  };
  // Sets kFlagJitter for a non-finite time or a period outside (1 +- kJitterTolerance) Tc.
  Time time_of(double t, std::uint32_t& flags) const noexcept {
    if (!std::isfinite(t)) {  // taken as on time
      flags |= kFlagJitter;
      return {has_previous_ ? t_prev_ + tc_ : 0.0, tc_};
    }
    if (!has_previous_) return {t, tc_};
    const double dt = t - t_prev_;
    if (std::abs(dt - tc_) <= kJitterTolerance * tc_) return {t, tc_};
    flags |= kFlagJitter;
    return {t, dt > 0.0 ? dt : tc_};
  }
  void commit(double t) noexcept {
    has_previous_ = true;
    t_prev_ = t;
  }
  void reset() noexcept {
    has_previous_ = false;
    t_prev_ = 0.0;
  }
  bool has_previous() const noexcept { return has_previous_; }
  double period_s() const noexcept { return tc_; }

 private:
  double tc_;
  bool has_previous_ = false;
  double t_prev_ = 0.0;
};

class ReferenceSource {
 public:
  // Validates the trajectory (throws std::invalid_argument); allocates for a csv reference.
  explicit ReferenceSource(const TrajectoryParams& trajectory)
      : trajectory_(trajectory), external_(trajectory.kind == TrajectoryKind::kExternal) {}
  // The streamed sample if any; else the trajectory at t; with trajectory.kind = external
  // and no sample, the last one held and kFlagNoReference set.
  ReferenceSample at(const TickInput& in, double t, std::uint32_t& flags) const noexcept {
    if (in.reference) return *in.reference;
    if (!external_) return trajectory_(t);
    flags |= kFlagNoReference;
    return last_;
  }
  void commit(const ReferenceSample& r) noexcept { last_ = r; }
  void reset() noexcept { last_ = ReferenceSample{}; }

 private:
  Trajectory trajectory_;
  bool external_;
  ReferenceSample last_;
};

}  // namespace ehagp
