// Hardware-in-the-loop on loopback: `ehagp rig-sim` and examples/rig_loop as
// two real processes over real UDP sockets, in real time (docs/rig.md).
//
// The oracle is an offline run of the same scenario with the delay of the
// link modelled explicitly: rig-sim applies the command answering sample k at
// tick k+1 (zero-order hold at the control rate), so offline the controller
// steps on the sample of tick k and its u is held over [t_{k+1}, t_{k+2}),
// with 0 V over the first period. With every command on time the two runs
// are the same computation (equal to the last bit); the tolerance is the
// issue's 10% of the offline RMS, for the commands that miss their tick on a
// loaded machine (each is then held one more period). On this 2-core VM the
// vCPUs stop for ~100 ms under load (host CPU quota), which costs ~10 ticks
// each and moved the RMS by 0.1-0.3%. The watchdog (100 periods) and the
// loop's timeout (200) are far above such stalls: the session test checks the
// loop, the watchdog test below checks the watchdog.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include "ehagp/plant/eha_plant.hpp"
#include "ehagp/scenario/scenario.hpp"
#include "ehagp/sim/plant_stepper.hpp"
#include "ehagp/sim/sensor.hpp"
#include "../integration/cli_process.hpp"  // test::wait_cli
#include "rig_process.hpp"

namespace ehagp {
namespace {

using test::free_endpoint;
using test::fresh_dir;
using test::read_rig_log;
using test::read_text;
using test::RigLog;
using test::spawn;
namespace fs = std::filesystem;

// x_d of the cosine trajectory, written out from TrajectoryParams' comment.
double cosine_reference(const TrajectoryParams& p, double t) {
  return p.offset_m + p.amplitude_m * (1.0 - std::cos(2.0 * std::numbers::pi * t / p.period_s));
}

double rms_error(const std::vector<double>& t, const std::vector<double>& x, const TrajectoryParams& ref) {
  double sum = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) sum += std::pow(x[i] - cosine_reference(ref, t[i]), 2);
  return std::sqrt(sum / static_cast<double>(t.size()));
}

// The offline run with the link's one-tick delay (see the top of the file).
double offline_rms_with_one_tick_delay(const Scenario& s) {
  const EhaPlant plant(s.plant);
  PlantStepper stepper(plant, s.simulation);
  PositionSensor sensor(s.sensor);
  // rig_loop saturates at its protection's 10 V (and rig-sim's amplifier clamps there).
  ControllerParams params = s.controller;
  params.smc.u_max_V = 10.0;
  SmcController controller(params, s.trajectory, s.simulation.control_period_s());
  const double tc = s.simulation.control_period_s();
  PlantDiagnostics diag;
  State x = State::Zero();
  double u_held = 0.0;
  std::vector<double> t;
  std::vector<double> pos;
  for (std::size_t k = 0; k < s.simulation.tick_count(); ++k) {
    const double tk = static_cast<double>(k) * tc;
    t.push_back(tk);
    pos.push_back(x[0]);
    const double u = controller.step(TickInput{tk, sensor.measure(x[0])}).u;
    stepper.advance(x, tk, tc, std::clamp(u_held, -10.0, 10.0), diag);
    u_held = u;
  }
  return rms_error(t, pos, s.trajectory);
}

const std::string kCli = EHAGP_CLI_PATH;
const std::string kRigLoop = EHAGP_RIG_LOOP_PATH;

TEST(HilSession, TenSecondsOnLoopbackTrackLikeTheOfflineRunWithTheSameDelay) {
  const fs::path dir = fresh_dir("session");
  const std::string at = free_endpoint();
  const pid_t sim = spawn({kCli, "rig-sim", "--listen", at, "--scenario", "cobem2019-tuned", "--duration", "10",
                           "--watchdog", "100", "--out", (dir / "sim").string()},
                          dir / "sim.out", dir / "sim.err");
  const pid_t loop = spawn({kRigLoop, "--connect", at, "--timeout", "200", "--out", (dir / "loop").string()},
                           dir / "loop.out", dir / "loop.err");
  ASSERT_GT(sim, 0);
  ASSERT_GT(loop, 0);
  EXPECT_EQ(test::wait_cli(sim, std::chrono::seconds(60)), 0) << read_text(dir / "sim.err");
  EXPECT_EQ(test::wait_cli(loop, std::chrono::seconds(10)), 0) << read_text(dir / "loop.err");

  const RigLog log = read_rig_log(dir / "sim" / "rig.csv");
  ASSERT_EQ(log.t.size(), 1001U);
  Scenario s = builtin_scenario("cobem2019-tuned");
  s.simulation.duration_s = 10.0;
  const double hil = rms_error(log.t, log.x, s.trajectory);
  const double offline = offline_rms_with_one_tick_delay(s);
  std::cout << "HIL RMS e = " << hil * 1e3 << " mm, offline with one-tick delay " << offline * 1e3 << " mm\n";
  EXPECT_NEAR(hil, offline, 0.10 * offline);
  std::size_t missed_ticks = 0;
  for (const double m : log.missed) missed_ticks += m > 0 ? 1 : 0;
  if (missed_ticks == 0) EXPECT_DOUBLE_EQ(hil, offline) << "every command was on time: the same computation";

  // No datagram lost either way: every measurement reached the loop, and the
  // rig got a command for each one but the last (answered after rig-sim said stop).
  const std::string report = read_text(dir / "loop" / "latency.md");
  EXPECT_NE(report.find("ticks 1001,"), std::string::npos) << report;
  EXPECT_NE(report.find("lost 0,"), std::string::npos) << report;
  const std::string sim_err = read_text(dir / "sim.err");
  EXPECT_NE(sim_err.find("1001 measurements sent, 1000 commands received"), std::string::npos) << sim_err;
  std::cout << sim_err << read_text(dir / "loop.out");
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);  // kept for a look when it failed
}

