#include "ehagp/rig/realtime.hpp"

#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

namespace ehagp::rig {
namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000;

}  // namespace

std::int64_t now_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * kNsPerS + ts.tv_nsec;
}

void sleep_until_ns(std::int64_t t_ns) noexcept {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(t_ns / kNsPerS);
  ts.tv_nsec = static_cast<long>(t_ns % kNsPerS);
  clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
}

std::int64_t seconds_to_ns(double s) noexcept {
  constexpr double kLimitS = 9.2e9;  // about 292 years: int64 nanoseconds hold 9.22e9 s
  if (std::isnan(s)) return 0;
  return static_cast<std::int64_t>(std::llround(std::clamp(s, -kLimitS, kLimitS) * 1e9));
}

std::string lock_memory() {
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) return {};
  return std::string("mlockall failed: ") + std::strerror(errno);
}

std::string use_fifo_scheduler(int priority) {
  sched_param p{};
  p.sched_priority = priority;
  const int rc = sched_setscheduler(0, SCHED_FIFO, &p);
  if (rc == 0) return {};
  return std::string("SCHED_FIFO priority ") + std::to_string(priority) + " not permitted (" + std::strerror(errno) +
         "; needs CAP_SYS_NICE or an RLIMIT_RTPRIO, docs/rig.md)";
}

}  // namespace ehagp::rig
