// Each hardware protection trips on a real session on loopback (issue 23 item
// 3, issue 24 items 2-4, 10, 14, 18): `ehagp rig-sim` and examples/rig_loop as
// two processes over UDP, or one of them against the test playing the other
// side. The oracle is rig-sim's rig.csv, the voltage the simulated valve got
// per tick: after a trip at sample k the command answering k is 0 V, applied
// from tick k+1 (one period), and every later row is 0 V; a tick whose command
// was late (missed > 0, a stalled vCPU) may still hold the previous voltage.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "../integration/cli_process.hpp"  // test::wait_cli
#include "ehagp/rig/datagram.hpp"
#include "ehagp/rig/realtime.hpp"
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

const std::string kCli = EHAGP_CLI_PATH;
const std::string kRigLoop = EHAGP_RIG_LOOP_PATH;

struct Session {
  fs::path dir;
  int sim_code = -1;
  int loop_code = -1;
  std::string sim_err, loop_err, latency;
  RigLog log;
};

// rig-sim (--duration, --watchdog 100) and rig_loop (--timeout 200) with extra arguments each.
Session run_session(const std::string& name, double duration, const std::vector<std::string>& sim_args,
                    const std::vector<std::string>& loop_args) {
  Session s;
  s.dir = fresh_dir(name);
  const std::string at = free_endpoint();
  std::vector<std::string> sim{kCli, "rig-sim", "--listen", at, "--duration", std::to_string(duration), "--watchdog",
                               "100", "--out", (s.dir / "sim").string()};
  sim.insert(sim.end(), sim_args.begin(), sim_args.end());
  std::vector<std::string> loop{kRigLoop, "--connect", at, "--timeout", "200", "--out", (s.dir / "loop").string()};
  loop.insert(loop.end(), loop_args.begin(), loop_args.end());
  const pid_t sim_pid = spawn(sim, s.dir / "sim.out", s.dir / "sim.err");
  const pid_t loop_pid = spawn(loop, s.dir / "loop.out", s.dir / "loop.err");
  s.sim_code = test::wait_cli(sim_pid, std::chrono::seconds(60));
  s.loop_code = test::wait_cli(loop_pid, std::chrono::seconds(20));
  s.sim_err = read_text(s.dir / "sim.err");
  s.loop_err = read_text(s.dir / "loop.err");
  s.latency = read_text(s.dir / "loop" / "latency.md");
  s.log = read_rig_log(s.dir / "sim" / "rig.csv");
  return s;
}

// The valve at 0 V from tick k+1 on (the command answering sample k), up to a late command at k+1.
void expect_zero_after(const RigLog& log, std::size_t k) {
  for (std::size_t j = k + 1; j < log.t.size(); ++j) {
    if (j == k + 1 && log.missed[j] > 0) continue;
    EXPECT_EQ(log.u[j], 0.0) << "tick " << j << " (t = " << log.t[j] << " s), trip at tick " << k;
  }
}

void expect_stopped_with_zero_volts(const Session& s) {
  EXPECT_EQ(s.sim_code, 0) << s.sim_err;
  EXPECT_NE(s.sim_err.find("the controller ended the session"), std::string::npos) << s.sim_err;
  EXPECT_NE(s.sim_err.find("(its last command 0 V)"), std::string::npos) << s.sim_err;
  EXPECT_TRUE(fs::exists(s.dir / "loop" / "log.csv"));
  EXPECT_FALSE(fs::exists(s.dir / "loop" / "log.csv.partial"));
}

