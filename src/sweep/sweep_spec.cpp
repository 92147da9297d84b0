#include "ehagp/sweep/sweep_spec.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "ehagp/common/text.hpp"
#include "ehagp/io/config_file.hpp"
#include "ehagp/io/text_file.hpp"
#include "ehagp/io/toml_type_name.hpp"
#include "ehagp/sweep/scenario_field.hpp"

namespace ehagp {
namespace {

constexpr std::size_t kMaxRuns = 10'000'000;

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out;
}

// A key and its node in [set], [grid] or [random], written either as
// "section.key" = ... or under [table.section].
struct Entry {
  std::string key;
  const toml::node* node;
};

class SpecParser {
 public:
  SpecParser(std::string source, std::string base_dir) : source_(std::move(source)), base_dir_(std::move(base_dir)) {}

  SweepSpec parse(const std::string& text, const std::vector<std::string>& extra_sets) {
    toml::table root;
    try {
      root = toml::parse(text, source_);
    } catch (const toml::parse_error& e) {
      throw ConfigError(source_ + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
    }
    for (const auto& [k, node] : root) {
      const std::string name(k.str());
      if (name != "sweep" && name != "set" && name != "grid" && name != "random") {
        fail(node, name, "is not allowed at the top level: allowed are the tables [sweep], [set], [grid], [random]");
      }
      if (!node.is_table()) fail(node, name, "is " + toml_type_name(node) + ": it must be a table [" + name + "]");
    }
    const toml::table* sweep = root["sweep"].as_table();
    if (sweep == nullptr) {
      throw ConfigError(source_ + ": has no [sweep] table: it needs at least [sweep] with base = \"NAME\" or base_config = \"FILE\"");
    }
    SweepSpec spec;
    spec.source = source_;
    spec.name = std::filesystem::path(source_).stem().string();
    parse_sweep_table(*sweep, spec);
    if (const toml::table* t = root["set"].as_table()) parse_set(*t, spec);
    for (const std::string& a : extra_sets) {
      apply_override(spec.base, a);
      spec.fixed.push_back(a);
      fixed_keys_.insert(a.substr(0, a.find('=')));
    }
    if (const toml::table* t = root["grid"].as_table()) parse_grid(*t, spec);
    if (const toml::table* t = root["random"].as_table()) parse_random(*t, spec);
    if (spec.samples > 1 && spec.random.empty()) {
      fail(*(*sweep)["samples"].node(), "sweep.samples",
           "= " + std::to_string(spec.samples) + " needs at least one [random] axis: without one every sample is the same run");
    }
    const double runs = static_cast<double>(spec.grid_points()) * static_cast<double>(spec.samples) *
                        static_cast<double>(spec.controllers.size());
    if (runs > static_cast<double>(kMaxRuns)) {
      throw ConfigError(source_ + ": the sweep has " + shortest_double(runs) + " runs, which is not allowed: at most " +
                        std::to_string(kMaxRuns));
    }
    return spec;
  }

 private:
  [[noreturn]] void fail(const toml::node& n, const std::string& name, const std::string& what) const {
    throw ConfigError(source_ + ":" + std::to_string(n.source().begin.line) + ": " + name + " " + what);
  }

  // TOML text of a value (a number, string, boolean or array of them).
  std::string toml_text(const toml::node& n, const std::string& name) const {
    if (const auto i = n.value_exact<std::int64_t>()) return std::to_string(*i);
    if (const auto d = n.value_exact<double>()) {
      if (!std::isfinite(*d)) fail(n, name, "= " + shortest_double(*d) + " is not allowed: it must be finite");
      return toml_float(*d);
    }
    if (const auto b = n.value_exact<bool>()) return *b ? "true" : "false";
    if (const auto s = n.value_exact<std::string>()) return quote(*s);
    if (const toml::array* arr = n.as_array()) {
      std::string s = "[";
      for (std::size_t i = 0; i < arr->size(); ++i) {
        s += (i ? ", " : "") + toml_text((*arr)[i], name + "[" + std::to_string(i) + "]");
      }
      return s + "]";
    }
    fail(n, name, "is " + toml_type_name(n) + ": it must be a number, a string, a boolean or an array of them");
  }

  AxisValue axis_value(const toml::node& n, const std::string& name) const {
    AxisValue v;
    v.toml = toml_text(n, name);
    const auto s = n.value_exact<std::string>();
    v.text = s ? *s : v.toml;
    return v;
  }

  std::string string_value(const toml::node& n, const std::string& name, const std::string& doc) const {
    const auto s = n.value_exact<std::string>();
    if (!s) fail(n, name, "is " + toml_type_name(n) + ": it must be a string (" + doc + ")");
    return *s;
  }

  std::int64_t integer_value(const toml::node& n, const std::string& name, std::int64_t min, const std::string& doc) const {
    const auto i = n.value_exact<std::int64_t>();
    if (!i) fail(n, name, "is " + toml_type_name(n) + ": it must be an integer (" + doc + ")");
    if (*i < min) fail(n, name, "= " + std::to_string(*i) + " is not allowed: it must be >= " + std::to_string(min) + " (" + doc + ")");
    return *i;
  }

  double number_value(const toml::node& n, const std::string& name) const {
    double v = 0.0;
    if (const auto d = n.value_exact<double>()) {
      v = *d;
    } else if (const auto i = n.value_exact<std::int64_t>()) {
      v = static_cast<double>(*i);
    } else {
      fail(n, name, "is " + toml_type_name(n) + ": it must be a number");
    }
    if (!std::isfinite(v)) fail(n, name, "= " + shortest_double(v) + " is not allowed: it must be finite");
    return v;
  }

  void parse_sweep_table(const toml::table& t, SweepSpec& spec) {
    const std::vector<std::string> allowed{"name", "description", "base", "base_config", "controllers", "seed", "samples"};
    for (const auto& [k, node] : t) {
      const std::string key(k.str());
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        fail(node, "sweep." + key, "is not a known key: allowed keys in [sweep] are " + join(allowed));
      }
    }
    if (const toml::node* n = t.get("name")) {
      spec.name = string_value(*n, "sweep.name", "names the study");
      // The default output folder is out/sweeps/<name>: one plain folder name, nothing that leaves it.
      const bool plain = !spec.name.empty() && spec.name.front() != '.' &&
                         spec.name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._-") ==
                             std::string::npos;
      if (!plain) {
        fail(*n, "sweep.name", "= \"" + spec.name + "\" is not allowed: it names the folder out/sweeps/<name>, so it "
             "must be letters, digits, '.', '_' or '-', not starting with '.' (no '/', no '..')");
      }
    }
    if (const toml::node* n = t.get("description")) spec.description = string_value(*n, "sweep.description", "free text");
    const toml::node* base = t.get("base");
    const toml::node* base_config = t.get("base_config");
    if ((base == nullptr) == (base_config == nullptr)) {
      const std::string what = "needs exactly one of base = \"NAME\" (a built-in scenario: " + join(builtin_scenario_names()) +
                               ") and base_config = \"FILE\" (a scenario file)";
      if (base != nullptr) fail(*base_config, "[sweep]", what);
      throw ConfigError(source_ + ": [sweep] " + what);
    }
    if (base != nullptr) {
      spec.base_label = string_value(*base, "sweep.base", "a built-in scenario: " + join(builtin_scenario_names()));
      try {
        spec.base = builtin_scenario(spec.base_label);
      } catch (const std::invalid_argument& e) {
        fail(*base, "sweep.base", "= \"" + spec.base_label + "\" is not allowed: " + e.what());
      }
    } else {
      spec.base_label = string_value(*base_config, "sweep.base_config", "a scenario file, relative to the spec");
      std::filesystem::path path(spec.base_label);
      if (path.is_relative()) path = std::filesystem::path(base_dir_) / path;
      try {
        spec.base = load_scenario_file(path.string(), Scenario{});
      } catch (const ConfigError& e) {
        fail(*base_config, "sweep.base_config", "= \"" + spec.base_label + "\": " + e.what());
      }
    }
    spec.controllers = {controller_name(spec.base)};
    if (const toml::node* n = t.get("controllers")) {
      const std::string doc = "a list of " + join(controller_names());
      const toml::array* arr = n->as_array();
      if (arr == nullptr || arr->empty()) fail(*n, "sweep.controllers", "must be a non-empty list (" + doc + ")");
      spec.controllers.clear();
      for (std::size_t i = 0; i < arr->size(); ++i) {
        const std::string name = "sweep.controllers[" + std::to_string(i) + "]";
        const std::string c = string_value((*arr)[i], name, doc);
        const auto names = controller_names();
        if (std::find(names.begin(), names.end(), c) == names.end()) {
          fail((*arr)[i], name, "= \"" + c + "\" is not allowed: it must be one of " + join(names));
        }
        if (std::find(spec.controllers.begin(), spec.controllers.end(), c) != spec.controllers.end()) {
          fail((*arr)[i], name, "= \"" + c + "\" is listed twice: each controller runs once per point");
        }
        spec.controllers.push_back(c);
      }
    }
    if (const toml::node* n = t.get("seed")) {
      spec.seed = static_cast<std::uint64_t>(integer_value(*n, "sweep.seed", 0, "seed of the random axes"));
    }
    if (const toml::node* n = t.get("samples")) {
      spec.samples = static_cast<std::size_t>(integer_value(*n, "sweep.samples", 1, "random draws per grid point"));
    }
  }

