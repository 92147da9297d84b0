#include "ehagp/common/field_spec.hpp"

namespace ehagp {

std::string shown_head(const FieldSpec& f) {
  std::string head = f.label;
  if (f.shown_unit[0] != '\0') head += std::string(" (") + f.shown_unit + ")";
  return head;
}

const char* format_name(FieldFormat format) noexcept {
  switch (format) {
    case FieldFormat::kNumber: return "number";
    case FieldFormat::kCount: return "count";
    case FieldFormat::kFlag: return "flag";
    case FieldFormat::kText: return "text";
    case FieldFormat::kTextList: return "text list";
  }
  return "number";
}

}  // namespace ehagp
