#pragma once
// Reference trajectories with analytic derivatives up to the third, as the
// control law (eq. 12) needs x_d''' and the sliding variable (eq. 10) x_d''.

#include <span>

#include "ehagp/common/name_table.hpp"

namespace ehagp {

// trajectory.kind.
enum class TrajectoryKind {
  kCosine,        // "cosine": x_d = offset + A [1 - cos(2 pi t / T)]  (paper: A = 0.2 m, T = 30 s)
  kSine,          // "sine":   x_d = offset + A sin(2 pi t / T)
  kPointToPoint,  // "point-to-point": from start to end over move_time_s, beginning at start_time_s,
                  // with the 7th-order polynomial whose velocity, acceleration and jerk vanish at both ends
  kExternal,      // "external": streamed by a rig with each sample (TickInput::reference); zero here.
                  // Not for simulations (SimulatedController rejects it).
};
std::span<const Named<TrajectoryKind>> mode_names(TrajectoryKind) noexcept;

struct TrajectoryParams {
  TrajectoryKind kind = TrajectoryKind::kCosine;
  double amplitude_m = 0.2;
  double period_s = 30.0;
  double offset_m = 0.0;
  double start_m = 0.0;
  double end_m = 0.4;
  double start_time_s = 1.0;
  double move_time_s = 5.0;

  void validate() const;
  // Largest |x_d| over all time (for the stroke check), m; 0 for external (the rig bounds its own).
  double max_abs_position_m() const;
  // max x_d - min x_d over all time (for the tracking-error bound), m; 0 for external (the bound is off).
  double range_m() const;
};

struct ReferenceSample {
  double position = 0.0;      // x_d, m
  double velocity = 0.0;      // x_d', m/s
  double acceleration = 0.0;  // x_d'', m/s^2
  double jerk = 0.0;          // x_d''', m/s^3
};

// Allocation-free.
class Trajectory {
 public:
  explicit Trajectory(const TrajectoryParams& params);  // validates
  ReferenceSample operator()(double t) const noexcept;

 private:
  TrajectoryParams params_;
};

}  // namespace ehagp
