#include "ehagp/io/config_file.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "ehagp/common/field_error.hpp"
#include "ehagp/common/name_table.hpp"
#include "ehagp/common/text.hpp"
#include "ehagp/control/controller_kinds.hpp"
#include "ehagp/io/csv_cells.hpp"
#include "ehagp/io/reference_csv.hpp"
#include "ehagp/io/text_file.hpp"
#include "ehagp/scenario/scenario_fields.hpp"
#include "ehagp/io/toml_type_name.hpp"

namespace ehagp {
namespace {

// Applies the fields present in a parsed document and remembers where each was.
class TomlLoader {
 public:
  // with_lines: messages say "source:line: " (a file) or only "source: " (--set, one value per line).
  TomlLoader(const toml::table& root, std::string source, bool with_lines)
      : root_(root), source_(std::move(source)), with_lines_(with_lines) {}

  template <class T>
  void operator()(const char* section, const char* key, T& member, const char* doc) {
    sections_.insert(section);
    allowed_[section].push_back(key);
    const toml::node* sec = root_.get(section);
    if (sec == nullptr || !sec->is_table()) return;
    const toml::node* node = sec->as_table()->get(key);
    if (node == nullptr) return;
    const std::string name = std::string(section) + "." + key;
    consumed_.insert(name);
    lines_[name] = static_cast<long>(node->source().begin.line);
    assign(*node, name, member, doc);
  }

  // Unknown sections and keys, and non-table top-level values, are errors.
  void check_unknown() const {
    for (const auto& [k, node] : root_) {
      const std::string sec(k.str());
      if (!node.is_table()) {
        fail(node, sec, "is " + toml_type_name(node) + " at the top level: every key belongs in a [section]");
      }
      if (sections_.count(sec) == 0) {
        fail(node, "[" + sec + "]", "is not a known section: allowed are " + allowed_with_suggestion(sec, sections_));
      }
      for (const auto& [kk, child] : *node.as_table()) {
        const std::string name = sec + "." + std::string(kk.str());
        if (consumed_.count(name) != 0) continue;
        fail(child, name,
             "is not a known key: allowed keys in [" + sec + "] are " + allowed_with_suggestion(kk.str(), allowed_.at(sec)));
      }
    }
  }

  // "file:line: " for the field a validate() named (the key as loaded, or its
  // list entry "key[i]"), or "file: " for a field not in this document.
  std::string where(const std::string& field) const {
    auto it = lines_.find(field.substr(0, field.find('[')));
    return it == lines_.end() ? at_line(0) : at_line(it->second);
  }

 private:
  // "source:line: ", "source: " (line 0 or without lines), or nothing for an empty source.
  std::string at_line(long line) const {
    if (source_.empty()) return "";
    return with_lines_ && line > 0 ? source_ + ":" + std::to_string(line) + ": " : source_ + ": ";
  }

  // "a, b, c", then (did you mean "b"?) when text is a near miss of one of them (common/name_table).
  template <class Names>
  static std::string allowed_with_suggestion(std::string_view text, const Names& allowed) {
    const std::vector<std::string_view> names(allowed.begin(), allowed.end());
    std::string out = join_names(names);
    if (const std::string_view near = closest_name(text, names); !near.empty()) {
      out += " (did you mean \"" + std::string(near) + "\"?)";
    }
    return out;
  }

  [[noreturn]] void fail(const toml::node& node, const std::string& name, const std::string& what) const {
    throw ConfigError(at_line(node.source().begin.line) + name + " " + what);
  }

  void assign(const toml::node& n, const std::string& name, double& m, const char* doc) const {
    if (const auto v = n.value_exact<double>()) {
      m = *v;
    } else if (const auto i = n.value_exact<std::int64_t>()) {
      m = static_cast<double>(*i);
    } else {
      fail(n, name, "is " + toml_type_name(n) + ": it must be a number (" + doc + ")");
    }
    if (!std::isfinite(m)) fail(n, name, "= " + std::to_string(m) + " is not allowed: it must be a finite number (" + doc + ")");
  }

  void assign(const toml::node& n, const std::string& name, bool& m, const char* doc) const {
    const auto b = n.value_exact<bool>();
    if (!b) fail(n, name, "is " + toml_type_name(n) + ": it must be true or false (" + doc + ")");
    m = *b;
  }

