#pragma once
// The rate limit of the CLI's progress output (sweep, fit-gp, tune): a report
// goes through at most once per interval, and the final one always does.

#include <chrono>

namespace ehagp::cli {

class ProgressThrottle {
 public:
  using Clock = std::chrono::steady_clock;
  // last: when the previous report went out; the default (the clock's epoch)
  // lets the first report through at once, Clock::now() holds it for an interval.
  explicit ProgressThrottle(Clock::duration interval, Clock::time_point last = {}) : interval_(interval), last_(last) {}

  // True when a report is due now (always when final); records it as sent.
  bool due(bool final) {
    const Clock::time_point now = Clock::now();
    if (!final && now - last_ < interval_) return false;
    last_ = now;
    return true;
  }

 private:
  Clock::duration interval_;
  Clock::time_point last_;
};

}  // namespace ehagp::cli
