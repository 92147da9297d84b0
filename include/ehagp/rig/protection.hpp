#pragma once
// The hardware protection of a rig session, on by default on every rig path
// (issue 23 item 3), in the library so that an embedding gets it too. Per
// sample, before the controller steps, check_measurement() trips on a
// non-finite y, a sample time that does not advance (a frozen sensor), or |y|
// outside the stroke window; per command, limit_command() bounds the voltage
// the controller asks for: |u| <= u_max_V, a soft stop over the last
// soft_zone_m of the window (a command pushing y further out is ramped down
// linearly to 0 V at the edge), a slew limit |u_k - u_(k-1)| <= slew * period,
// and 0 V once tripped (also on a non-finite u). A trip is latched: every
// later command is 0 V, whatever the slew limit (the valve is at 0 V from the
// command answering the sample that tripped, within one period), and the
// caller ends the session (0 V, then stop; session.hpp has each reason's exit
// code). The controller should know the clamp (ControllerParams' u_max_V =
// u_max_V: its GP label uses the u it applied); the soft zone and the slew
// limit act after it, and the counters say how often they did.
//
// The constructor validates and may throw; everything else is noexcept and
// allocation-free (describe() allocates, for the end of the session).

#include <cstdint>
#include <limits>
#include <string>

#include "ehagp/rig/session.hpp"

namespace ehagp::rig {

struct ProtectionParams {
  double u_max_V = 10.0;       // |u| <= u_max_V; finite, > 0 (a valve amplifier's +-10 V)
  double stroke_m = 0.5;       // |y| <= stroke_m, else trip; > 0, +inf: no window
  double soft_zone_m = 0.05;   // the soft stop's width inside the window; in [0, stroke_m)
  double slew_V_per_s = 2000;  // |du/dt| limit; > 0, +inf: none
  // std::invalid_argument naming the field, its value and what is allowed.
  void validate() const;
  static ProtectionParams off(double u_max_V) {  // only the clamp (an amplifier's)
    constexpr double kInf = std::numeric_limits<double>::infinity();
    return ProtectionParams{u_max_V, kInf, 0.0, kInf};
  }
};

// Bits of Protection::limited(): what changed the last command.
inline constexpr std::uint32_t kLimitClamp = 1U;     // |u| > u_max_V
inline constexpr std::uint32_t kLimitSoftStop = 2U;  // ramped down in the soft zone
inline constexpr std::uint32_t kLimitSlew = 4U;      // the slew limit
inline constexpr std::uint32_t kLimitTripped = 8U;   // 0 V: a protection tripped

class Protection {
 public:
  Protection(const ProtectionParams& params, double period_s);  // throws std::invalid_argument

  // The sample (t, y) before the controller steps on it: trips (and returns
  // the reason) on a non-finite t or y, a t not after the previous sample's,
  // |y| > stroke_m. kNone: go on. Once tripped, returns the latched reason.
  TripReason check_measurement(double t, double y) noexcept;
  // The voltage to send for the controller's u (see the top of the file).
  double limit_command(double u) noexcept;
  // Trips from outside (the watchdog: kPeerLost); the first reason is kept.
  void trip(TripReason reason, double t, double value) noexcept;

  bool tripped() const noexcept { return reason_ != TripReason::kNone; }
  TripReason reason() const noexcept { return reason_; }
  int exit_code() const noexcept { return trip_reason_info(reason_).exit_code; }
  double trip_time_s() const noexcept { return trip_t_; }
  double trip_value() const noexcept { return trip_value_; }  // the y or u that tripped it
  std::uint32_t limited() const noexcept { return limited_; }
  std::uint64_t clamped() const noexcept { return clamped_; }
  std::uint64_t soft_stopped() const noexcept { return soft_stopped_; }
  std::uint64_t slewed() const noexcept { return slewed_; }
  const ProtectionParams& params() const noexcept { return p_; }

  // "stroke: |y| = 0.0102 m > stroke 0.01 m at t = 1.52 s" (allocates).
  std::string describe() const;

 private:
  ProtectionParams p_;
  double max_step_V_;  // slew_V_per_s * period
  bool have_sample_ = false;
  double last_t_ = 0.0;
  double last_y_ = 0.0;
  double last_u_ = 0.0;  // the valve starts at 0 V
  TripReason reason_ = TripReason::kNone;
  double trip_t_ = 0.0;
  double trip_value_ = 0.0;
  std::uint32_t limited_ = 0;
  std::uint64_t clamped_ = 0;
  std::uint64_t soft_stopped_ = 0;
  std::uint64_t slewed_ = 0;
};

}  // namespace ehagp::rig
