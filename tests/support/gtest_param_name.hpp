#pragma once
// The GoogleTest name of a parameterized case named by a scenario (or any
// name with '-'): gtest names allow only [A-Za-z0-9_], so '-' becomes '_'.
// Use: INSTANTIATE_TEST_SUITE_P(P, T, Values(...), test::ParamName{});

#include <string>

namespace ehagp::test {

struct ParamName {
  template <class ParamInfo>
  std::string operator()(const ParamInfo& info) const {
    std::string name = info.param;
    for (char& c : name) {
      if (c == '-') c = '_';
    }
    return name;
  }
};

}  // namespace ehagp::test
