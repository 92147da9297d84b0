// rig_loop: the controller process of a rig (docs/rig.md). It talks to a rig,
// or to `ehagp rig-sim`, over UDP: receive y -> SmcController::step() -> send
// u, once per control period, on an absolute-time schedule
// (clock_nanosleep(TIMER_ABSTIME)), with locked memory and SCHED_FIFO when
// permitted. It writes DIR/log.csv (the schema of `ehagp run`; the true-state
// columns are empty: a rig does not know them), DIR/timing.csv (one row per
// tick) and DIR/latency.md (p50/p99/p99.9/max).
//
// Usage: rig_loop --connect A.B.C.D:PORT [--out DIR] [--duration S] [--rate HZ]
//                 [--controller smc-gp|smc] [--timeout N] [--deadline F] [--priority P] [--wait S]
//                 [--u-max V]
// Exit: 0 the session ended (duration, or the rig said stop), 1 a run-time
// failure, 2 bad command line, 4 the rig stopped answering for N periods,
// 130 Ctrl-C. On every exit after the start, the last command sent is 0 V.

#include <atomic>
#include <charconv>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "ehagp/control/controller.hpp"
#include "ehagp/io/run_output.hpp"
#include "ehagp/rig/latency_stats.hpp"
#include "ehagp/rig/realtime.hpp"
#include "ehagp/rig/session.hpp"
#include "ehagp/rig/udp_socket.hpp"

namespace {

using ehagp::rig::Datagram;
using ehagp::rig::DatagramType;
using ehagp::rig::Received;

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;
constexpr int kExitInterrupted = 130;

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int /*signal*/) { g_stop.store(true); }

struct Options {
  std::string connect;
  std::string out = "out/rig-loop";
  double duration_s = std::numeric_limits<double>::infinity();  // until the rig stops
  double rate_hz = 100.0;
  std::string controller = "smc-gp";
  int timeout_periods = 50;  // the rig is lost after this many periods without a measurement
  double deadline = 0.5;  // fraction of the period after the tick time by which u must be sent
  int priority = 80;
  double wait_s = 30.0;
  double u_max_V = 0.0;  // |u| <= u_max_V (controller.u_max_V); 0 = off, as in the scenario
};

double parse_number(const std::string& option, const std::string& text) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) {
    throw std::invalid_argument(option + " = \"" + text + "\" is not a number");
  }
  return v;
}

// A whole number in [lo, hi].
int parse_count(const std::string& option, const std::string& text, int lo, int hi) {
  const double v = parse_number(option, text);
  if (v != std::floor(v) || v < lo || v > hi) {
    throw std::invalid_argument(option + " = " + text + ": allowed is a whole number in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "]");
  }
  return static_cast<int>(v);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i + 1 >= argc) throw std::invalid_argument(arg + ": missing value (or unknown option)");
    const std::string value = argv[++i];
    if (arg == "--connect") o.connect = value;
    else if (arg == "--out") o.out = value;
    else if (arg == "--duration") o.duration_s = parse_number(arg, value);
    else if (arg == "--rate") o.rate_hz = parse_number(arg, value);
    else if (arg == "--controller") o.controller = value;
    else if (arg == "--timeout") o.timeout_periods = parse_count(arg, value, 1, 1'000'000);
    else if (arg == "--deadline") o.deadline = parse_number(arg, value);
    else if (arg == "--priority") o.priority = parse_count(arg, value, 1, 99);
    else if (arg == "--wait") o.wait_s = parse_number(arg, value);
    else if (arg == "--u-max") o.u_max_V = parse_number(arg, value);
    else throw std::invalid_argument("unknown option " + arg);
  }
  if (o.connect.empty()) throw std::invalid_argument("--connect A.B.C.D:PORT is required");
  if (!(o.duration_s > 0.0)) throw std::invalid_argument("--duration must be > 0 s");
  if (!(o.rate_hz >= 1.0 && o.rate_hz <= 1e5)) throw std::invalid_argument("--rate must be in [1, 1e5] Hz");
  if (o.controller != "smc-gp" && o.controller != "smc") {
    throw std::invalid_argument("--controller = \"" + o.controller + "\": allowed are smc-gp, smc");
  }
  if (!(o.deadline > 0.0 && o.deadline < 1.0)) throw std::invalid_argument("--deadline must be in (0, 1) periods");
  if (!(o.wait_s > 0.0)) throw std::invalid_argument("--wait must be > 0 s");
  if (o.u_max_V < 0.0) throw std::invalid_argument("--u-max must be >= 0 V (0 = no saturation)");
  return o;
}

