#pragma once
// p.validate() must refuse p with a FieldError naming `field`, its message mentioning `mentioned`
// (what is allowed).

#include <gtest/gtest.h>

#include <string>

#include "ehagp/common/field_error.hpp"
#include "ehagp/control/controller_params.hpp"

namespace ehagp::test {

inline void expect_refused(const ControllerParams& p, const std::string& field, const std::string& mentioned) {
  try {
    p.validate();
    FAIL() << field << " accepted";
  } catch (const FieldError& e) {
    EXPECT_EQ(e.field(), field);
    EXPECT_NE(std::string(e.what()).find(mentioned), std::string::npos) << e.what();
  }
}

}  // namespace ehagp::test