  // The entries of [table], sorted by their place in the file.
  std::vector<Entry> entries(const toml::table& t, const std::string& table, bool leaf_is_table) const {
    std::vector<Entry> out;
    for (const auto& [k, node] : t) {
      const std::string key(k.str());
      if (key.find('.') != std::string::npos) {
        out.push_back({key, &node});
      } else if (node.is_table() && !(leaf_is_table && node.as_table()->contains("dist"))) {
        for (const auto& [kk, child] : *node.as_table()) out.push_back({key + "." + std::string(kk.str()), &child});
      } else {
        fail(node, table + "." + key,
             "is not section.key: write \"section.key\" = ... in [" + table + "] or key = ... under [" + table + ".section]");
      }
    }
    std::sort(out.begin(), out.end(), [](const Entry& a, const Entry& b) {
      const auto& sa = a.node->source().begin;
      const auto& sb = b.node->source().begin;
      return std::pair(sa.line, sa.column) < std::pair(sb.line, sb.column);
    });
    return out;
  }

  // Checks that the key is a scenario field not chosen elsewhere; returns the field.
  FieldInfo check_key(const Entry& e, const std::string& table, const SweepSpec& spec) {
    const std::string name = table + "." + e.key;
    if (e.key == "controller.compensator" || e.key == "controller.kind") {
      fail(*e.node, name, "is not allowed: the controller kind is chosen by controllers = [...] in [sweep]");
    }
    const auto field = find_scenario_field(spec.base, e.key);
    if (!field) fail(*e.node, name, "is not a scenario field: " + allowed_fields_hint(e.key));
    if (table == "set") {
      if (!fixed_keys_.insert(e.key).second) fail(*e.node, name, "is set twice");
      return *field;
    }
    if (fixed_keys_.count(e.key) != 0) {
      fail(*e.node, name, "is also fixed in [set] or by --set: a key is either fixed or an axis");
    }
    if (!axis_keys_.insert(e.key).second) fail(*e.node, name, "is an axis twice: each key may be varied once");
    return *field;
  }

