// rig_loop: the controller process of a rig (docs/rig.md). It talks to a rig,
// or to `ehagp rig-sim`, over UDP: receive y -> SmcController::step() -> send
// u, once per control period, on an absolute-time schedule
// (clock_nanosleep(TIMER_ABSTIME)), with locked memory and SCHED_FIFO when
// permitted, every command through the hardware protection
// (ehagp/rig/protection.hpp: +-10 V, the stroke window and its soft stop, the
// slew limit, non-finite and stale samples). It writes DIR/log.csv (the schema
// of `ehagp run`; the true-state columns are empty: a rig does not know them),
// DIR/timing.csv (one row per tick) and DIR/latency.md (p50/p99/p99.9/max and
// how the session ended).
//
// Usage: rig_loop --connect A.B.C.D:PORT [--out DIR] [--duration S] [--rate HZ]
//                 [--controller smc-gp|smc] [--timeout N] [--deadline F] [--priority P] [--wait S]
//                 [--u-max V] [--stroke M] [--soft-zone M] [--slew V/S]
// Exit: 0 the session ended (duration, or the rig said stop), 1 a run-time
// failure, 2 bad command line, 4..8 a protection stopped the session
// (session.hpp: 4 the rig stopped answering, 5 stroke, 6 non-finite y, 7 stale
// y, 8 non-finite u), 130 SIGINT, SIGTERM or SIGHUP. On every exit after the
// start (an exception and a log write error too), the last datagrams sent are a
// 0 V command and a stop.

#include <atomic>
#include <charconv>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "ehagp/control/controller.hpp"
#include "ehagp/record/atomic_file.hpp"
#include "ehagp/record/csv_writer.hpp"
#include "ehagp/record/log_csv_writer.hpp"
#include "ehagp/rig/controller_link.hpp"
#include "ehagp/rig/latency_stats.hpp"
#include "ehagp/rig/protection.hpp"
#include "ehagp/rig/realtime.hpp"
#include "ehagp/rig/udp_socket.hpp"

namespace {

using ehagp::rig::ControllerLink;
using ehagp::rig::Datagram;
using ehagp::rig::DatagramType;
using ehagp::rig::Received;
using ehagp::rig::TripReason;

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
  ehagp::rig::ProtectionParams protection;  // --u-max, --stroke, --soft-zone, --slew
};

double parse_number(const std::string& option, const std::string& text) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) {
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
    else if (arg == "--u-max") o.protection.u_max_V = parse_number(arg, value);
    else if (arg == "--stroke") o.protection.stroke_m = parse_number(arg, value);
    else if (arg == "--soft-zone") o.protection.soft_zone_m = parse_number(arg, value);
    else if (arg == "--slew") o.protection.slew_V_per_s = parse_number(arg, value);
    else throw std::invalid_argument("unknown option " + arg);
  }
  if (o.connect.empty()) throw std::invalid_argument("--connect A.B.C.D:PORT is required");
  if (!(o.duration_s > 0.0)) throw std::invalid_argument("--duration must be > 0 s");
  if (!(o.rate_hz >= 1.0 && o.rate_hz <= 1e5)) throw std::invalid_argument("--rate must be in [1, 1e5] Hz");
  if (o.controller != "smc-gp" && o.controller != "smc") {
    throw std::invalid_argument("--controller = \"" + o.controller + "\": allowed are smc-gp, smc");
  }
  if (!(o.deadline > 0.0 && o.deadline < 1.0)) throw std::invalid_argument("--deadline must be in (0, 1) periods");
  if (!(o.wait_s > 0.0 && o.wait_s <= ehagp::rig::kMaxWaitS)) {
    throw std::invalid_argument("--wait = " + std::to_string(o.wait_s) + ": allowed is (0, 1e6] s");
  }
  o.protection.validate();  // names --u-max etc. by their field: u_max_V, stroke_m, soft_zone_m, slew_V_per_s
  return o;
}

// The library's defaults are the cobem2019-tuned controller (controller.hpp);
// it saturates where the protection clamps, so it knows the u it applied.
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
  std::uint64_t answered = 0;   // measurements stepped on and answered
  std::uint64_t lost = 0;       // sequence numbers skipped (never received)
  std::uint64_t late = 0;       // arrived after the deadline of its tick (still answered)
  std::uint64_t stale = 0;      // older than one answered: dropped
  std::uint64_t resyncs = 0;    // the schedule moved to follow a late rig
  std::uint64_t deadline_misses = 0;
};

void write_timing(const std::string& dir, const std::vector<TickTiming>& rows) {
  ehagp::CsvWriter f(dir + "/timing.csv", {"sequence", "t", "wake_late_us", "compute_us", "latency_us",
                                           "deadline_miss", "late"});
  for (const TickTiming& r : rows) {
    f.row({static_cast<double>(r.sequence), r.t, r.wake_late_us, r.compute_us, r.latency_us,
           r.deadline_miss ? 1.0 : 0.0, r.late ? 1.0 : 0.0});
  }
  f.commit();
}

