#include "ehagp/common/field_error.hpp"

#include <utility>

namespace ehagp {
namespace {

std::string not_allowed(const std::string& field, const std::string& value, const std::string& allowed) {
  return field + " = " + value + " is not allowed: it must be " + allowed;
}

}  // namespace

// The base class is built first, from the arguments before they are moved into the members.
FieldError::FieldError(std::string field, std::string value, std::string allowed)
    : std::invalid_argument(not_allowed(field, value, allowed)),
      field_(std::move(field)),
      value_(std::move(value)),
      allowed_(std::move(allowed)) {}

FieldError::FieldError(std::string field, std::string value, std::string allowed, const std::string& message)
    : std::invalid_argument(message), field_(std::move(field)), value_(std::move(value)), allowed_(std::move(allowed)) {}

}  // namespace ehagp
