#pragma once
// Parameter checks shared by every piece's validate(): each throws FieldError
// (a std::invalid_argument) naming the field, the value and what is allowed.

#include <string_view>

namespace ehagp {

void require_finite(std::string_view field, double value);
void require_positive(std::string_view field, double value);      // finite and > 0
void require_non_negative(std::string_view field, double value);  // finite and >= 0
void require_in_range(std::string_view field, double value, double lo, double hi);  // [lo, hi]
void require_less(std::string_view lo_field, double lo, std::string_view hi_field, double hi);

}  // namespace ehagp
