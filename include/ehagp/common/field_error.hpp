#pragma once
// The error of one bad field: which field, the value given and what is allowed,
// kept apart from the message so a caller (the TOML loader, the CLI) can locate
// the field or reword the error without reading the text back.

#include <stdexcept>
#include <string>

namespace ehagp {

class FieldError : public std::invalid_argument {
 public:
  // what() = "FIELD = VALUE is not allowed: it must be ALLOWED".
  FieldError(std::string field, std::string value, std::string allowed);
  // what() = message, for a rule across fields (e.g. "a must be less than b").
  FieldError(std::string field, std::string value, std::string allowed, const std::string& message);

  const std::string& field() const noexcept { return field_; }
  const std::string& value() const noexcept { return value_; }
  const std::string& allowed() const noexcept { return allowed_; }

 private:
  std::string field_;
  std::string value_;
  std::string allowed_;
};

}  // namespace ehagp
