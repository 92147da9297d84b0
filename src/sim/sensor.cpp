#include "ehagp/sim/sensor.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "ehagp/common/field_error.hpp"
#include "ehagp/common/validate.hpp"

namespace ehagp {

void SensorParams::validate() const {
  require_non_negative("sensor.noise_std_m", noise_std_m);
  require_non_negative("sensor.quantization_m", quantization_m);
  if (delay_ticks < 0 || delay_ticks > 1000) {
    throw FieldError("sensor.delay_ticks", std::to_string(delay_ticks), "a whole number of controller ticks in [0, 1000]");
  }
  require_non_negative("sensor.nonlinearity_amplitude_m", nonlinearity_amplitude_m);
  require_positive("sensor.nonlinearity_stroke_m", nonlinearity_stroke_m);
}

PositionSensor::PositionSensor(const SensorParams& params, int samples_per_tick) : params_(params), rng_(params.seed) {
  params_.validate();
  if (samples_per_tick < 1) throw std::invalid_argument("PositionSensor: samples_per_tick must be >= 1");
  delay_line_.assign(static_cast<std::size_t>(params_.delay_ticks) * static_cast<std::size_t>(samples_per_tick), 0.0);
}

double PositionSensor::measure(double x) noexcept {
  double y = x;
  if (!delay_line_.empty()) {
    if (!delay_primed_) {  // before the delay has passed, the sensor reports the first position
      std::fill(delay_line_.begin(), delay_line_.end(), x);
      delay_primed_ = true;
    }
    y = delay_line_[delay_next_];
    delay_line_[delay_next_] = x;
    delay_next_ = (delay_next_ + 1) % delay_line_.size();
  }
  if (params_.nonlinearity_amplitude_m > 0.0) {
    y += params_.nonlinearity_amplitude_m * std::sin(2.0 * std::numbers::pi * y / params_.nonlinearity_stroke_m);
  }
  if (params_.noise_std_m > 0.0) y += params_.noise_std_m * rng_.normal();
  if (params_.quantization_m > 0.0) y = params_.quantization_m * std::round(y / params_.quantization_m);
  return y;
}

}  // namespace ehagp