// The library's defaults are the cobem2019-tuned controller (controller.hpp).
ehagp::ControllerParams controller_params(const std::string& name, double u_max_V) {
  ehagp::ControllerParams p;
  p.kind = name;
  p.smc.u_max_V = u_max_V;
  return p;
}

struct TickTiming {
  std::uint64_t sequence = 0;
  double t = 0.0;
  double wake_late_us = 0.0;  // how late the loop woke after its tick time
  double compute_us = 0.0;    // step()
  double latency_us = 0.0;    // y arrived (kernel time stamp) -> u sent
  bool deadline_miss = false;
  bool late = false;          // y arrived after its tick's deadline
};

struct Counters {
  std::uint64_t received = 0;
  std::uint64_t late = 0;       // arrived after the deadline of its tick (still answered)
  std::uint64_t stale = 0;      // older than one answered: dropped
  std::uint64_t resyncs = 0;    // the schedule moved to follow a late rig
  std::uint64_t malformed = 0;
  std::uint64_t deadline_misses = 0;
  std::uint64_t first_sequence = 0;
  std::uint64_t last_sequence = 0;
  std::uint64_t lost() const { return received == 0 ? 0 : last_sequence - first_sequence + 1 - received; }
};

void write_timing(const std::string& dir, const std::vector<TickTiming>& rows) {
  std::ofstream f(dir + "/timing.csv");
  f << "sequence,t,wake_late_us,compute_us,latency_us,deadline_miss,late\n";
  for (const TickTiming& r : rows) {
    f << r.sequence << ',' << r.t << ',' << r.wake_late_us << ',' << r.compute_us << ',' << r.latency_us << ','
      << (r.deadline_miss ? 1 : 0) << ',' << (r.late ? 1 : 0) << '\n';
  }
  if (!f) throw std::runtime_error(dir + "/timing.csv: write failed");
}

std::string report(const std::vector<TickTiming>& rows, const Counters& c, const std::string& realtime) {
  std::vector<double> latency;
  std::vector<double> compute;
  std::vector<double> wake;
  for (const TickTiming& r : rows) {
    latency.push_back(r.latency_us);
    compute.push_back(r.compute_us);
    wake.push_back(r.wake_late_us);
  }
  std::string s = "| per tick (us) | p50 | p99 | p99.9 | max |\n|---|---:|---:|---:|---:|\n";
  const auto line = [&](const char* name, std::vector<double> v) {
    const ehagp::rig::Percentiles p = ehagp::rig::percentiles(std::move(v));
    char buf[160];
    std::snprintf(buf, sizeof buf, "| %s | %.1f | %.1f | %.1f | %.1f |\n", name, p.p50, p.p99, p.p999, p.max);
    s += buf;
  };
  line("receive-to-send latency", latency);
  line("compute (step)", compute);
  line("wake-up lateness", wake);
  s += "\nticks " + std::to_string(rows.size()) + ", deadline misses " + std::to_string(c.deadline_misses) +
       ", lost " + std::to_string(c.lost()) + ", late " + std::to_string(c.late) + ", stale " + std::to_string(c.stale) + ", resyncs " +
       std::to_string(c.resyncs) + ", malformed " +
       std::to_string(c.malformed) + "; " + realtime + "\n";
  return s;
}

// Commands 0 V and says stop; the rig also goes to 0 V on its own watchdog.
void end_session(const ehagp::rig::UdpSocket& sock, const sockaddr_in& rig, std::uint64_t sequence, double t) {
  sock.send_to(Datagram{DatagramType::kCommand, sequence, t, 0.0}, rig);
  sock.send_to(Datagram{DatagramType::kStop, sequence, t, 0.0}, rig);
}

