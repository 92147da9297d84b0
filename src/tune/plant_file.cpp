#include "ehagp/tune/plant_file.hpp"

#include <cmath>
#include <toml++/toml.h>

#include "ehagp/common/text.hpp"
#include "ehagp/io/config_file.hpp"
#include "ehagp/io/errors.hpp"
#include "ehagp/io/text_file.hpp"

namespace ehagp {

IdentifiedPlant read_identified_plant(const std::string& path) {
  const std::string text = read_config_text(path, "a plant file written by `ehagp identify`");
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw ConfigError(path + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  const std::string needs = ": a plant file for tune needs the [plant] and [identified] tables that `ehagp identify` "
                            "writes (docs/identify.md)";
  if (root.get_as<toml::table>("plant") == nullptr) throw ConfigError(path + ": has no [plant] table" + needs);
  const toml::table* ident = root.get_as<toml::table>("identified");
  if (ident == nullptr) throw ConfigError(path + ": has no [identified] table" + needs);
  const auto positive = [&](const char* key) {
    const std::optional<double> v = (*ident)[key].value<double>();
    if (!v) throw ConfigError(path + ": identified." + key + " is missing or not a number" + needs);
    if (!(std::isfinite(*v) && *v > 0.0)) {
      throw ConfigError(path + ": identified." + key + " = " + shortest_double(*v) + " is not allowed: it must be > 0");
    }
    return *v;
  };
  IdentifiedPlant p;
  p.path = path;
  p.a1 = positive("a1");
  p.b_left = positive("b_left");
  p.b_right = positive("b_right");
  p.plant = load_scenario_file(path, Scenario{}).plant;
  QualityFigures gate{};
  std::size_t given = 0;
  for (std::size_t i = 0; i < kQualityCheckCount; ++i) {
    const toml::node_view<const toml::node> node = (*ident)[kQualityChecks[i].key];
    if (!node) continue;
    const std::optional<double> v = node.value<double>();
    if (!v) throw ConfigError(path + ": identified." + kQualityChecks[i].key + " is not a number" + needs);
    gate[i] = *v;
    ++given;
  }
  if (given > 0 && given < kQualityCheckCount) {
    throw ConfigError(path + ": [identified] holds only " + std::to_string(given) + " of the " +
                      std::to_string(kQualityCheckCount) + " quality-gate figures (gate_*)" + needs);
  }
  if (given == kQualityCheckCount) p.gate = gate;
  return p;
}

}  // namespace ehagp
