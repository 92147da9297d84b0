#pragma once
// What a schema says about one field of a record (a metric, a column of the
// per-tick log): its name, unit, how it is written, and how a report shows it.
// A record's fields are listed once, next to its struct, by a visitor
// (visit_metrics in scenario/metrics.hpp, visit_log_row in sim/run_record.hpp);
// every writer, reader and report walks that visitor.

#include <string>

namespace ehagp {

enum class FieldFormat {
  kNumber,  // a double: shortest round-trip text; a non-finite value is null in JSON, an empty CSV cell
  kCount,   // an unsigned integer
  kFlag,    // true | false
  kText,    // a string
  kTextList,  // a list of strings
};

struct FieldSpec {
  const char* name = "";
  const char* unit = "";  // SI; "1" for a dimensionless number or a count, "" for a flag or text
  FieldFormat format = FieldFormat::kNumber;
  const char* doc = "";
  // How a Markdown table shows it: "label (shown_unit)" as the column head, the value times
  // shown_scale to 4 significant digits. An empty label: no report shows the field.
  const char* label = "";
  const char* shown_unit = "";
  double shown_scale = 1.0;
  bool summarized = true;  // a sweep's summary gives its statistics (numbers and counts only)
};

// The column head of a Markdown table: "label (shown_unit)", or the label alone
// without a shown unit. Allocates the string.
std::string shown_head(const FieldSpec& f);

// The name of a format in schema files: "number", "count", "flag", "text", "text list".
const char* format_name(FieldFormat format) noexcept;

}  // namespace ehagp