  // Where a value of [table] is, as the source of apply_override's messages.
  std::string located(const toml::node& n, const std::string& table) const {
    return source_ + ":" + std::to_string(n.source().begin.line) + ": in [" + table + "]";
  }

  void parse_set(const toml::table& t, SweepSpec& spec) {
    for (const Entry& e : entries(t, "set", false)) {
      check_key(e, "set", spec);
      const std::string assignment = e.key + "=" + toml_text(*e.node, "set." + e.key);
      apply_override(spec.base, assignment, located(*e.node, "set"));
      spec.fixed.push_back(assignment);
    }
  }

  void parse_grid(const toml::table& t, SweepSpec& spec) {
    for (const Entry& e : entries(t, "grid", false)) {
      const std::string name = "grid." + e.key;
      check_key(e, "grid", spec);
      const toml::array* arr = e.node->as_array();
      if (arr == nullptr || arr->empty()) {
        fail(*e.node, name, "is " + toml_type_name(*e.node) + ": it must be a non-empty list of the values to run, e.g. [1.0, 2.0]");
      }
      GridAxis axis{e.key, {}};
      std::set<std::string> seen;
      for (std::size_t i = 0; i < arr->size(); ++i) {
        const std::string item = name + "[" + std::to_string(i) + "]";
        AxisValue v = axis_value((*arr)[i], item);
        if (!seen.insert(v.toml).second) fail((*arr)[i], item, "= " + v.toml + " is listed twice: each value runs once");
        Scenario trial = spec.base;
        apply_override(trial, e.key + "=" + v.toml, located((*arr)[i], "grid"));
        axis.values.push_back(std::move(v));
      }
      spec.grid.push_back(std::move(axis));
    }
  }

