#pragma once
// One name table per vocabulary: an enum's values with the one text each has in
// TOML, on the command line, in reports and in messages. A mode enum E declares
//   std::span<const Named<E>> mode_names(E);
// beside it (found by argument-dependent lookup), and mode_name / parse_mode
// then work for it; library code compares the enums, never the names.

#include <concepts>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace ehagp {

template <class E>
struct Named {
  std::string_view name;
  E value;
};

// "a, b, c".
std::string join_names(std::span<const std::string_view> names);
// The allowed name closest to text when it is a likely typo (edit distance at most
// a third of its length, at least 1), else empty.
std::string_view closest_name(std::string_view text, std::span<const std::string_view> names);
// Throws FieldError(field, "\"text\"", "one of a, b, c"), adding (did you mean "b"?) for a near miss.
[[noreturn]] void throw_unknown_name(std::string_view field, std::string_view text,
                                     std::span<const std::string_view> names);

template <class E>
std::vector<std::string_view> names_in(std::span<const Named<E>> table) {
  std::vector<std::string_view> out;
  out.reserve(table.size());
  for (const auto& entry : table) out.push_back(entry.name);
  return out;
}

template <class E>
std::optional<E> find_named(std::span<const Named<E>> table, std::string_view text) noexcept {
  for (const auto& entry : table) {
    if (entry.name == text) return entry.value;
  }
  return std::nullopt;
}

// The value's name; "?" for a value missing from the table (a table is complete:
// tests/common/name_table_test.cpp checks every mode).
template <class E>
std::string_view name_in(std::span<const Named<E>> table, E value) noexcept {
  for (const auto& entry : table) {
    if (entry.value == value) return entry.name;
  }
  return "?";
}

// The value named text; throws FieldError naming field, text and the allowed names.
template <class E>
E parse_named(std::span<const Named<E>> table, std::string_view field, std::string_view text) {
  if (const auto v = find_named(table, text)) return *v;
  throw_unknown_name(field, text, names_in(table));
}

template <class E>
concept Mode = std::is_enum_v<E> && requires(E e) {
  { mode_names(e) } -> std::convertible_to<std::span<const Named<E>>>;
};

template <Mode E>
std::span<const Named<E>> mode_table() noexcept {
  return mode_names(E{});
}

template <Mode E>
std::string_view mode_name(E value) noexcept {
  return name_in(mode_table<E>(), value);
}

template <Mode E>
E parse_mode(std::string_view field, std::string_view text) {
  return parse_named(mode_table<E>(), field, text);
}

// "a, b, c": the allowed names of mode E, for help texts.
template <Mode E>
std::string mode_list() {
  return join_names(names_in(mode_table<E>()));
}

}  // namespace ehagp
