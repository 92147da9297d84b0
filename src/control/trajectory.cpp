#include "ehagp/control/trajectory.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "ehagp/common/field_error.hpp"
#include "ehagp/common/text.hpp"
#include "ehagp/common/validate.hpp"

namespace ehagp {
namespace {

constexpr std::array<Named<TrajectoryKind>, 9> kKindNames{{
    {"cosine", TrajectoryKind::kCosine},
    {"sine", TrajectoryKind::kSine},
    {"point-to-point", TrajectoryKind::kPointToPoint},
    {"step", TrajectoryKind::kStep},
    {"square", TrajectoryKind::kSquare},
    {"chirp", TrajectoryKind::kChirp},
    {"multisine", TrajectoryKind::kMultisine},
    {"csv", TrajectoryKind::kCsv},
    {"external", TrajectoryKind::kExternal},
}};

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// from + span p((t - t0) / d) with p(q) = 35 q^4 - 84 q^5 + 70 q^6 - 20 q^7 for q in [0, 1]
// (0 before, 1 after), whose first three derivatives vanish at q = 0 and q = 1.
ReferenceSample smooth_step(double from, double span, double t0, double d, double t) noexcept {
  const double q = std::clamp((t - t0) / d, 0.0, 1.0);
  const double q2 = q * q;
  const double q3 = q2 * q;
  const double p = q3 * q * (35.0 + q * (-84.0 + q * (70.0 - 20.0 * q)));
  const double p1 = q3 * (140.0 + q * (-420.0 + q * (420.0 - 140.0 * q)));
  const double p2 = q2 * (420.0 + q * (-1680.0 + q * (2100.0 - 840.0 * q)));
  const double p3 = q * (840.0 + q * (-5040.0 + q * (8400.0 - 4200.0 * q)));
  return ReferenceSample{from + span * p, span * p1 / d, span * p2 / (d * d), span * p3 / (d * d * d)};
}

// offset + a sin(phase) with phase' = w, phase'' = w', phase''' = 0.
ReferenceSample sine_of_phase(double offset, double a, double phase, double w, double w_dot) noexcept {
  const double s = std::sin(phase);
  const double c = std::cos(phase);
  return ReferenceSample{offset + a * s, a * w * c, a * (w_dot * c - w * w * s),
                         -a * (w * w * w * c + 3.0 * w * w_dot * s)};
}

// A linear sweep from f0 at t = 0 to f1 at t = T, then f1: phase and its first two derivatives.
ReferenceSample chirp(const TrajectoryParams& p, double t) noexcept {
  const double w0 = kTwoPi * p.chirp_start_hz;
  const double rate = kTwoPi * (p.chirp_end_hz - p.chirp_start_hz) / p.chirp_time_s;  // w', rad/s^2
  const double ts = std::clamp(t, 0.0, p.chirp_time_s);
  const double w = w0 + rate * ts;
  const double phase = w0 * ts + 0.5 * rate * ts * ts + w * (t - ts);  // after the sweep: at w, continuously
  // offset + A [1 - cos(phase)] = (offset + A) + A sin(phase - pi/2): at rest at t = 0, as the paper's cosine.
  return sine_of_phase(p.offset_m + p.amplitude_m, p.amplitude_m, phase - 0.5 * std::numbers::pi, w,
                       t > 0.0 && t < p.chirp_time_s ? rate : 0.0);
}

ReferenceSample multisine(const TrajectoryParams& p, double t) noexcept {
  ReferenceSample r{p.offset_m, 0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < p.amplitudes_m.size(); ++i) {
    const double w = kTwoPi * p.frequencies_hz[i];
    const ReferenceSample s = sine_of_phase(0.0, p.amplitudes_m[i], w * t + p.phases_rad[i], w, 0.0);
    r.position += s.position;
    r.velocity += s.velocity;
    r.acceleration += s.acceleration;
    r.jerk += s.jerk;
  }
  return r;
}

// Up at k T, down at (k + 1/2) T after start_time_s; rise_time_s <= T / 2, so the two never overlap.
ReferenceSample square(const TrajectoryParams& p, double t) noexcept {
  const double since = t - p.start_time_s;
  const double tau = since - p.period_s * std::floor(since / p.period_s);  // in [0, T)
  if (since < 0.0) return ReferenceSample{p.offset_m, 0.0, 0.0, 0.0};
  const double half = 0.5 * p.period_s;
  return tau < half ? smooth_step(p.offset_m, p.amplitude_m, 0.0, p.rise_time_s, tau)
                    : smooth_step(p.offset_m + p.amplitude_m, -p.amplitude_m, half, p.rise_time_s, tau);
}

double sum_abs(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v) s += std::abs(x);
  return s;
}

void validate_multisine(const TrajectoryParams& p) {
  const std::size_t n = p.amplitudes_m.size();
  if (n == 0 || p.frequencies_hz.size() != n || p.phases_rad.size() != n) {
    const std::string sizes = std::to_string(n) + ", " + std::to_string(p.frequencies_hz.size()) + ", " +
                              std::to_string(p.phases_rad.size());
    throw FieldError("trajectory.amplitudes_m", sizes, "as many entries as frequencies_hz and phases_rad, >= 1",
                     "trajectory.amplitudes_m, frequencies_hz and phases_rad have " + sizes +
                         " entries: they must have the same number, at least 1 (one per sine)");
  }
  for (std::size_t i = 0; i < n; ++i) {
    const auto entry = [i](std::string field) {  // "field[i]"
      field += '[';
      field += std::to_string(i);
      field += ']';
      return field;
    };
    require_finite(entry("trajectory.amplitudes_m"), p.amplitudes_m[i]);
    require_non_negative(entry("trajectory.frequencies_hz"), p.frequencies_hz[i]);
    require_finite(entry("trajectory.phases_rad"), p.phases_rad[i]);
  }
}

void validate_csv(const TrajectoryParams& p) {
  if (p.file.empty()) {
    throw FieldError("trajectory.file", "\"\"", "a CSV file",
                     "trajectory.file is empty: kind = \"csv\" needs a CSV file with columns t,xd "
                     "(and optionally xd_dot,xd_ddot,xd_dddot), relative to the scenario file");
  }
  if (!p.samples || p.samples->source() != p.file ||
      (!p.samples->derivatives_given() && p.samples->smoothing_s() != p.smoothing_s)) {
    throw FieldError("trajectory.file", quote(p.file), "read",
                     "trajectory.file = " + quote(p.file) +
                         " has not been read with this trajectory.smoothing_s: read it with read_reference_csv "
                         "(io/reference_csv.hpp) into trajectory.samples");
  }
}

}  // namespace