TEST(RigProtection, LeavingTheStrokeStopsTheSessionWithZeroVoltsWithinOnePeriod) {
  // The reference rises from 0 to 0.4 m; a 1 cm window is left after about 1.5 s.
  const Session s = run_session("stroke", 4, {}, {"--stroke", "0.01", "--soft-zone", "0"});
  EXPECT_EQ(s.loop_code, 5) << s.loop_err;  // docs/rig.md: stroke
  EXPECT_NE(s.loop_err.find("stroke: |y| = "), std::string::npos) << s.loop_err;
  EXPECT_NE(s.latency.find("tripped: stroke"), std::string::npos) << s.latency;
  expect_stopped_with_zero_volts(s);
  std::size_t k = 0;
  while (k < s.log.y.size() && std::abs(s.log.y[k]) <= 0.01) ++k;
  ASSERT_LT(k, s.log.y.size()) << "the stroke was never left";
  EXPECT_GT(k, 50U);
  expect_zero_after(s.log, k);
  if (!::testing::Test::HasFailure()) fs::remove_all(s.dir);
}

TEST(RigProtection, TheSoftStopHoldsThePistonInsideTheWindow) {
  // The same reference against a 3 cm window whose last 2 cm ramp outward
  // commands down: the piston stops short of the edge (the valve's dead zone
  // closes it before 0 V), no trip, while the reference goes on to 7 cm.
  const Session s = run_session("soft", 5, {}, {"--stroke", "0.03", "--soft-zone", "0.02"});
  EXPECT_EQ(s.loop_code, 0) << s.loop_err;
  EXPECT_EQ(s.sim_code, 0) << s.sim_err;
  double y_max = 0.0;
  for (const double y : s.log.y) y_max = std::max(y_max, std::abs(y));
  EXPECT_LT(y_max, 0.03);
  EXPECT_GT(y_max, 0.01) << "never reached the soft zone";
  EXPECT_NE(s.latency.find("tripped: none"), std::string::npos) << s.latency;
  EXPECT_EQ(s.latency.find("soft stop 0,"), std::string::npos) << s.latency;
  if (!::testing::Test::HasFailure()) fs::remove_all(s.dir);
}

TEST(RigProtection, ANanFromTheSensorStopsTheSessionWithZeroVoltsWithinOnePeriod) {
  const Session s = run_session("nan", 3, {"--sensor-fault", "nan", "--fault-at", "1"}, {});
  EXPECT_EQ(s.loop_code, 6) << s.loop_err;  // non-finite-measurement
  EXPECT_NE(s.loop_err.find("non-finite-measurement: y = nan"), std::string::npos) << s.loop_err;
  expect_stopped_with_zero_volts(s);
  std::size_t k = 0;
  while (k < s.log.y.size() && !std::isnan(s.log.y[k])) ++k;
  ASSERT_EQ(k, 100U);  // t = 1 s at 100 Hz
  EXPECT_NE(s.log.u[k], 0.0);  // the controller was running
  expect_zero_after(s.log, k);
  if (!::testing::Test::HasFailure()) fs::remove_all(s.dir);
}

TEST(RigProtection, AFrozenSensorIsStaleAndStopsTheSessionWithZeroVoltsWithinOnePeriod) {
  const Session s = run_session("stale", 3, {"--sensor-fault", "stale", "--fault-at", "1"}, {});
  EXPECT_EQ(s.loop_code, 7) << s.loop_err;  // stale-measurement
  EXPECT_NE(s.loop_err.find("stale-measurement"), std::string::npos) << s.loop_err;
  expect_stopped_with_zero_volts(s);
  // Sample 100 is the last fresh one; 101 repeats its time: the trip.
  ASSERT_GT(s.log.t.size(), 101U);
  expect_zero_after(s.log, 101);
  if (!::testing::Test::HasFailure()) fs::remove_all(s.dir);
}

TEST(RigProtection, TheSlewLimitBoundsEveryStepOfTheValveVoltage) {
  // 2 V/s at 100 Hz: at most 0.02 V from one tick to the next (the tuned
  // controller's own steps reach about 0.08 V in the first 3 s).
  const Session s = run_session("slew", 3, {}, {"--slew", "2"});
  EXPECT_EQ(s.loop_code, 0) << s.loop_err;
  EXPECT_EQ(s.sim_code, 0) << s.sim_err;
  std::size_t binding = 0;
  for (std::size_t k = 1; k < s.log.u.size(); ++k) {
    if (s.log.missed[k] > 0 || s.log.missed[k - 1] > 0) continue;  // a late command skips one
    const double step = std::abs(s.log.u[k] - s.log.u[k - 1]);
    EXPECT_LE(step, 0.02 + 1e-12) << "tick " << k;
    if (step > 0.01999) ++binding;
  }
  EXPECT_GT(binding, 3U) << "the limit never acted";
  EXPECT_EQ(s.latency.find("slew limited 0 "), std::string::npos) << s.latency;
  if (!::testing::Test::HasFailure()) fs::remove_all(s.dir);
}

