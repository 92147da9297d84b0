#include "ehagp/sweep/scenario_field.hpp"

#include <type_traits>
#include <vector>

#include "ehagp/scenario/scenario_fields.hpp"

namespace ehagp {

std::optional<FieldInfo> find_scenario_field(const Scenario& scenario, const std::string& key) {
  Scenario copy = scenario;
  std::optional<FieldInfo> found;
  visit_scenario_fields(copy, [&](const char* section, const char* name, auto& member, const char* doc) {
    if (key != std::string(section) + "." + name) return;
    using T = std::remove_cvref_t<decltype(member)>;
    FieldInfo info;
    info.doc = doc;
    if constexpr (std::is_same_v<T, double>) {
      info.type = FieldType::kNumber;
      info.value = member;
    } else if constexpr (std::is_integral_v<T>) {
      info.type = FieldType::kInteger;
      info.value = static_cast<double>(member);
    }
    found = info;
  });
  return found;
}

std::string allowed_fields_hint(const std::string& key) {
  const std::string section = key.substr(0, key.find('.'));
  Scenario s;
  std::vector<std::string> sections, keys;
  visit_scenario_fields(s, [&](const char* sec, const char* name, auto&, const char*) {
    if (sections.empty() || sections.back() != sec) sections.emplace_back(sec);
    if (section == sec) keys.push_back(std::string(sec) + "." + name);
  });
  const std::vector<std::string>& list = keys.empty() ? sections : keys;
  std::string out = keys.empty() ? "known sections are " : "known keys are ";
  for (std::size_t i = 0; i < list.size(); ++i) out += (i ? ", " : "") + list[i];
  return out;
}

}  // namespace ehagp
