#include "ehagp/common/field_error.hpp"

#include <utility>

namespace ehagp {

FieldError::FieldError(std::string field, std::string value, std::string allowed)
    : FieldError(field, value, allowed, field + " = " + value + " is not allowed: it must be " + allowed) {}

FieldError::FieldError(std::string field, std::string value, std::string allowed, const std::string& message)
    : std::invalid_argument(message), field_(std::move(field)), value_(std::move(value)), allowed_(std::move(allowed)) {}

}  // namespace ehagp