std::span<const Named<TrajectoryKind>> mode_names(TrajectoryKind) noexcept { return kKindNames; }

void TrajectoryParams::validate() const {
  require_finite("trajectory.amplitude_m", amplitude_m);
  require_positive("trajectory.period_s", period_s);
  require_finite("trajectory.offset_m", offset_m);
  require_finite("trajectory.start_m", start_m);
  require_finite("trajectory.end_m", end_m);
  require_non_negative("trajectory.start_time_s", start_time_s);
  require_positive("trajectory.move_time_s", move_time_s);
  require_positive("trajectory.rise_time_s", rise_time_s);
  require_non_negative("trajectory.chirp_start_hz", chirp_start_hz);
  require_non_negative("trajectory.chirp_end_hz", chirp_end_hz);
  require_positive("trajectory.chirp_time_s", chirp_time_s);
  require_positive("trajectory.smoothing_s", smoothing_s);
  validate_multisine(*this);
  if (kind == TrajectoryKind::kSquare && rise_time_s > 0.5 * period_s) {
    throw FieldError("trajectory.rise_time_s", shortest_double(rise_time_s), "<= period_s / 2",
                     "trajectory.rise_time_s = " + shortest_double(rise_time_s) +
                         " s is not allowed for a square wave: it must be at most period_s / 2 = " +
                         shortest_double(0.5 * period_s) + " s (the rise and the fall must not overlap)");
  }
  if (kind == TrajectoryKind::kCsv) validate_csv(*this);
}

