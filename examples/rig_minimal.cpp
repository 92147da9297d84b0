// The README's "Using the controller on a rig" as a whole program: the controller
// with its defaults (the tuned values that work), a 100 Hz loop on absolute times,
// and two functions that stand for the rig's I/O (replace them with yours).
// Links ehagp::control only. Run: rig_minimal [TICKS]  (default 100 ticks = 1 s)

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "ehagp/control/controller.hpp"

namespace {

// The rig's I/O. Here: the actuator at rest and a valve that ignores its command.
double read_position_m() { return 0.0; }
void apply_valve_voltage(double /*u_V*/) {}

}  // namespace

int main(int argc, char** argv) {
  long ticks = 100;
  if (argc > 1) {
    char* end = nullptr;
    ticks = std::strtol(argv[1], &end, 10);
    if (argc > 2 || *end != '\0' || ticks < 1 || ticks > 8'640'000) {
      std::fprintf(stderr, "usage: rig_minimal [TICKS]: TICKS must be an integer in [1, 8640000] (one day at 100 Hz)\n");
      return 2;
    }
  }

  ehagp::SmcController controller(ehagp::ControllerParams{}, ehagp::TrajectoryParams{}, 0.01);  // allocates here, once
  const auto start = std::chrono::steady_clock::now();
  long jitter_ticks = 0;
  double u = 0.0;
  for (long k = 0; k < ticks; ++k) {
    std::this_thread::sleep_until(start + std::chrono::microseconds(10'000 * k));
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // every 10 ms:
    const ehagp::ControlOutput out = controller.step({t, read_position_m()});  // no allocation, no exception
    apply_valve_voltage(out.u);
    if ((out.flags & ehagp::kFlagJitter) != 0U) ++jitter_ticks;
    u = out.u;
  }
  std::printf("rig_minimal: %ld ticks at %g Hz, %ld with a period outside (1 +- %g) Tc, last u = %.6g V\n", ticks,
              1.0 / controller.control_period_s(), jitter_ticks, ehagp::kJitterTolerance, u);
  return 0;
}