  void parse_random(const toml::table& t, SweepSpec& spec) {
    for (const Entry& e : entries(t, "random", true)) {
      const std::string name = "random." + e.key;
      const FieldInfo field = check_key(e, "random", spec);
      const toml::table* d = e.node->as_table();
      const std::string usage = "a distribution such as { dist = \"uniform\", low = 0.8, high = 1.2, relative = true }";
      if (d == nullptr) fail(*e.node, name, "is " + toml_type_name(*e.node) + ": it must be " + usage);
      if (field.type == FieldType::kOther) {
        fail(*e.node, name, "is not a number field (" + field.doc + "): vary it in [grid] with a list of values");
      }
      const toml::node* dist_node = d->get("dist");
      if (dist_node == nullptr) fail(*e.node, name, "has no dist: it must be " + usage);
      const std::string dist = string_value(*dist_node, name + ".dist", "uniform | normal | log-normal | integer");
      struct Kind {
        const char* name;
        DistributionKind kind;
        const char* a;
        const char* b;
      };
      static constexpr Kind kKinds[] = {{"uniform", DistributionKind::kUniform, "low", "high"},
                                        {"normal", DistributionKind::kNormal, "mean", "std"},
                                        {"log-normal", DistributionKind::kLogNormal, "mu", "sigma"},
                                        {"integer", DistributionKind::kInteger, "low", "high"}};
      const Kind* kind = nullptr;
      for (const Kind& k : kKinds) {
        if (dist == k.name) kind = &k;
      }
      if (kind == nullptr) {
        fail(*dist_node, name + ".dist", "= \"" + dist + "\" is not allowed: it must be one of uniform, normal, log-normal, integer");
      }
      const std::vector<std::string> allowed{"dist", kind->a, kind->b, "relative"};
      for (const auto& [k, node] : *d) {
        const std::string key(k.str());
        if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
          fail(node, name + "." + key, "is not a parameter of dist = \"" + dist + "\": allowed are " + join(allowed));
        }
      }
      RandomAxis axis;
      axis.key = e.key;
      axis.base_value = field.value;
      axis.integer_field = field.type == FieldType::kInteger;
      Distribution& dd = axis.distribution;
      dd.kind = kind->kind;
      for (const char* p : {kind->a, kind->b}) {
        const toml::node* n = d->get(p);
        if (n == nullptr) fail(*e.node, name, "has no " + std::string(p) + ": dist = \"" + dist + "\" needs " + kind->a + " and " + kind->b);
        const double v = kind->kind == DistributionKind::kInteger
                             ? static_cast<double>(integer_value(*n, name + "." + p, 0, "a whole number"))
                             : number_value(*n, name + "." + p);
        (p == kind->a ? dd.a : dd.b) = v;
      }
      if (const toml::node* n = d->get("relative")) {
        const auto r = n->value_exact<bool>();
        if (!r) fail(*n, name + ".relative", "is " + toml_type_name(*n) + ": it must be true (the draw multiplies the base value) or false");
        dd.relative = *r;
      }
      check_distribution(*e.node, name, axis);
      spec.random.push_back(axis);
    }
  }

  void check_distribution(const toml::node& n, const std::string& name, const RandomAxis& axis) const {
    const Distribution& d = axis.distribution;
    const auto v = [](double x) { return shortest_double(x); };
    switch (d.kind) {
      case DistributionKind::kUniform:
      case DistributionKind::kInteger:
        if (!(d.a < d.b)) fail(n, name, "has low = " + v(d.a) + ", high = " + v(d.b) + ", which is not allowed: low must be < high");
        break;
      case DistributionKind::kNormal:
        if (!(d.b > 0.0)) fail(n, name, "has std = " + v(d.b) + ", which is not allowed: it must be > 0");
        break;
      case DistributionKind::kLogNormal:
        if (!(d.b > 0.0)) fail(n, name, "has sigma = " + v(d.b) + ", which is not allowed: it must be > 0");
        break;
    }
    if (axis.integer_field && d.kind != DistributionKind::kInteger) {
      fail(n, name, "is an integer field: it needs dist = \"integer\" with low and high");
    }
    if (d.relative && d.kind == DistributionKind::kInteger) {
      fail(n, name, "has relative = true, which is not allowed with dist = \"integer\": give absolute low and high");
    }
    if (d.relative && axis.base_value == 0.0) {
      fail(n, name, "has relative = true, which is not allowed here: the base value is 0, so every draw would be 0");
    }
  }

  std::string source_;
  std::string base_dir_;
  std::set<std::string> fixed_keys_;
  std::set<std::string> axis_keys_;
};

}  // namespace

std::size_t SweepSpec::grid_points() const {
  std::size_t n = 1;
  for (const GridAxis& a : grid) n *= a.values.size();
  return n;
}

std::size_t SweepSpec::run_count() const { return grid_points() * samples * controllers.size(); }

SweepSpec parse_sweep_spec(const std::string& text, const std::string& source, const std::string& base_dir,
                           const std::vector<std::string>& extra_sets) {
  return SpecParser(source, base_dir).parse(text, extra_sets);
}

SweepSpec load_sweep_spec(const std::string& path, const std::vector<std::string>& extra_sets) {
  const std::string text = read_config_text(path, "a readable TOML sweep spec");
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parse_sweep_spec(text, path, dir.empty() ? "." : dir, extra_sets);
}

}  // namespace ehagp
