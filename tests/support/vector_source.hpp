#pragma once
// A VoltageSource over samples held in memory (tests of the open-loop replay).

#include <utility>
#include <vector>

#include "ehagp/sim/open_loop.hpp"

namespace ehagp::test {

class VectorSource final : public VoltageSource {
 public:
  explicit VectorSource(std::vector<VoltageSample> samples) : samples_(std::move(samples)) {}
  bool next(VoltageSample& out) override {
    if (i_ >= samples_.size()) return false;
    out = samples_[i_++];
    return true;
  }

 private:
  std::vector<VoltageSample> samples_;
  std::size_t i_ = 0;
};

}  // namespace ehagp::test
