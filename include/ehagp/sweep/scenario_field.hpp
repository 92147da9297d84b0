#pragma once
// A scenario field looked up by "section.key" through scenario_fields.hpp, for
// checking axis keys and reading the base value of a relative random axis.

#include <optional>
#include <string>

#include "ehagp/scenario/scenario.hpp"

namespace ehagp {

enum class FieldType { kNumber, kInteger, kOther };

struct FieldInfo {
  FieldType type = FieldType::kOther;
  double value = 0.0;  // the current value of a number or integer field
  std::string doc;
};

std::optional<FieldInfo> find_scenario_field(const Scenario& scenario, const std::string& key);

// What to say when a key is not a field: the keys of its section, or the sections.
std::string allowed_fields_hint(const std::string& key);

}  // namespace ehagp
