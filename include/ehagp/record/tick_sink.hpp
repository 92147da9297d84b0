#pragma once
// Where the closed loop sends each tick's row the moment it is made: the log
// file, the metrics, a record in memory. Streaming rows is what lets a run of
// any length use constant memory and keep every finished tick when stopped.

#include <algorithm>
#include <cstddef>
#include <vector>

#include "ehagp/record/tick_record.hpp"

namespace ehagp {

class TickSink {
 public:
  virtual ~TickSink() = default;
  virtual void on_tick(const TickRecord& row) = 0;
};

// Keeps every row in memory (tests, benchmarks, short runs). Reserves room for
// the expected rows up to ~4 million (0.7 GB); a longer run grows the vector
// and should stream to a file instead.
class TickRecorder final : public TickSink {
 public:
  TickRecorder(std::vector<TickRecord>& rows, std::size_t expected_rows) : rows_(rows) {
    constexpr std::size_t kMaxReservedRows = std::size_t{1} << 22;
    rows_.reserve(std::min(expected_rows, kMaxReservedRows));
  }
  void on_tick(const TickRecord& row) override { rows_.push_back(row); }

 private:
  std::vector<TickRecord>& rows_;
};

// Sends each row to two sinks, first a then b.
class TickTee final : public TickSink {
 public:
  TickTee(TickSink& a, TickSink& b) : a_(a), b_(b) {}
  void on_tick(const TickRecord& row) override {
    a_.on_tick(row);
    b_.on_tick(row);
  }

 private:
  TickSink& a_;
  TickSink& b_;
};

}  // namespace ehagp
