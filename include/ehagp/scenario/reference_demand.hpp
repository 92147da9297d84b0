#pragma once
// What a reference asks of the actuator (envelope_check.hpp): its peak speed
// each way, its peak and mean |acceleration|, accumulated one sample at a
// time (before a run from the trajectory, during it from each tick's x_d).

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "ehagp/control/reference_sample.hpp"

namespace ehagp {

struct ReferenceDemand {
  double peak_speed_extend_m_s = 0.0;       // max x_d' (0 if it never extends)
  double peak_speed_retract_m_s = 0.0;      // max -x_d'
  double peak_abs_acceleration_m_s2 = 0.0;  // max |x_d''|
  double sum_abs_acceleration_m_s2 = 0.0;   // over the samples
  std::uint64_t samples = 0;

  void add(const ReferenceSample& r) noexcept {
    peak_speed_extend_m_s = std::max(peak_speed_extend_m_s, r.velocity);
    peak_speed_retract_m_s = std::max(peak_speed_retract_m_s, -r.velocity);
    peak_abs_acceleration_m_s2 = std::max(peak_abs_acceleration_m_s2, std::abs(r.acceleration));
    sum_abs_acceleration_m_s2 += std::abs(r.acceleration);
    ++samples;
  }
  // Mean |x_d''| over the samples: the chatter bound's feed-forward rate (run_status.hpp); 0 without samples.
  double mean_abs_acceleration_m_s2() const noexcept {
    return samples > 0 ? sum_abs_acceleration_m_s2 / static_cast<double>(samples) : 0.0;
  }
};

}  // namespace ehagp
