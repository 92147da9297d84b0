#pragma once
// Errors the user must fix in what they gave the program (the CLI exits with 2).

#include <stdexcept>

namespace ehagp {

// A scenario file or --set override that is malformed, unknown or out of range.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An input data file (e.g. a voltage CSV) that is malformed.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ehagp
