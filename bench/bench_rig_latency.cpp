// Latency of SmcController::step() as a rig calls it (issue 14): the rig API
// (no oracle), the default (tuned) parameters with GP windows 10, 20, 50, 100,
// TICKS ticks each (default 1e7), every tick timed on its own with steady_clock.
// The positions are those of a recorded 90 s closed-loop run of cobem2019-tuned,
// replayed cyclically with the time running on, so every window sees the same
// realistic signal whether or not it would keep the loop stable.
// Prints one markdown row per window: median, p99, p99.9, p99.99, max (ns), the
// ticks over 10 us and 100 us, the same for pairs of clock reads with nothing between
// (the machine's own interruptions), and the load average.
// Run: build/release/bin/bench_rig_latency [TICKS]   (a small program, not Google Benchmark)

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "ehagp/control/controller.hpp"
#include "ehagp/scenario/run_scenario.hpp"
#include "ehagp/scenario/scenario.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// Latencies in 1 ns bins below 1 ms and 1 us bins from 1 ms to 10 s; the maximum exactly.
class Histogram {
 public:
  void add(std::int64_t ns) {
    max_ = std::max(max_, ns);
    ++count_;
    ++bins_[bin_of(std::max<std::int64_t>(ns, 0))];
  }
  // The smallest bin's lower edge with more than a fraction q of the ticks at or below it, ns.
  std::int64_t quantile(double q) const {
    const auto rank = static_cast<std::uint64_t>(q * static_cast<double>(count_));
    std::uint64_t seen = 0;
    for (std::size_t i = 0; i < bins_.size(); ++i) {
      seen += bins_[i];
      if (seen > rank) return edge_of(i);
    }
    return max_;
  }
  std::uint64_t above(std::int64_t ns) const {
    std::uint64_t n = 0;
    for (std::size_t i = bin_of(ns) + 1; i < bins_.size(); ++i) n += bins_[i];
    return n;
  }
  std::int64_t max() const { return max_; }

 private:
  static constexpr std::int64_t kFine = 1'000'000;     // ns in 1 ns bins
  static constexpr std::int64_t kCoarse = 10'000'000;  // 1 us bins after them (to 10 s)
  static std::size_t bin_of(std::int64_t ns) {
    if (ns < kFine) return static_cast<std::size_t>(ns);
    return static_cast<std::size_t>(kFine + std::min((ns - kFine) / 1000, kCoarse - 1));
  }
  static std::int64_t edge_of(std::size_t bin) {
    const auto b = static_cast<std::int64_t>(bin);
    return b < kFine ? b : kFine + (b - kFine) * 1000;
  }
  std::vector<std::uint64_t> bins_ = std::vector<std::uint64_t>(static_cast<std::size_t>(kFine + kCoarse));
  std::uint64_t count_ = 0;
  std::int64_t max_ = 0;
};

std::int64_t ns_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(b - a).count();
}

std::string load_average() {
  std::ifstream f("/proc/loadavg");
  std::string one, five, fifteen;
  f >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

}  // namespace

int main(int argc, char** argv) {
  long long ticks = 10'000'000;
  if (argc > 1) {
    char* end = nullptr;
    ticks = std::strtoll(argv[1], &end, 10);
    if (argc > 2 || *end != '\0' || ticks < 1000 || ticks > 1'000'000'000) {
      std::fprintf(stderr, "usage: bench_rig_latency [TICKS]: TICKS must be an integer in [1000, 1e9]\n");
      return 2;
    }
  }
  const ehagp::Scenario s = ehagp::builtin_scenario("cobem2019-tuned");
  std::vector<double> y;
  for (const ehagp::TickRecord& r : ehagp::run_scenario(s).record.ticks) y.push_back(r.x[0]);
  y.pop_back();  // x(90 s) = x(0): one period of the replay is 9000 ticks
  const double tc = s.simulation.control_period_s();

  // The clock's own cost and the machine's interruptions: TICKS pairs of reads with nothing between.
  Histogram clock_cost;
  for (long long i = 0; i < ticks; ++i) {
    const auto a = Clock::now();
    clock_cost.add(ns_between(a, Clock::now()));
  }

  std::printf("ticks per window: %lld; load average at start: %s; clock read pair: median %lld ns\n\n", ticks,
              load_average().c_str(), static_cast<long long>(clock_cost.quantile(0.5)));
  std::printf("| compensator, GP window N | median (ns) | p99 (ns) | p99.9 (ns) | p99.99 (ns) | max (ns) | ticks > 10 us | ticks > 100 us |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  const auto row = [](const std::string& name, const Histogram& h) {
    std::printf("| %s | %lld | %lld | %lld | %lld | %lld | %llu | %llu |\n", name.c_str(),
                static_cast<long long>(h.quantile(0.5)), static_cast<long long>(h.quantile(0.99)),
                static_cast<long long>(h.quantile(0.999)), static_cast<long long>(h.quantile(0.9999)),
                static_cast<long long>(h.max()), static_cast<unsigned long long>(h.above(10'000)),
                static_cast<unsigned long long>(h.above(100'000)));
    std::fflush(stdout);
  };
  row("clock reads only (no step)", clock_cost);
  // window 0: plain SMC (no GP), the floor the GP's cost adds to.
  for (const std::size_t window : {std::size_t{0}, std::size_t{10}, std::size_t{20}, std::size_t{50}, std::size_t{100}}) {
    ehagp::ControllerParams p;  // the defaults a rig gets
    if (window == 0) {
      p.kind = "smc";
    } else {
      p.gp.window = window;
    }
    ehagp::SmcController c(p, s.trajectory, tc);
    Histogram h;
    double checksum = 0.0;
    for (long long k = 0; k < ticks; ++k) {
      const ehagp::TickInput in{static_cast<double>(k) * tc, y[static_cast<std::size_t>(k) % y.size()]};
      const auto t0 = Clock::now();
      const ehagp::ControlOutput out = c.step(in);
      const auto t1 = Clock::now();
      checksum += out.u;
      h.add(ns_between(t0, t1));
    }
    row(window == 0 ? std::string("none (plain SMC)") : "gp, N = " + std::to_string(window), h);
    if (!std::isfinite(checksum)) std::printf("(a non-finite u in the run above)\n");
  }
  std::printf("\nload average at end: %s\n", load_average().c_str());
  return 0;
}
