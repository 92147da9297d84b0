#pragma once
// x_d and the derivatives the controller needs: x_d'' for the sliding variable
// (eq. 10), x_d''' for the control law (eq. 12).

namespace ehagp {

struct ReferenceSample {
  double position = 0.0;      // x_d, m
  double velocity = 0.0;      // x_d', m/s
  double acceleration = 0.0;  // x_d'', m/s^2
  double jerk = 0.0;          // x_d''', m/s^3
};

}  // namespace ehagp
