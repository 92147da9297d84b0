#pragma once
// Real-time helpers of the rig processes: one monotonic clock in nanoseconds,
// absolute-time sleeps (drift-free periodic loops), locked memory and the
// SCHED_FIFO scheduler. POSIX only; nothing allocates except the messages.

#include <cstdint>
#include <string>

namespace ehagp::rig {

// CLOCK_MONOTONIC in ns.
std::int64_t now_ns() noexcept;
// clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME) until t_ns; returns early on a
// signal (so a loop sees Ctrl-C within a period).
void sleep_until_ns(std::int64_t t_ns) noexcept;
// Seconds to ns, saturated at +-9.2e9 s (no overflow for 1e300 or inf; NaN is 0).
std::int64_t seconds_to_ns(double s) noexcept;

// mlockall(MCL_CURRENT | MCL_FUTURE): "" on success, else why not.
std::string lock_memory();
// SCHED_FIFO at priority (1..99) for the calling thread: "" on success, else why
// not (usually: no CAP_SYS_NICE and no RLIMIT_RTPRIO).
std::string use_fifo_scheduler(int priority);

}  // namespace ehagp::rig
