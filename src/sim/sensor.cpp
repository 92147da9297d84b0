#include "ehagp/sim/sensor.hpp"

#include <cmath>

#include "ehagp/common/validate.hpp"

namespace ehagp {

void SensorParams::validate() const {
  require_non_negative("sensor.noise_std_m", noise_std_m);
  require_non_negative("sensor.quantization_m", quantization_m);
}

PositionSensor::PositionSensor(const SensorParams& params) : params_(params), rng_(params.seed) {
  params_.validate();
}

double PositionSensor::measure(double x) noexcept {
  double y = x;
  if (params_.noise_std_m > 0.0) y += params_.noise_std_m * rng_.normal();
  if (params_.quantization_m > 0.0) y = params_.quantization_m * std::round(y / params_.quantization_m);
  return y;
}

}  // namespace ehagp
