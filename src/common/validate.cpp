#include "ehagp/common/validate.hpp"

#include <cmath>
#include <string>

#include "ehagp/common/field_error.hpp"
#include "ehagp/common/text.hpp"

namespace ehagp {
namespace {

[[noreturn]] void fail(std::string_view field, double value, std::string_view allowed) {
  throw FieldError(std::string(field), shortest_double(value), std::string(allowed));
}

}  // namespace

void require_finite(std::string_view field, double value) {
  if (!std::isfinite(value)) fail(field, value, "a finite number");
}

void require_positive(std::string_view field, double value) {
  if (!std::isfinite(value) || value <= 0.0) fail(field, value, "finite and > 0");
}

void require_non_negative(std::string_view field, double value) {
  if (!std::isfinite(value) || value < 0.0) fail(field, value, "finite and >= 0");
}

void require_in_range(std::string_view field, double value, double lo, double hi) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    fail(field, value, "finite and in [" + shortest_double(lo) + ", " + shortest_double(hi) + "]");
  }
}

void require_less(std::string_view lo_field, double lo, std::string_view hi_field, double hi) {
  if (!(lo < hi)) {
    const std::string allowed = "less than " + std::string(hi_field) + " = " + shortest_double(hi);
    throw FieldError(std::string(lo_field), shortest_double(lo), allowed,
                     std::string(lo_field) + " = " + shortest_double(lo) + " must be " + allowed);
  }
}

}  // namespace ehagp