int run(const Options& o) {
  const sockaddr_in rig = ehagp::rig::parse_endpoint(o.connect, "--connect");
  const double tc = 1.0 / o.rate_hz;
  ehagp::SmcController controller(controller_params(o.controller, o.u_max_V), ehagp::TrajectoryParams{}, tc);
  std::filesystem::create_directories(o.out);
  ehagp::LogCsvWriter log(o.out + "/log.csv");
  std::vector<TickTiming> timing;  // one row a tick, for the report; reserved for up to an hour
  const double expected_ticks = std::min(o.duration_s, 3600.0) * o.rate_hz + 16.0;
  timing.reserve(static_cast<std::size_t>(expected_ticks));

  std::string realtime = "mlockall ok";
  if (const std::string why = ehagp::rig::lock_memory(); !why.empty()) {
    std::cerr << "rig_loop: warning: " << why << "\n";
    realtime = why;
  }
  if (const std::string why = ehagp::rig::use_fifo_scheduler(o.priority); !why.empty()) {
    std::cerr << "rig_loop: warning: " << why << "; running at normal priority\n";
    realtime += ", SCHED_FIFO not permitted";
  } else {
    realtime += ", SCHED_FIFO " + std::to_string(o.priority);
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  sockaddr_in any{};
  any.sin_family = AF_INET;
  const ehagp::rig::UdpSocket sock(any);
  const std::int64_t tc_ns = ehagp::rig::seconds_to_ns(tc);
  const std::int64_t deadline_ns = ehagp::rig::seconds_to_ns(o.deadline * tc);

  // Hello until the first measurement (the rig may start after us).
  const std::int64_t give_up = ehagp::rig::now_ns() + ehagp::rig::seconds_to_ns(o.wait_s);
  Received first;
  while (first.status != Received::Status::kDatagram || first.datagram.type != DatagramType::kMeasurement) {
    if (g_stop.load()) return kExitInterrupted;
    if (ehagp::rig::now_ns() > give_up) {
      std::cerr << "rig_loop: no measurement from " << o.connect << " within " << o.wait_s << " s\n";
      return ehagp::rig::kExitPeerLost;
    }
    sock.send_to(Datagram{DatagramType::kHello, 0, 0.0, 0.0}, rig);
    first = sock.receive_until(ehagp::rig::now_ns() + 200'000'000);
  }
  std::cerr << "rig_loop: " << o.controller << " at " << o.rate_hz << " Hz, rig " << o.connect << "\n";

  Counters c;
  c.first_sequence = first.datagram.sequence;
  c.last_sequence = first.datagram.sequence;
  const double t_first = first.datagram.time_s;
  // Tick time of sequence q: the first measurement's arrival plus (q - first)
  // periods; moved when a sample arrives more than half a period off it.
  std::int64_t origin_ns = first.arrived_ns;
  const auto tick_ns = [&](std::uint64_t q) {
    return origin_ns + static_cast<std::int64_t>(q - c.first_sequence) * tc_ns;
  };
  const std::int64_t timeout_ns = static_cast<std::int64_t>(o.timeout_periods) * tc_ns;
  std::uint64_t expected = c.first_sequence;
  Received pending = first;
  int code = kExitOk;
  double t_last = t_first;
  for (;;) {
    const std::int64_t due = tick_ns(expected);
    ehagp::rig::sleep_until_ns(due);
    const std::int64_t woke = ehagp::rig::now_ns();
    if (g_stop.load()) {
      std::cerr << "rig_loop: interrupted: valve commanded to 0 V\n";
      code = kExitInterrupted;
      break;
    }
    // The next measurement, in order (none is skipped), waited for up to --timeout periods.
    const std::int64_t give_up_ns = std::max(due, woke) + timeout_ns;
    bool got = pending.status == Received::Status::kDatagram;
    bool rig_stopped = false;
    while (!got && !g_stop.load()) {
      pending = sock.receive_until(give_up_ns);
      if (pending.status == Received::Status::kTimeout) break;
      if (pending.status == Received::Status::kMalformed) {
        if (c.malformed++ == 0) std::cerr << "rig_loop: ignoring a malformed datagram: " << decode_error_name(pending.error) << "\n";
        continue;
      }
      if (pending.status != Received::Status::kDatagram) continue;
      const Datagram& d = pending.datagram;
      if (d.type == DatagramType::kStop) {
        rig_stopped = true;
        break;
      }
      if (d.type != DatagramType::kMeasurement) continue;
      if (d.sequence < expected) {
        ++c.received;
        ++c.stale;  // older than one already answered (reordered): dropped
        continue;
      }
      got = true;
    }
    if (g_stop.load()) continue;  // handled at the top
    if (rig_stopped) {
      std::cerr << "rig_loop: the rig ended the session at t = " << t_last << " s\n";
      break;
    }
    if (!got) {
      std::cerr << "rig_loop: no measurement from " << o.connect << " for " << o.timeout_periods
                << " periods: stopping, valve commanded to 0 V\n";
      code = ehagp::rig::kExitPeerLost;
      break;
    }
    const Datagram y = pending.datagram;
    const std::int64_t arrived_ns = pending.arrived_ns;
    pending = Received{};
    ++c.received;
    c.last_sequence = y.sequence;
    // Follow the rig's clock: a sample arriving half a period off its tick time
    // (a stalled rig or VM) moves the schedule; our own late wake-ups do not,
    // as the arrival time is the kernel's.
    const std::int64_t phase_ns = arrived_ns - tick_ns(y.sequence);
    const bool late = phase_ns > deadline_ns;  // the datagram itself came after its tick's deadline
    if (late) ++c.late;
    if (phase_ns > tc_ns / 2 || phase_ns < -tc_ns / 2) {
      origin_ns += phase_ns;
      ++c.resyncs;
    }

    const std::int64_t before = ehagp::rig::now_ns();
    const ehagp::ControlOutput out = controller.step(ehagp::TickInput{y.time_s, y.value});
    const std::int64_t after = ehagp::rig::now_ns();
    sock.send_to(Datagram{DatagramType::kCommand, y.sequence, y.time_s, out.u}, rig);
    const std::int64_t sent = ehagp::rig::now_ns();

    TickTiming row;
    row.sequence = y.sequence;
    row.t = y.time_s;
    row.wake_late_us = static_cast<double>(woke - due) * 1e-3;
    row.compute_us = static_cast<double>(after - before) * 1e-3;
    row.latency_us = static_cast<double>(sent - arrived_ns) * 1e-3;
    row.late = late;
    row.deadline_miss = sent > tick_ns(y.sequence) + deadline_ns;
    if (row.deadline_miss) ++c.deadline_misses;
    timing.push_back(row);
    ehagp::TickRecord rec;
    rec.t = y.time_s;
    rec.x.setConstant(std::numeric_limits<double>::quiet_NaN());
    rec.control = out;
    rec.d_true = std::numeric_limits<double>::quiet_NaN();
    rec.flags = out.flags;
    log.on_tick(rec);
    t_last = y.time_s;
    expected = y.sequence + 1;
    if (y.time_s - t_first >= o.duration_s) break;
  }
  end_session(sock, rig, expected, t_last);
  log.commit();
  write_timing(o.out, timing);
  const std::string text = report(timing, c, realtime);
  std::ofstream(o.out + "/latency.md") << text;
  std::cout << text;
  std::cerr << "rig_loop: wrote " << o.out << "/log.csv, timing.csv, latency.md\n";
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  try {
    o = parse(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "rig_loop: " << e.what() << "\nusage: rig_loop --connect A.B.C.D:PORT [--out DIR] [--duration S] "
              << "[--rate HZ] [--controller smc-gp|smc] [--timeout N] [--deadline F] [--priority P] [--wait S] "
                 "[--u-max V]\n";
    return kExitUsage;
  }
  try {
    return run(o);
  } catch (const std::invalid_argument& e) {
    std::cerr << "rig_loop: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "rig_loop: " << e.what() << "\n";
    return kExitFailure;
  }
}