  template <class I>
    requires std::is_integral_v<I>
  void assign(const toml::node& n, const std::string& name, I& m, const char* doc) const {
    const auto i = n.value_exact<std::int64_t>();
    if (!i) fail(n, name, "is " + toml_type_name(n) + ": it must be an integer (" + doc + ")");
    if (*i < static_cast<std::int64_t>(std::numeric_limits<I>::min()) ||
        static_cast<std::uint64_t>(*i) > static_cast<std::uint64_t>(std::numeric_limits<I>::max())) {
      fail(n, name, "= " + std::to_string(*i) + " is out of range (" + doc + ")");
    }
    m = static_cast<I>(*i);
  }

  void assign(const toml::node& n, const std::string& name, std::string& m, const char* doc) const {
    const auto s = n.value_exact<std::string>();
    if (!s) fail(n, name, "is " + toml_type_name(n) + ": it must be a string (" + doc + ")");
    m = *s;
  }

  template <Mode E>
  void assign(const toml::node& n, const std::string& name, E& m, const char* doc) const {
    std::string s;
    assign(n, name, s, doc);
    try {
      m = parse_mode<E>(name, s);
    } catch (const FieldError& e) {
      throw ConfigError(at_line(n.source().begin.line) + e.what());
    }
  }

  // A list, or a single value taken as a list of one.
  template <class T>
  void assign(const toml::node& n, const std::string& name, std::vector<T>& m, const char* doc) const {
    std::vector<T> out;
    if (const toml::array* arr = n.as_array()) {
      for (std::size_t i = 0; i < arr->size(); ++i) {
        T item{};
        assign((*arr)[i], name + "[" + std::to_string(i) + "]", item, doc);
        out.push_back(item);
      }
    } else {
      T item{};
      assign(n, name, item, doc);
      out.push_back(item);
    }
    m = std::move(out);
  }

