// The controller of the installed package on the built-in plant model, in a loop
// written here: RK4 at 500 Hz (ehagp/integrate/rk4.hpp is header-only), the
// controller at 100 Hz with its default (tuned) parameters, the input held between
// ticks. Prints the tracking RMS over 10 s; exit 0 when it is below 5 mm (about
// 1 mm with the defaults; plain SMC gives 70 mm, the printed values diverge), else 1.
// Run: consumer [EXPECTED_RMS_M]: also exit 1 unless the RMS is within 1e-9 (relative) of
// EXPECTED_RMS_M (tests/package: the rms_error_m of `ehagp run --scenario cobem2019-tuned
// --set simulation.duration_s=10`, the same loop written independently in sim/).

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "ehagp/control/controller.hpp"
#include "ehagp/integrate/rk4.hpp"
#include "ehagp/plant/eha_plant.hpp"

int main(int argc, char** argv) {
  const ehagp::EhaPlant plant(ehagp::EhaParams{});
  const ehagp::TrajectoryParams trajectory;  // x_d = 0.2 [1 - cos(2 pi t / 30)] m
  const double tc = 0.01;
  const int steps_per_tick = 5;
  ehagp::SmcController controller(ehagp::ControllerParams{}, trajectory, tc);

  ehagp::State x = ehagp::State::Zero();
  double sum_sq = 0.0;
  const int ticks = 1000;
  for (int k = 0; k <= ticks; ++k) {
    const double t = k * tc;
    const ehagp::ControlOutput out = controller.step({t, x[0]});
    const double e = x[0] - out.ref.position;
    sum_sq += e * e;
    const double h = tc / steps_per_tick;
    for (int i = 0; i < steps_per_tick; ++i) {
      x = ehagp::rk4_step([&](double, const ehagp::State& s) { return plant.derivatives(s, out.u); }, t + i * h, x, h);
    }
    if (!x.allFinite()) {
      std::printf("consumer: the state became non-finite at t = %g s\n", t);
      return 1;
    }
  }
  const double rms = std::sqrt(sum_sq / (ticks + 1));
  std::printf("consumer: ehagp::control on the built-in plant, 10 s at 100 Hz: tracking RMS %.10e m\n", rms);
  if (argc > 1) {
    const double expected = std::strtod(argv[1], nullptr);
    if (!(std::abs(rms - expected) <= 1e-9 * expected)) {
      std::printf("consumer: expected RMS %.10e m, relative difference %.3e\n", expected, std::abs(rms - expected) / expected);
      return 1;
    }
    std::printf("consumer: equal to the expected %.10e m within 1e-9\n", expected);
  }
  return rms < 5e-3 ? 0 : 1;
}