std::string report(const std::vector<TickTiming>& rows, const Counters& c, const ControllerLink& link,
                   const ehagp::rig::Protection& protection, const std::string& realtime, const std::string& ended) {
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
       ", lost " + std::to_string(c.lost) + ", late " + std::to_string(c.late) + ", stale " + std::to_string(c.stale) +
       ", resyncs " + std::to_string(c.resyncs) + ", malformed " + std::to_string(link.malformed()) + ", foreign " +
       std::to_string(link.foreign()) + "; " + realtime + "\n";
  s += "protection: clamped " + std::to_string(protection.clamped()) + ", soft stop " +
       std::to_string(protection.soft_stopped()) + ", slew limited " + std::to_string(protection.slewed()) +
       " commands; tripped: " + protection.describe() + "\n";
  s += "ended: " + ended + "\n";
  return s;
}

// One session, from the first measurement to the end of the loop; returns the
// exit code and says why it ended. Throws on a log write error: the caller
// ends the session (0 V, stop) whatever happens here.
struct Session {
  const Options& o;
  ControllerLink& link;
  ehagp::rig::Protection& protection;
  ehagp::LogCsvWriter& log;
  std::vector<TickTiming>& timing;
  Counters c;
  std::uint64_t last_sequence = 0;  // of the last sample answered (or the first one received)
  double t_last = 0.0;
  std::string ended;

  int run(const Received& first) {
    const double tc = 1.0 / o.rate_hz;
    ehagp::SmcController controller(controller_params(o.controller, o.protection.u_max_V), ehagp::TrajectoryParams{},
                                    tc);
    const std::int64_t tc_ns = ehagp::rig::seconds_to_ns(tc);
    const std::int64_t deadline_ns = ehagp::rig::seconds_to_ns(o.deadline * tc);
    const std::uint64_t first_sequence = first.datagram.sequence;
    last_sequence = first_sequence;
    const double t_first = first.datagram.time_s;
    t_last = t_first;
    // Tick time of sequence q: the first measurement's arrival plus (q - first)
    // periods; moved when a sample arrives more than half a period off it.
    std::int64_t origin_ns = first.arrived_ns;
    const auto tick_ns = [&](std::uint64_t q) {
      return origin_ns + static_cast<std::int64_t>(q - first_sequence) * tc_ns;
    };
    const std::int64_t timeout_ns = static_cast<std::int64_t>(o.timeout_periods) * tc_ns;
    std::uint64_t expected = first_sequence;
    Received pending = first;
    bool malformed_reported = false;
    for (;;) {
      const std::int64_t due = tick_ns(expected);
      ehagp::rig::sleep_until_ns(due);
      const std::int64_t woke = ehagp::rig::now_ns();
      if (g_stop.load()) {
        ended = "interrupted (a signal): valve commanded to 0 V";
        return kExitInterrupted;
      }
      // The next measurement, in order (none is skipped), waited for up to --timeout periods.
      const std::int64_t give_up_ns = std::max(due, woke) + timeout_ns;
      bool got = pending.status == Received::Status::kDatagram;
      bool rig_stopped = false;
      while (!got && !g_stop.load()) {
        pending = link.receive_until(give_up_ns);
        if (link.malformed() > 0 && !malformed_reported) {
          malformed_reported = true;
          std::cerr << "rig_loop: ignoring a malformed datagram: " << decode_error_name(link.first_malformed()) << "\n";
        }
        if (pending.status == Received::Status::kTimeout) break;
        if (pending.status != Received::Status::kDatagram) continue;
        const Datagram& d = pending.datagram;
        if (d.type == DatagramType::kStop) {
          rig_stopped = true;
          break;
        }
        if (d.sequence < expected) {
          ++c.stale;  // older than one already answered (reordered): dropped
          continue;
        }
        got = true;
      }
      if (g_stop.load()) continue;  // handled at the top
      if (rig_stopped) {
        ended = "the rig ended the session at t = " + std::to_string(t_last) + " s";
        return kExitOk;
      }
      if (!got || pending.datagram.sequence - expected > static_cast<std::uint64_t>(o.timeout_periods)) {
        const std::string what = got ? "a sequence jump of " + std::to_string(pending.datagram.sequence - expected) +
                                           " samples (more than --timeout)"
                                     : "no measurement for " + std::to_string(o.timeout_periods) + " periods";
        protection.trip(TripReason::kPeerLost, t_last, 0.0);
        ended = "peer-lost: " + what + " from " + o.connect + ": stopping, valve commanded to 0 V";
        return protection.exit_code();
      }
      const Datagram y = pending.datagram;
      const std::int64_t arrived_ns = pending.arrived_ns;
      pending = Received{};
      if (c.answered > 0) c.lost += y.sequence - expected;  // at most --timeout each (checked above)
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
      last_sequence = y.sequence;
      expected = y.sequence + 1;

      const std::int64_t before = ehagp::rig::now_ns();
      double u = 0.0;
      ehagp::ControlOutput out;
      const bool stepped = protection.check_measurement(y.time_s, y.value) == TripReason::kNone;
      if (stepped) {
        out = controller.step(ehagp::TickInput{y.time_s, y.value});
        u = protection.limit_command(out.u);  // 0 V if out.u is not finite (and tripped)
      }
      const std::int64_t after = ehagp::rig::now_ns();
      link.send_command(y.sequence, y.time_s, u);  // 0 V when a protection tripped on this sample
      const std::int64_t sent = ehagp::rig::now_ns();
      ++c.answered;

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
      if (stepped) {  // also the tick whose u tripped the protection: every step is logged
        ehagp::TickRecord rec;
        rec.t = y.time_s;
        rec.x.setConstant(std::numeric_limits<double>::quiet_NaN());
        rec.control = out;
        rec.control.u = u;  // what the valve got
        rec.d_true = std::numeric_limits<double>::quiet_NaN();
        rec.flags = out.flags;
        log.on_tick(rec);
      }
      if (protection.tripped()) {
        ended = protection.describe() + ": valve commanded to 0 V";
        return protection.exit_code();
      }
      t_last = y.time_s;
      if (y.time_s - t_first >= o.duration_s) {
        ended = "--duration elapsed at t = " + std::to_string(t_last) + " s";
        return kExitOk;
      }
    }
  }
};