  const toml::table& root_;
  std::string source_;
  std::set<std::string> sections_;
  std::map<std::string, std::vector<std::string>> allowed_;
  std::set<std::string> consumed_;
  bool with_lines_;
  std::map<std::string, long> lines_;
};

// The text of line n (1-based) of text.
std::string_view line_of(std::string_view text, std::size_t n) {
  std::size_t b = 0;
  for (std::size_t i = 1; i < n && b != std::string_view::npos; ++i) {
    b = text.find('\n', b);
    if (b != std::string_view::npos) ++b;
  }
  if (b == std::string_view::npos || b > text.size()) return {};
  return text.substr(b, text.find('\n', b) - b);
}

// A clearer message than toml++'s for two mistakes people make: a key given
// twice (toml++ prints a quoted key garbled) and a number beyond double.
std::string parse_error_message(std::string_view text, const toml::parse_error& e) {
  std::string description(e.description());  // returned: not const, so it moves
  const std::string_view line = trim_cell(line_of(text, e.source().begin.line));
  if (description.find("cannot redefine existing") != std::string::npos && !line.empty() && line.front() != '[') {
    std::string key(trim_cell(line.substr(0, line.find('='))));
    if (key.size() >= 2 && (key.front() == '"' || key.front() == '\'') && key.back() == key.front()) {
      key = key.substr(1, key.size() - 2);
    }
    return key + " is given twice in its table: each key may appear once";
  }
  if (description.find("could not be interpreted") != std::string::npos && line.find('=') != std::string_view::npos) {
    const std::string value(trim_cell(line.substr(line.find('=') + 1)));
    errno = 0;
    char* end = nullptr;
    std::strtod(value.c_str(), &end);
    if (errno == ERANGE && end == value.c_str() + value.size()) {
      return std::string(trim_cell(line.substr(0, line.find('=')))) + " = " + value +
             " is out of range: a number must be finite, within +-1.8e308";
    }
  }
  return description;
}

toml::table parse_or_throw(std::string_view text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw ConfigError(source + ":" + std::to_string(e.source().begin.line) + ": " + parse_error_message(text, e));
  }
}

// A --set value that reads as a number only beyond the range of double (1e400).
bool number_out_of_range(const std::string& value) {
  errno = 0;
  char* end = nullptr;
  std::strtod(value.c_str(), &end);
  return errno == ERANGE && !value.empty() && end == value.c_str() + value.size();
}

// controller.compensator = none | gp | oracle, the selector of files written before
// controller.kind (issue 21), read as controller.kind = smc | smc-gp | smc-oracle.
// nullopt when root has no such key (root is then used as it is: a copy would lose its line numbers).
std::optional<toml::table> with_legacy_compensator(const toml::table& root, const std::string& source, bool with_lines) {
  const toml::table* sec = root.get_as<toml::table>("controller");
  const toml::node* node = sec == nullptr ? nullptr : sec->get("compensator");
  if (node == nullptr) return std::nullopt;
  const std::string where =
      source + (with_lines ? ":" + std::to_string(node->source().begin.line) : std::string()) + ": controller.compensator ";
  const auto text = node->value_exact<std::string>();
  std::string kind;
  if (text) {
    for (const ControllerKind& k : controller_kinds()) {
      if (k.sliding_mode && mode_name(k.compensator) == *text) kind = std::string(k.name);
    }
  }
  if (kind.empty()) {
    const std::vector<std::string_view> names = names_in(mode_names(CompensatorKind{}));
    throw ConfigError(where + "= " + (text ? quote(*text) : toml_type_name(*node)) + " is not allowed: one of " +
                      join_names(names) + " (the older name of controller.kind = smc | smc-gp | smc-oracle)");
  }
  if (const toml::node* given = sec->get("kind")) {
    if (given->value_exact<std::string>() != kind) {
      throw ConfigError(where + "= " + quote(*text) + " contradicts controller.kind: give controller.kind only");
    }
  }
  toml::table out = root;
  toml::table& controller = *out.get_as<toml::table>("controller");
  controller.erase("compensator");
  controller.insert_or_assign("kind", kind);
  return out;
}

// base_dir: where a relative trajectory.file is (the scenario file's folder; empty: the working directory).
void apply_table(Scenario& scenario, const toml::table& given, const std::string& source, bool with_lines,
                 const std::filesystem::path& base_dir = {}) {
  Scenario candidate = scenario;
  const std::optional<toml::table> renamed = with_legacy_compensator(given, source, with_lines);
  const toml::table& root = renamed ? *renamed : given;
  TomlLoader loader(root, source, with_lines);
  visit_scenario_fields(candidate, loader);
  loader.check_unknown();
  try {
    load_reference_file(candidate.trajectory, base_dir);
    candidate.validate();
  } catch (const FieldError& e) {
    throw ConfigError(loader.where(e.field()) + e.what());
  } catch (const InputError& e) {
    throw InputError(loader.where("trajectory.file") + "trajectory.file: " + e.what());
  }
  scenario = std::move(candidate);
}

class TomlDumper {
 public:
  template <class T>
  void operator()(const char* section, const char* key, T& member, const char* doc) {
    if (section != section_) {
      if (!section_.empty()) out_ << "\n";
      out_ << "[" << section << "]\n";
      section_ = section;
    }
    std::string value = format(member);
    out_ << key << " = " << value;
    const std::size_t width = std::string(key).size() + 3 + value.size();
    out_ << std::string(width < 40 ? 40 - width : 1, ' ') << "# " << doc << "\n";
  }
  std::string str() const { return out_.str(); }

  static std::string format(double v) { return toml_float(v); }
  static std::string format(bool v) { return v ? "true" : "false"; }
  template <class I>
    requires std::is_integral_v<I>
  static std::string format(I v) {
    return std::to_string(v);
  }
  static std::string format(const std::string& v) { return quote(v); }
  template <Mode E>
  static std::string format(E v) {
    return quote(mode_name(v));
  }
  template <class T>
  static std::string format(const std::vector<T>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + format(v[i]);
    return s + "]";
  }

 private:
  std::ostringstream out_;
  std::string section_;
};

}  // namespace

void apply_toml(Scenario& scenario, std::string_view text, const std::string& source_name) {
  apply_table(scenario, parse_or_throw(text, source_name), source_name, true);
}

