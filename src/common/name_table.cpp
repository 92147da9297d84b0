#include "ehagp/common/name_table.hpp"

#include <algorithm>
#include <numeric>

#include "ehagp/common/field_error.hpp"

namespace ehagp {
namespace {

// Levenshtein distance (insertions, deletions, substitutions), O(|a| |b|).
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string join_names(std::span<const std::string_view> names) {
  std::string out;
  for (const std::string_view n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

std::string_view closest_name(std::string_view text, std::span<const std::string_view> names) {
  std::string_view best;
  std::size_t best_distance = 0;
  for (const std::string_view n : names) {
    const std::size_t d = edit_distance(text, n);
    if (best.empty() || d < best_distance) {
      best = n;
      best_distance = d;
    }
  }
  const std::size_t limit = std::max<std::size_t>(1, best.size() / 3);
  return best_distance <= limit ? best : std::string_view{};
}

void throw_unknown_name(std::string_view field, std::string_view text, std::span<const std::string_view> names) {
  const std::string value = "\"" + std::string(text) + "\"";
  const std::string allowed = "one of " + join_names(names);
  std::string message = std::string(field) + " = " + value + " is not allowed: it must be " + allowed;
  if (const std::string_view near = closest_name(text, names); !near.empty()) {
    message += " (did you mean \"" + std::string(near) + "\"?)";
  }
  throw FieldError(std::string(field), value, allowed, message);
}

}  // namespace ehagp