std::string realtime_settings(int priority) {
  std::string realtime = "mlockall ok";
  if (const std::string why = ehagp::rig::lock_memory(); !why.empty()) {
    std::cerr << "rig_loop: warning: " << why << "\n";
    realtime = why;
  }
  if (const std::string why = ehagp::rig::use_fifo_scheduler(priority); !why.empty()) {
    std::cerr << "rig_loop: warning: " << why << "; running at normal priority\n";
    realtime += ", SCHED_FIFO not permitted";
  } else {
    realtime += ", SCHED_FIFO " + std::to_string(priority);
  }
  return realtime;
}

int run(const Options& o) {
  const sockaddr_in rig = ehagp::rig::parse_endpoint(o.connect, "--connect");
  const double tc = 1.0 / o.rate_hz;
  ehagp::rig::Protection protection(o.protection, tc);
  std::filesystem::create_directories(o.out);
  ehagp::LogCsvWriter log(o.out + "/log.csv");
  std::vector<TickTiming> timing;  // one row a tick, for the report; reserved for up to an hour
  const double expected_ticks = std::min(o.duration_s, 3600.0) * o.rate_hz + 16.0;
  timing.reserve(static_cast<std::size_t>(expected_ticks));
  const std::string realtime = realtime_settings(o.priority);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGHUP, on_signal);

  ControllerLink link(rig);
  Received first;
  switch (link.start(o.wait_s, g_stop, first)) {
    case ControllerLink::Start::kStarted: break;
    case ControllerLink::Start::kInterrupted: return kExitInterrupted;
    case ControllerLink::Start::kTimeout:
      std::cerr << "rig_loop: no measurement from " << o.connect << " within " << o.wait_s << " s\n";
      return ehagp::rig::kExitPeerLost;
  }
  std::cerr << "rig_loop: " << o.controller << " at " << o.rate_hz << " Hz, rig " << o.connect << "\n";

  Session session{o, link, protection, log, timing, {}, 0, 0.0, {}};
  int code = kExitOk;
  try {
    code = session.run(first);
  } catch (const std::exception& e) {  // a log write error, an allocation failure
    session.ended = std::string("failure: ") + e.what() + ": valve commanded to 0 V";
    code = kExitFailure;
  }
  link.end_session(session.last_sequence, session.t_last);  // every path: 0 V, then stop
  std::cerr << "rig_loop: " << session.ended << "\n";
  bool written = true;
  const auto finish = [&](const char* what, const auto& write) {
    try {
      write();
    } catch (const std::exception& e) {
      std::cerr << "rig_loop: " << what << " not written: " << e.what() << "\n";
      written = false;
    }
  };
  finish("log.csv", [&] { log.commit(); });
  finish("timing.csv", [&] { write_timing(o.out, timing); });
  const std::string text = report(timing, session.c, link, protection, realtime, session.ended);
  finish("latency.md", [&] { ehagp::write_file_atomically(o.out + "/latency.md", text); });
  std::cout << text << std::flush;
  if (!std::cout) {
    std::cerr << "rig_loop: writing the report to standard output failed\n";
    written = false;
  }
  if (written) std::cerr << "rig_loop: wrote " << o.out << "/log.csv, timing.csv, latency.md\n";
  return code == kExitOk && !written ? kExitFailure : code;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  try {
    o = parse(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "rig_loop: " << e.what() << "\nusage: rig_loop --connect A.B.C.D:PORT [--out DIR] [--duration S] "
              << "[--rate HZ] [--controller smc-gp|smc] [--timeout N] [--deadline F] [--priority P] [--wait S] "
                 "[--u-max V] [--stroke M] [--soft-zone M] [--slew V/S]\n";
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