Scenario load_scenario_file(const std::string& path, const Scenario& base) {
  const std::string text = read_config_text(path, "a readable TOML scenario file");
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw ConfigError(path + ": the file is empty: a scenario file needs at least one [section] with a key");
  }
  if (text.find('\0') != std::string::npos) {
    throw ConfigError(path + ": the file contains NUL bytes: it must be a TOML text file, not binary");
  }
  toml::table root = parse_or_throw(text, path);
  Scenario s = base;
  // [scenario] base = "NAME": start from a built-in scenario, so a file holds only what it changes.
  if (toml::table* sec = root.get_as<toml::table>("scenario")) {
    if (const toml::node* b = sec->get("base")) {
      const auto name = b->value_exact<std::string>();
      const std::string where = path + ":" + std::to_string(b->source().begin.line) + ": scenario.base ";
      if (!name) throw ConfigError(where + "must be a string naming a built-in scenario");
      try {
        s = builtin_scenario(*name);
      } catch (const std::invalid_argument& e) {
        throw ConfigError(where + e.what());
      }
      sec->erase("base");
    }
  }
  // [identified]: the estimates `ehagp identify` writes beside its [plant] (docs/identify.md), for people.
  root.erase("identified");
  apply_table(s, root, path, true, std::filesystem::path(path).parent_path());
  return s;
}

void apply_overrides(Scenario& scenario, const std::vector<std::string>& assignments, const std::string& source) {
  toml::table root;
  for (const std::string& assignment : assignments) {
    if (assignment.find_first_of("\n\r") != std::string::npos) {
      throw ConfigError(source + " " + assignment.substr(0, assignment.find_first_of("\n\r")) +
                        "...: contains a line break, which is not allowed: one --set is one section.key=value "
                        "(give each field its own --set)");
    }
    const auto eq = assignment.find('=');
    const auto dot = assignment.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 || dot + 1 == eq) {
      throw ConfigError(source + " " + assignment + ": expected section.key=value, e.g. controller.lambda=30");
    }
    const std::string section = assignment.substr(0, dot);
    const std::string key = assignment.substr(dot + 1, eq - dot - 1);
    const std::string value = assignment.substr(eq + 1);
    if (number_out_of_range(value)) {
      throw ConfigError(source + " " + section + "." + key + " = " + value +
                        " is out of range: a number must be finite, within +-1.8e308");
    }
    if (!root.contains(section)) root.insert(section, toml::table{});
    toml::table& sec = *root.get_as<toml::table>(section);
    try {
      const toml::table parsed = toml::parse("v = " + value);
      sec.insert_or_assign(key, *parsed.get("v"));
    } catch (const toml::parse_error&) {
      sec.insert_or_assign(key, value);  // a bare word is a string
    }
  }
  apply_table(scenario, root, source, false);  // a line number would locate nothing in a one-line value
}

void apply_override(Scenario& scenario, const std::string& assignment, const std::string& source) {
  apply_overrides(scenario, {assignment}, source);
}

std::string dump_scenario_toml(const Scenario& scenario) {
  Scenario copy = scenario;
  TomlDumper dumper;
  visit_scenario_fields(copy, dumper);
  return dumper.str();
}

namespace {

// Every field as (section, key, TOML value, doc), in the order of scenario_fields.hpp.
struct FieldText {
  std::string section;
  std::string key;
  std::string value;
  std::string doc;
};

std::vector<FieldText> field_texts(const Scenario& scenario) {
  Scenario copy = scenario;
  std::vector<FieldText> out;
  visit_scenario_fields(copy, [&out](const char* section, const char* key, auto& member, const char* doc) {
    out.push_back({section, key, TomlDumper::format(member), doc});
  });
  return out;
}

}  // namespace

std::vector<std::string> changed_fields(const Scenario& from, const Scenario& to) {
  const std::vector<FieldText> a = field_texts(from);
  const std::vector<FieldText> b = field_texts(to);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].value != b[i].value) out.push_back(b[i].section + "." + b[i].key + "=" + b[i].value);
  }
  return out;
}

std::string dump_changed_toml(const std::string& base_name, const Scenario& base, const Scenario& scenario) {
  const std::vector<FieldText> a = field_texts(base);
  const std::vector<FieldText> b = field_texts(scenario);
  std::ostringstream out;
  out << "[scenario]\nbase = " << quote(base_name) << "\n";
  std::string section = "scenario";
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].value == b[i].value) continue;
    if (b[i].section != section) {
      out << "\n[" << b[i].section << "]\n";
      section = b[i].section;
    }
    out << b[i].key << " = " << b[i].value << "  # " << b[i].doc << "\n";
  }
  return out.str();
}

}  // namespace ehagp
