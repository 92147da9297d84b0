// `ehagp rig-sim`: the plant of a scenario run as a rig would run it, in real
// time behind a UDP port (docs/rig.md): RK4 at the scenario's sim rate paced by
// clock_nanosleep(TIMER_ABSTIME), the sensor model on the position it sends at
// the control rate, the newest received voltage held (zero-order hold, applied
// at the next control tick), and a watchdog that puts the valve at 0 V after N
// missed commands. Writes DIR/rig.csv: the true state and the u applied.

#include <cmath>
#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "ehagp/common/text.hpp"
#include "ehagp/io/atomic_file.hpp"
#include "ehagp/io/errors.hpp"
#include "ehagp/plant/eha_plant.hpp"
#include "ehagp/rig/realtime.hpp"
#include "ehagp/rig/session.hpp"
#include "ehagp/rig/udp_socket.hpp"
#include "ehagp/sim/plant_stepper.hpp"
#include "ehagp/sim/sensor.hpp"
#include "interrupt.hpp"
#include "scenario_options.hpp"

namespace ehagp::cli {
namespace {

using rig::Datagram;
using rig::DatagramType;
using rig::Received;

struct RigSimOptions {
  ScenarioOptions scenario;
  std::string listen;
  double duration_s = -1.0;  // < 0: the scenario's
  int watchdog = rig::kDefaultWatchdogPeriods;
  double wait_s = 30.0;
  std::string out = "out/rig-sim";
};

// What arrived from the controller since the last tick.
struct Inbox {
  bool have_command = false;
  std::uint64_t newest_sequence = 0;  // of the newest command
  double u = 0.0;                     // its voltage
  bool stopped = false;               // the controller sent stop
  std::uint64_t received = 0;         // commands, stale ones included
  std::uint64_t malformed = 0;
  std::uint64_t stale = 0;            // commands older than the one held
};

void drain(const rig::UdpSocket& sock, Inbox& in) {
  for (;;) {
    const Received r = sock.receive_until(0);
    if (r.status == Received::Status::kMalformed) {
      if (in.malformed++ == 0) std::cerr << "rig-sim: ignoring a malformed datagram: " << decode_error_name(r.error) << "\n";
      continue;
    }
    if (r.status != Received::Status::kDatagram) return;
    const Datagram& d = r.datagram;
    if (d.type == DatagramType::kStop) in.stopped = true;
    if (d.type != DatagramType::kCommand) continue;
    ++in.received;
    if (in.have_command && d.sequence <= in.newest_sequence) {
      ++in.stale;
      continue;
    }
    in.have_command = true;
    in.newest_sequence = d.sequence;
    in.u = d.value;
  }
}

// Waits for the controller's hello; returns false on timeout or Ctrl-C.
bool wait_for_hello(const rig::UdpSocket& sock, double wait_s, const std::atomic<bool>& stop, sockaddr_in& peer) {
  const std::int64_t deadline = rig::now_ns() + rig::seconds_to_ns(wait_s);
  while (!stop.load() && rig::now_ns() < deadline) {
    const Received r = sock.receive_until(deadline);
    if (r.status == Received::Status::kDatagram && r.datagram.type == DatagramType::kHello) {
      peer = r.from;
      return true;
    }
  }
  return false;
}

int rig_sim(const RigSimOptions& o) {
  Scenario s = o.scenario.resolve();
  if (o.duration_s >= 0.0) s.simulation.duration_s = o.duration_s;
  s.validate();
  if (o.watchdog < 1) throw ConfigError("--watchdog = " + std::to_string(o.watchdog) + ": it must be >= 1 (periods)");
  if (!(o.wait_s > 0.0)) throw ConfigError("--wait must be > 0 s");
  const sockaddr_in local = rig::parse_endpoint(o.listen, "--listen");

  const EhaPlant plant(s.plant);
  PlantStepper stepper(plant, s.simulation);
  PositionSensor sensor(s.sensor);
  const double tc = s.simulation.control_period_s();
  const double h = s.simulation.plant_step_s();
  const int m = s.simulation.substeps();
  const std::size_t ticks = s.simulation.tick_count();
  const auto& stop = install_interrupt_handler();

  const rig::UdpSocket sock(local);
  std::cerr << "rig-sim: " << s.name << " on " << rig::endpoint_text(sock.local_address()) << ", plant "
            << s.simulation.sim_rate_hz << " Hz, sensor " << s.simulation.control_rate_hz << " Hz, watchdog "
            << o.watchdog << " periods; waiting for a controller\n";
  std::filesystem::create_directories(o.out);
  AtomicFile log(o.out + "/rig.csv");  // removed again unless the session runs
  log.stream() << "t,x,xdot,xddot,y,u,missed,watchdog,late_us\n";
  sockaddr_in peer{};
  if (!wait_for_hello(sock, o.wait_s, stop, peer)) {
    std::cerr << "rig-sim: no controller said hello within " << o.wait_s << " s\n";
    return stop.load() ? kExitInterrupted : rig::kExitPeerLost;
  }
  std::cerr << "rig-sim: controller at " << rig::endpoint_text(peer) << "\n";
  if (const std::string why = rig::use_fifo_scheduler(50); !why.empty()) std::cerr << "rig-sim: warning: " << why << "\n";

  State x = State::Zero();
  PlantDiagnostics diag;
  Inbox inbox;
  int missed = 0;
  std::uint64_t missed_total = 0;
  bool watchdog = false;
  int code = kExitOk;
  const std::int64_t tc_ns = rig::seconds_to_ns(tc);
  const std::int64_t h_ns = rig::seconds_to_ns(h);
  std::int64_t origin_ns = rig::now_ns() + tc_ns;
  std::uint64_t pauses = 0;
  std::size_t k = 0;
  std::size_t rows = 0;
  for (; k < ticks; ++k) {
    std::int64_t tick_ns = origin_ns + static_cast<std::int64_t>(k) * tc_ns;
    rig::sleep_until_ns(tick_ns);
    const std::int64_t late_ns = rig::now_ns() - tick_ns;
    if (late_ns > tc_ns / 2) {
      // This process (or the VM) was stopped: the simulated plant pauses with
      // it rather than integrating a burst of periods without commands.
      origin_ns += late_ns;
      tick_ns += late_ns;
      ++pauses;
    }
    if (stop.load()) {
      code = kExitInterrupted;
      break;
    }
    drain(sock, inbox);
    if (inbox.stopped) {
      std::cerr << "rig-sim: the controller ended the session at t = " << static_cast<double>(k) * tc << " s: valve at 0 V\n";
      break;
    }
    // The command answering sample k-1 is due before tick k.
    if (k > 0) {
      if (inbox.have_command && inbox.newest_sequence + 1 == k) {
        missed = 0;
      } else {
        ++missed;
        ++missed_total;
      }
    }
    if (!watchdog && missed >= o.watchdog) {
      watchdog = true;
      code = rig::kExitPeerLost;
      std::cerr << "rig-sim: watchdog: no command for " << missed << " periods at t = " << static_cast<double>(k) * tc
                << " s: valve at 0 V (latched until the session ends)\n";
    }
    const double u = watchdog ? 0.0 : (inbox.have_command ? inbox.u : 0.0);
    const double t = static_cast<double>(k) * tc;
    const double y = sensor.measure(x[0]);
    sock.send_to(Datagram{DatagramType::kMeasurement, k, t, y}, peer);
    log.stream() << shortest_double(t) << ',' << shortest_double(x[0]) << ',' << shortest_double(x[1]) << ','
                 << shortest_double(x[2]) << ',' << shortest_double(y) << ',' << shortest_double(u) << ',' << missed
                 << ',' << (watchdog ? 1 : 0) << ',' << shortest_double(static_cast<double>(late_ns) * 1e-3) << '\n';
    ++rows;
    if (!x.allFinite() || std::abs(x[0]) > s.simulation.divergence.max_abs_position_m) {
      std::cerr << "rig-sim: the plant left its bounds at t = " << t << " s (|x| > divergence.max_abs_position_m)\n";
      code = kExitDiverged;
      break;
    }
    if (k + 1 == ticks) break;
    for (int j = 0; j < m; ++j) {
      rig::sleep_until_ns(tick_ns + j * h_ns);
      stepper.advance(x, t + j * h, h, u, diag);
    }
  }
  sock.send_to(Datagram{DatagramType::kStop, k, static_cast<double>(k) * tc, 0.0}, peer);
  log.commit();
  std::cerr << "rig-sim: " << rows << " measurements sent, " << inbox.received << " commands received, "
            << missed_total << " missed their tick, " << inbox.stale << " stale, " << inbox.malformed << " malformed, "
            << pauses << " pauses (late > half a period)" << (watchdog ? ", watchdog tripped" : "") << "; wrote " << o.out
            << "/rig.csv\n";
  return code;
}

}  // namespace

void add_rig_sim_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<RigSimOptions>();
  CLI::App* cmd = app.add_subcommand("rig-sim", "the plant in real time behind a UDP port, for a controller process");
  cmd->add_option("--listen", opts->listen, "A.B.C.D:PORT to receive commands on")->required();
  opts->scenario.add_to(*cmd, "cobem2019-tuned");
  cmd->add_option("--duration", opts->duration_s, "session length, s (default: the scenario's duration_s)");
  cmd->add_option("--watchdog", opts->watchdog, "missed commands in a row before the valve goes to 0 V")
      ->capture_default_str();
  cmd->add_option("--wait", opts->wait_s, "how long to wait for the controller's hello, s")->capture_default_str();
  cmd->add_option("--out", opts->out, "output folder: DIR/rig.csv")->capture_default_str();
  cmd->callback([opts, &action] { action = [opts] { return rig_sim(*opts); }; });
}

}  // namespace ehagp::cli
