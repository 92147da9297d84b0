#pragma once
// Reference trajectories with analytic derivatives up to the third, as the
// control law (eq. 12) needs x_d''' and the sliding variable (eq. 10) x_d''.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "ehagp/common/name_table.hpp"
#include "ehagp/control/reference_sample.hpp"
#include "ehagp/control/sampled_reference.hpp"

namespace ehagp {

// trajectory.kind.
enum class TrajectoryKind {
  kCosine,        // "cosine": x_d = offset + A [1 - cos(2 pi t / T)]  (paper: A = 0.2 m, T = 30 s)
  kSine,          // "sine":   x_d = offset + A sin(2 pi t / T)
  kPointToPoint,  // "point-to-point": from start to end over move_time_s, beginning at start_time_s,
                  // with the 7th-order polynomial whose velocity, acceleration and jerk vanish at both ends
  kStep,          // "step": offset + A p((t - start_time_s) / rise_time_s), p that polynomial held at 0
                  // before and at 1 after: a step of height A smoothed over the rise time, so
                  // |x_d'| <= 2.1875 |A| / r, |x_d''| <= 7.52 |A| / r^2, |x_d'''| <= 52.5 |A| / r^3
  kSquare,        // "square": from start_time_s on, a train of those steps of period T: up by A at
                  // start_time_s + k T, back down at start_time_s + (k + 1/2) T, each over rise_time_s <= T / 2
  kChirp,         // "chirp": offset + A [1 - cos(phi(t))] (the cosine's form: at rest at t = 0), the frequency
                  // phi'/(2 pi) swept linearly from chirp_start_hz at t = 0 to chirp_end_hz at chirp_time_s,
                  // then held at chirp_end_hz
  kMultisine,     // "multisine": offset + sum_i A_i sin(2 pi f_i t + phi_i) (amplitudes_m, frequencies_hz, phases_rad)
  kCsv,           // "csv": the samples of a file (io/reference_csv.hpp), interpolated (sampled_reference.hpp)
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
  double rise_time_s = 4.0;                      // step, square
  double chirp_start_hz = 0.01;                  // chirp
  double chirp_end_hz = 0.1;
  double chirp_time_s = 60.0;
  std::vector<double> amplitudes_m{0.03, 0.01};  // multisine, one entry per sine
  std::vector<double> frequencies_hz{0.03, 0.11};
  std::vector<double> phases_rad{0.0, 0.0};
  std::string file;                              // csv: the file, as the scenario loader resolved it
  double smoothing_s = 0.05;                     // csv: width of the local cubic fit (sampled_reference.hpp)
  // csv: the samples of `file`, read by the scenario loader (io/reference_csv.hpp); not a field.
  std::shared_ptr<const SampledReference> samples;

  // Throws FieldError naming the field. csv: also when samples is missing or was read from
  // another file or with another smoothing_s (read it with read_reference_csv first).
  void validate() const;
  // Largest |x_d| over all time (for the stroke check), m; 0 for external (the rig bounds its own).
  // multisine: |offset| + sum |A_i|, which sines of incommensurate frequencies approach.
  double max_abs_position_m() const;
  // max x_d - min x_d over all time (for the tracking-error bound), m; 0 for external (the bound is off).
  // multisine: 2 sum |A_i|, the same kind of bound.
  double range_m() const;
};

// Allocation-free evaluation (the constructor copies the parameters: it allocates for multisine).
class Trajectory {
 public:
  explicit Trajectory(const TrajectoryParams& params);  // validates
  ReferenceSample operator()(double t) const noexcept;

 private:
  TrajectoryParams params_;
};

}  // namespace ehagp