TEST(HilSession, WatchdogPutsTheValveAtZeroWithinNPeriodsWhenTheControllerDies) {
  const fs::path dir = fresh_dir("watchdog");
  const std::string at = free_endpoint();
  // Above the ~100 ms (10-period) stops of this VM's vCPUs, so that only the kill trips it.
  constexpr int kWatchdog = 20;
  const pid_t sim = spawn({kCli, "rig-sim", "--listen", at, "--duration", "3", "--watchdog", std::to_string(kWatchdog),
                           "--out", (dir / "sim").string()},
                          dir / "sim.out", dir / "sim.err");
  const pid_t loop = spawn({kRigLoop, "--connect", at, "--out", (dir / "loop").string()}, dir / "loop.out",
                           dir / "loop.err");
  ASSERT_GT(sim, 0);
  ASSERT_GT(loop, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  kill(loop, SIGKILL);  // no stop datagram, no last 0 V: only the watchdog can close the valve
  EXPECT_EQ(test::wait_cli(loop, std::chrono::seconds(10)), 128 + SIGKILL);
  EXPECT_EQ(test::wait_cli(sim, std::chrono::seconds(60)), 4) << read_text(dir / "sim.err");  // rig::kExitPeerLost
  const std::string sim_err = read_text(dir / "sim.err");
  EXPECT_NE(sim_err.find("watchdog: no command for 20 periods"), std::string::npos) << sim_err;

  const RigLog log = read_rig_log(dir / "sim" / "rig.csv");
  ASSERT_EQ(log.t.size(), 301U);
  // The last tick whose command came on time, and the first tick at 0 V by the watchdog.
  std::size_t last_ok = 0;
  std::size_t tripped = 0;
  for (std::size_t k = 1; k < log.t.size(); ++k) {
    if (log.missed[k] == 0 && log.watchdog[k] == 0) last_ok = k;
    if (tripped == 0 && log.watchdog[k] == 1) tripped = k;
  }
  ASSERT_GT(last_ok, 50U) << "the controller never ran";
  ASSERT_GT(tripped, last_ok);
  EXPECT_EQ(tripped - last_ok, static_cast<std::size_t>(kWatchdog));
  EXPECT_NE(log.u[last_ok], 0.0);
  for (std::size_t k = tripped; k < log.t.size(); ++k) ASSERT_EQ(log.u[k], 0.0) << "t = " << log.t[k];
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);  // kept for a look when it failed
}

}  // namespace
}  // namespace ehagp
