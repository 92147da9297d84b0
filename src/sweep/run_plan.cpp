#include "ehagp/sweep/run_plan.hpp"

#include <charconv>
#include <cstdio>

#include "ehagp/common/text.hpp"
#include "ehagp/io/config_file.hpp"
#include "ehagp/sweep/random_draw.hpp"
#include "ehagp/sweep/scenario_field.hpp"

namespace ehagp {
namespace {

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char ch : text) {
    h ^= static_cast<unsigned char>(ch);
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string hex16(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

AxisValue drawn_value(const RandomAxis& axis, SplitMix64& rng) {
  const double x = draw(axis.distribution, axis.base_value, rng);
  AxisValue v;
  if (axis.distribution.kind == DistributionKind::kInteger) {
    v.toml = std::to_string(static_cast<std::int64_t>(x));
  } else {
    v.toml = toml_float(x);
  }
  v.text = v.toml;
  return v;
}

std::size_t parse_count(const std::string& text, const std::string& whole) {
  std::size_t v = 0;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || res.ec != std::errc{} || res.ptr != text.data() + text.size()) {
    throw ConfigError("--shard " + whole + " is not allowed: it must be K/N with whole numbers 1 <= K <= N, e.g. 2/8");
  }
  return v;
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) {
    throw ConfigError("--shard " + text + " is not allowed: it must be K/N with whole numbers 1 <= K <= N, e.g. 2/8");
  }
  Shard s{parse_count(text.substr(0, slash), text), parse_count(text.substr(slash + 1), text)};
  if (s.count < 1 || s.index < 1 || s.index > s.count) {
    throw ConfigError("--shard " + text + " is not allowed: it must be K/N with whole numbers 1 <= K <= N, e.g. 2/8");
  }
  return s;
}

std::vector<PlannedRun> plan_runs(const SweepSpec& spec, const Shard& shard) {
  std::string common = "base=" + spec.base_label + "\n";
  for (const std::string& f : spec.fixed) common += f + "\n";
  std::vector<PlannedRun> runs;
  const std::size_t points = spec.grid_points();
  const std::size_t nc = spec.controllers.size();
  for (std::size_t g = 0; g < points; ++g) {
    std::vector<AxisSetting> grid(spec.grid.size());
    std::string grid_text;
    std::size_t rest = g;
    for (std::size_t a = spec.grid.size(); a-- > 0;) {
      const GridAxis& axis = spec.grid[a];
      grid[a] = {axis.key, axis.values[rest % axis.values.size()]};
      rest /= axis.values.size();
    }
    for (const AxisSetting& s : grid) grid_text += s.key + "=" + s.value.toml + "\n";
    const std::uint64_t grid_seed = mix_seed(spec.seed, fnv1a(grid_text));
    for (std::size_t sample = 0; sample < spec.samples; ++sample) {
      const std::uint64_t seed = mix_seed(grid_seed, sample);
      SplitMix64 rng(seed);
      std::vector<AxisSetting> settings = grid;
      for (const RandomAxis& axis : spec.random) settings.push_back({axis.key, drawn_value(axis, rng)});
      std::string identity = common;
      for (const AxisSetting& s : settings) identity += s.key + "=" + s.value.toml + "\n";
      identity += "seed=" + std::to_string(seed) + "\n";
      for (std::size_t c = 0; c < nc; ++c) {
        const std::size_t index = (g * spec.samples + sample) * nc + c;
        if (index % shard.count != shard.index - 1) continue;
        runs.push_back({index, hex16(fnv1a(identity + "controller=" + spec.controllers[c] + "\n")), spec.controllers[c],
                        seed, settings});
      }
    }
  }
  return runs;
}

std::string plan_fingerprint(const SweepSpec& spec) {
  std::string text = dump_scenario_toml(spec.base);
  for (const PlannedRun& r : plan_runs(spec)) text += r.id + "\n";
  return hex16(fnv1a(text));
}

std::string text_fingerprint(const std::string& text) { return hex16(fnv1a(text)); }

Scenario scenario_for(const SweepSpec& spec, const PlannedRun& run) {
  Scenario s = spec.base;
  // No source: the message is the run's failure reason as it stands.
  for (const AxisSetting& a : run.settings) apply_override(s, a.key + "=" + a.value.toml, "");
  select_controller(s, run.controller);
  return s;
}

}  // namespace ehagp