double TrajectoryParams::max_abs_position_m() const {
  switch (kind) {
    case TrajectoryKind::kCosine:
    case TrajectoryKind::kChirp: return std::max(std::abs(offset_m), std::abs(offset_m + 2.0 * amplitude_m));
    case TrajectoryKind::kSine: return std::abs(offset_m) + std::abs(amplitude_m);
    case TrajectoryKind::kStep:
    case TrajectoryKind::kSquare: return std::max(std::abs(offset_m), std::abs(offset_m + amplitude_m));
    case TrajectoryKind::kMultisine: return std::abs(offset_m) + sum_abs(amplitudes_m);
    case TrajectoryKind::kCsv:
      return samples ? std::max(std::abs(samples->max_position_m()), std::abs(samples->min_position_m())) : 0.0;
    case TrajectoryKind::kPointToPoint: break;
    case TrajectoryKind::kExternal: return 0.0;
  }
  return std::max(std::abs(start_m), std::abs(end_m));
}

double TrajectoryParams::range_m() const {
  switch (kind) {
    case TrajectoryKind::kCosine:
    case TrajectoryKind::kSine:
    case TrajectoryKind::kChirp: return 2.0 * std::abs(amplitude_m);
    case TrajectoryKind::kStep:
    case TrajectoryKind::kSquare: return std::abs(amplitude_m);
    case TrajectoryKind::kMultisine: return 2.0 * sum_abs(amplitudes_m);
    case TrajectoryKind::kCsv: return samples ? samples->max_position_m() - samples->min_position_m() : 0.0;
    case TrajectoryKind::kPointToPoint: break;
    case TrajectoryKind::kExternal: return 0.0;  // unknown in advance: the tracking-error bound is off
  }
  return std::abs(end_m - start_m);
}

Trajectory::Trajectory(const TrajectoryParams& params) : params_(params) { params_.validate(); }

ReferenceSample Trajectory::operator()(double t) const noexcept {
  const TrajectoryParams& p = params_;
  const double w = kTwoPi / p.period_s;
  switch (p.kind) {
    case TrajectoryKind::kExternal: break;  // zero: the reference comes with each sample (TickInput::reference)
    case TrajectoryKind::kCosine: {         // paper: x_d = 0.2 [1 - cos(pi t / 15)]
      const double c = std::cos(w * t);
      const double s = std::sin(w * t);
      const double a = p.amplitude_m;
      return ReferenceSample{p.offset_m + a * (1.0 - c), a * w * s, a * w * w * c, -a * w * w * w * s};
    }
    case TrajectoryKind::kSine: {
      const double c = std::cos(w * t);
      const double s = std::sin(w * t);
      const double a = p.amplitude_m;
      return ReferenceSample{p.offset_m + a * s, a * w * c, -a * w * w * s, -a * w * w * w * c};
    }
    case TrajectoryKind::kPointToPoint:
      return smooth_step(p.start_m, p.end_m - p.start_m, p.start_time_s, p.move_time_s, t);
    case TrajectoryKind::kStep: return smooth_step(p.offset_m, p.amplitude_m, p.start_time_s, p.rise_time_s, t);
    case TrajectoryKind::kSquare: return square(p, t);
    case TrajectoryKind::kChirp: return chirp(p, t);
    case TrajectoryKind::kMultisine: return multisine(p, t);
    case TrajectoryKind::kCsv: return (*p.samples)(t);
  }
  return ReferenceSample{};
}

}  // namespace ehagp