// The amplifier's range: --u-max, or the scenario's controller.u_max_V when lower.
struct Amplifier {
  std::vector<std::string> args;
  double clamp_V;
};

class RigSimAmplifier : public ::testing::TestWithParam<Amplifier> {};

// The test plays the controller against rig-sim: clamped commands, future
// sequences, a NaN, a stranger; rig-sim's own protection acts on each.
TEST_P(RigSimAmplifier, ClampsIgnoresFutureAndForeignCommandsAndFaultsOnNan) {
  const double clamp = GetParam().clamp_V;
  const fs::path dir = fresh_dir("rigsim");
  const std::string at = free_endpoint();
  std::vector<std::string> args{kCli, "rig-sim", "--listen", at, "--duration", "2", "--watchdog", "100", "--out",
                                (dir / "sim").string()};
  args.insert(args.end(), GetParam().args.begin(), GetParam().args.end());
  const pid_t sim = spawn(args, dir / "sim.out", dir / "sim.err");
  sockaddr_in any{};
  any.sin_family = AF_INET;
  any.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const rig::UdpSocket me(any);
  const rig::UdpSocket stranger(any);
  const sockaddr_in rig_at = rig::parse_endpoint(at, "rig");
  constexpr std::uint64_t kNonce = 0x5EED5EED5EED5EEDULL;
  rig::Received r;
  for (int i = 0; i < 100 && r.status != rig::Received::Status::kDatagram; ++i) {
    me.send_to(rig::Datagram{rig::DatagramType::kHello, kNonce, 0, 0.0, 0.0}, rig_at);
    r = me.receive_until(rig::now_ns() + 100'000'000);
  }
  ASSERT_EQ(r.status, rig::Received::Status::kDatagram) << read_text(dir / "sim.err");
  // A second controller's hello does not take the session over.
  stranger.send_to(rig::Datagram{rig::DatagramType::kHello, 7, 0, 0.0, 0.0}, rig_at);
  for (;;) {
    if (r.status == rig::Received::Status::kDatagram) {
      const rig::Datagram& d = r.datagram;
      if (d.type == rig::DatagramType::kStop) break;
      EXPECT_EQ(d.session, kNonce);
      const std::uint64_t k = d.sequence;
      const double u = k < 20 ? 50.0 : (k == 50 ? std::numeric_limits<double>::quiet_NaN() : 1.0);
      if (k == 10) {  // future sequences, also with the session's nonce
        me.send_to(rig::Datagram{rig::DatagramType::kCommand, kNonce, k + 10, d.time_s, 7.77}, rig_at);
        me.send_to(rig::Datagram{rig::DatagramType::kCommand, kNonce, ~0ULL, d.time_s, 7.77}, rig_at);
      }
      if (k == 30) {  // a stranger: command with the right sequence, a stop, with and without a nonce
        for (const std::uint64_t n : {std::uint64_t{0}, std::uint64_t{7}, kNonce}) {
          stranger.send_to(rig::Datagram{rig::DatagramType::kCommand, n, k, d.time_s, 9.25}, rig_at);
          stranger.send_to(rig::Datagram{rig::DatagramType::kStop, n, k, d.time_s, 0.0}, rig_at);
        }
      }
      me.send_to(rig::Datagram{rig::DatagramType::kCommand, kNonce, k, d.time_s, u}, rig_at);
    }
    r = me.receive_until(rig::now_ns() + 2'000'000'000);
    if (r.status == rig::Received::Status::kTimeout) break;
  }
  EXPECT_EQ(test::wait_cli(sim, std::chrono::seconds(30)), 8) << read_text(dir / "sim.err");  // non-finite-command
  const std::string err = read_text(dir / "sim.err");
  EXPECT_NE(err.find("fault: non-finite-command: u = nan at t = 0.5"), std::string::npos) << err;
  EXPECT_NE(err.find(" 2 future,"), std::string::npos) << err;
  EXPECT_NE(err.find(" 7 foreign,"), std::string::npos) << err;  // the hello, 3 commands, 3 stops
  const RigLog log = read_rig_log(dir / "sim" / "rig.csv");
  ASSERT_EQ(log.t.size(), 201U) << "a stranger's stop ended the session";
  for (std::size_t k = 0; k < log.u.size(); ++k) {
    EXPECT_NE(log.u[k], 7.77) << "tick " << k << ": a future command was applied";
    EXPECT_NE(log.u[k], 9.25) << "tick " << k << ": a stranger's command was applied";
    EXPECT_LE(std::abs(log.u[k]), clamp) << "tick " << k;
    if (k >= 2 && k <= 20 && log.missed[k] == 0) EXPECT_EQ(log.u[k], clamp) << "tick " << k << ": 50 V clamped";
    if (k > 51 || (k == 51 && log.missed[k] == 0)) EXPECT_EQ(log.u[k], 0.0) << "tick " << k << ": latched at 0 V";
  }
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

// Every way rig_loop can end sends 0 V and stop, and leaves log.csv finalized.
class RigLoopSignal : public ::testing::TestWithParam<int> {};

TEST_P(RigLoopSignal, EndsTheSessionWithZeroVoltsAndAFinishedLog) {
  const int sig = GetParam();
  const fs::path dir = fresh_dir("signal" + std::to_string(sig));
  const std::string at = free_endpoint();
  const pid_t sim = spawn({kCli, "rig-sim", "--listen", at, "--duration", "10", "--watchdog", "100", "--out",
                           (dir / "sim").string()},
                          dir / "sim.out", dir / "sim.err");
  const pid_t loop = spawn({kRigLoop, "--connect", at, "--timeout", "200", "--out", (dir / "loop").string()},
                           dir / "loop.out", dir / "loop.err");
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  kill(loop, sig);
  EXPECT_EQ(test::wait_cli(loop, std::chrono::seconds(10)), 130) << read_text(dir / "loop.err");
  Session s;
  s.dir = dir;
  s.sim_code = test::wait_cli(sim, std::chrono::seconds(30));
  s.sim_err = read_text(dir / "sim.err");
  expect_stopped_with_zero_volts(s);
  EXPECT_NE(read_text(dir / "loop" / "latency.md").find("ended: interrupted"), std::string::npos);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(RigProtection, RigSimAmplifier,
                         ::testing::Values(Amplifier{{"--u-max", "5"}, 5.0},
                                           Amplifier{{"--set", "controller.u_max_V=4"}, 4.0}));

INSTANTIATE_TEST_SUITE_P(HupTermInt, RigLoopSignal, ::testing::Values(SIGHUP, SIGTERM, SIGINT));

TEST(RigLoopExit, ALogWriteErrorEndsTheSessionWithZeroVoltsAndSaysTheLogIsLost) {
  const fs::path dir = fresh_dir("full");
  const std::string at = free_endpoint();
  const pid_t sim = spawn({kCli, "rig-sim", "--listen", at, "--duration", "10", "--watchdog", "100", "--out",
                           (dir / "sim").string()},
                          dir / "sim.out", dir / "sim.err");
  // log.csv rows are about 250 bytes: 40 kB is full after about 1.5 s.
  const pid_t loop = spawn({kRigLoop, "--connect", at, "--timeout", "200", "--out", (dir / "loop").string()},
                           dir / "loop.out", dir / "loop.err", 40'000);
  EXPECT_EQ(test::wait_cli(loop, std::chrono::seconds(20)), 1);
  const std::string loop_err = read_text(dir / "loop.err");
  EXPECT_NE(loop_err.find("failure: "), std::string::npos) << loop_err;
  EXPECT_NE(loop_err.find("log.csv not written"), std::string::npos) << loop_err;
  Session s;
  s.dir = dir;
  s.sim_code = test::wait_cli(sim, std::chrono::seconds(30));
  s.sim_err = read_text(dir / "sim.err");
  EXPECT_EQ(s.sim_code, 0) << s.sim_err;
  EXPECT_NE(s.sim_err.find("the controller ended the session"), std::string::npos) << s.sim_err;
  EXPECT_NE(s.sim_err.find("(its last command 0 V)"), std::string::npos) << s.sim_err;
  EXPECT_FALSE(fs::exists(dir / "loop" / "log.csv.partial")) << "a partial log left behind";
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

TEST(RigLoopExit, AWaitThatWouldOverflowIsRefusedNamingTheRange) {
  const fs::path dir = fresh_dir("wait");
  for (const std::string w : {"1e10", "inf", "1e300"}) {
    for (const bool sim : {false, true}) {
      const std::vector<std::string> args =
          sim ? std::vector<std::string>{kCli, "rig-sim", "--listen", "127.0.0.1:5600", "--wait", w, "--out",
                                         (dir / "sim").string()}
              : std::vector<std::string>{kRigLoop, "--connect", "127.0.0.1:5600", "--wait", w, "--out",
                                         (dir / "loop").string()};
      const pid_t pid = spawn(args, dir / "out", dir / "err");
      EXPECT_EQ(test::wait_cli(pid, std::chrono::seconds(10)), 2) << args[1] << " --wait " << w;
      const std::string err = read_text(dir / "err");
      EXPECT_NE(err.find("(0, 1e6] s"), std::string::npos) << err;
    }
  }
  fs::remove_all(dir);
}

// The test plays the rig: one duplicate sample (stale) and nothing lost; the
// report's stdout is /dev/full.
TEST(RigLoopExit, StaleSamplesDoNotWrapTheLostCounterAndAStdoutErrorIsReported) {
  const fs::path dir = fresh_dir("fakerig");
  sockaddr_in any{};
  any.sin_family = AF_INET;
  any.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const rig::UdpSocket rig_sock(any);
  const pid_t loop = spawn({kRigLoop, "--connect", rig::endpoint_text(rig_sock.local_address()), "--out",
                            (dir / "loop").string()},
                           "/dev/full", dir / "loop.err");
  rig::Received hello;
  while (hello.status != rig::Received::Status::kDatagram || hello.datagram.type != rig::DatagramType::kHello) {
    hello = rig_sock.receive_until(rig::now_ns() + 5'000'000'000);
    ASSERT_NE(hello.status, rig::Received::Status::kTimeout) << read_text(dir / "loop.err");
  }
  const std::uint64_t nonce = hello.datagram.session;
  const auto sample = [&](std::uint64_t k) {
    rig_sock.send_to(rig::Datagram{rig::DatagramType::kMeasurement, nonce, k, 0.01 * static_cast<double>(k), 0.0},
                     hello.from);
  };
  for (std::uint64_t k = 0; k < 30; ++k) {
    sample(k);
    if (k == 6) sample(5);  // a duplicate of an answered sample
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  rig_sock.send_to(rig::Datagram{rig::DatagramType::kStop, nonce, 30, 0.3, 0.0}, hello.from);
  EXPECT_EQ(test::wait_cli(loop, std::chrono::seconds(10)), 1);
  const std::string err = read_text(dir / "loop.err");
  EXPECT_NE(err.find("writing the report to standard output failed"), std::string::npos) << err;
  const std::string report = read_text(dir / "loop" / "latency.md");
  EXPECT_NE(report.find("ticks 30,"), std::string::npos) << report;
  EXPECT_NE(report.find("lost 0,"), std::string::npos) << report;
  EXPECT_NE(report.find("stale 1,"), std::string::npos) << report;
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace ehagp
