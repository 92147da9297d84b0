// Scenario files and --set overrides (issue 2 "Configuration", issue 6 "Bad input"):
// the dump of every built-in scenario loads back to the same values, and every
// rejection path names the source, the line (when there is one), the key and
// what is allowed.

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <type_traits>
#include <unistd.h>
#include <variant>
#include <vector>

#include "ehagp/io/config_file.hpp"
#include "ehagp/io/errors.hpp"
#include "ehagp/scenario/scenario.hpp"
#include "ehagp/scenario/scenario_fields.hpp"
#include "support/gtest_param_name.hpp"

namespace ehagp {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------
// Field-by-field comparison through the one field list.

using FieldValue = std::variant<double, std::int64_t, std::uint64_t, std::string, std::vector<double>,
                                std::vector<std::string>>;

struct Field {
  std::string name;
  FieldValue value;
};

struct Collector {
  std::vector<Field>* out;
  template <class T>
  void operator()(const char* section, const char* key, T& member, const char* /*doc*/) {
    FieldValue v;
    if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::string> ||
                  std::is_same_v<T, std::vector<double>> || std::is_same_v<T, std::vector<std::string>>) {
      v = member;
    } else if constexpr (Mode<T>) {  // compared by name
      v = std::string(mode_name(member));
    } else if constexpr (std::is_same_v<T, std::vector<GpFeature>>) {
      std::vector<std::string> names;
      for (const GpFeature f : member) names.emplace_back(mode_name(f));
      v = names;
    } else if constexpr (std::is_signed_v<T>) {
      v = static_cast<std::int64_t>(member);
    } else {
      v = static_cast<std::uint64_t>(member);
    }
    out->push_back({std::string(section) + "." + key, std::move(v)});
  }
};

std::vector<Field> fields_of(Scenario s) {
  std::vector<Field> out;
  visit_scenario_fields(s, Collector{&out});
  return out;
}

// Bit-exact for doubles (so 0.0 and -0.0 differ, and a lossy dump is caught).
bool bit_equal(const FieldValue& a, const FieldValue& b) {
  if (a.index() != b.index()) return false;
  if (const auto* da = std::get_if<double>(&a)) {
    return std::bit_cast<std::uint64_t>(*da) == std::bit_cast<std::uint64_t>(std::get<double>(b));
  }
  if (const auto* va = std::get_if<std::vector<double>>(&a)) {
    const auto& vb = std::get<std::vector<double>>(b);
    if (va->size() != vb.size()) return false;
    for (std::size_t i = 0; i < va->size(); ++i) {
      if (std::bit_cast<std::uint64_t>((*va)[i]) != std::bit_cast<std::uint64_t>(vb[i])) return false;
    }
    return true;
  }
  return a == b;
}

void expect_same_fields(const Scenario& expected, const Scenario& actual) {
  const std::vector<Field> fe = fields_of(expected);
  const std::vector<Field> fa = fields_of(actual);
  ASSERT_EQ(fe.size(), fa.size());
  for (std::size_t i = 0; i < fe.size(); ++i) {
    ASSERT_EQ(fe[i].name, fa[i].name);
    EXPECT_TRUE(bit_equal(fe[i].value, fa[i].value)) << "field " << fe[i].name << " differs after the round trip";
  }
}

class BuiltinRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(BuiltinRoundTrip, DumpLoadsBackToTheSameValues) {
  const Scenario original = builtin_scenario(GetParam());
  const std::string dump = dump_scenario_toml(original);
  Scenario loaded;  // the defaults: every value of the dump must be applied onto it
  ASSERT_NO_THROW(apply_toml(loaded, dump, "dump.toml")) << dump;
  EXPECT_EQ(dump_scenario_toml(loaded), dump);
  expect_same_fields(original, loaded);
  // Every field of the list appears in the dump under its own key.
  for (const Field& f : fields_of(original)) {
    const std::string key = f.name.substr(f.name.find('.') + 1);
    EXPECT_NE(dump.find("\n" + key + " = "), std::string::npos) << f.name;
  }
}

// configs/<name>.toml is the dump of the built-in scenario, so a changed
// default or field doc cannot leave the shipped files stale. Regenerate with
//   ehagp config --scenario NAME --dump > configs/NAME.toml
TEST_P(BuiltinRoundTrip, ShippedConfigFileIsTheDump) {
  const fs::path file = fs::path(EHAGP_SOURCE_DIR) / "configs" / (GetParam() + ".toml");
  std::ifstream in(file, std::ios::binary);
  ASSERT_TRUE(in) << file;
  const std::string shipped((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(shipped, dump_scenario_toml(builtin_scenario(GetParam())))
      << file << " is stale: regenerate it with `ehagp config --scenario " << GetParam() << " --dump`";
}

INSTANTIATE_TEST_SUITE_P(AllBuiltins, BuiltinRoundTrip, ::testing::ValuesIn(builtin_scenario_names()), test::ParamName{});

TEST(ConfigRoundTrip, BuiltinScenariosAreDistinguishable) {
  // Guards the round-trip test itself: a loader that ignored every key would
  // leave the defaults, which differ from the tuned scenario in several fields.
  const std::vector<Field> def = fields_of(Scenario{});
  const std::vector<Field> tuned = fields_of(builtin_scenario("cobem2019-tuned"));
  ASSERT_EQ(def.size(), tuned.size());
  int differing = 0;
  for (std::size_t i = 0; i < def.size(); ++i) differing += bit_equal(def[i].value, tuned[i].value) ? 0 : 1;
  EXPECT_GE(differing, 3);
}

TEST(ConfigRoundTrip, UnusualValuesSurviveTheDump) {
  Scenario s;
  s.description = "quote \" backslash \\ tab \t and unicode \xC3\xA9";
  s.plant.load_mass_kg = 0.1 + 0.2;  // not the shortest decimal of 0.3
  s.controller.smc.f_hat = -0.0;
  s.controller.smc.b_hat = 1e-300;
  s.trajectory.offset_m = -1e-17;
  s.sensor.seed = 1234567890123ULL;
  s.controller.gp.features = {GpFeature::kS, GpFeature::kXdot, GpFeature::kUPrev};
  s.controller.gp.feature_scales = {1.0, 0.5, 3.0};
  s.controller.gp.hyper.lengthscales = {50.0, 1.0 / 3.0, 7.0};
  s.controller.differentiator.discretization = LevantDiscretization::kImplicit;
  s.controller.nominal_model = true;
  ASSERT_NO_THROW(s.validate());
  Scenario loaded;
  ASSERT_NO_THROW(apply_toml(loaded, dump_scenario_toml(s), "dump.toml"));
  expect_same_fields(s, loaded);
}

TEST(ConfigApply, AbsentKeysKeepTheirValues) {
  Scenario s = builtin_scenario("cobem2019-tuned");
  apply_toml(s, "[controller]\nlambda = 30\n", "part.toml");  // an integer for a double is fine
  EXPECT_EQ(s.controller.smc.lambda, 30.0);
  EXPECT_EQ(s.controller.smc.b_hat, builtin_scenario("cobem2019-tuned").controller.smc.b_hat);
  EXPECT_EQ(s.name, "cobem2019-tuned");
}

// ---------------------------------------------------------------------------
// Rejection paths of apply_toml.

struct BadToml {
  const char* label;
  const char* text;
  int line;  // 0: the message need not name a line
  std::vector<std::string> fragments;  // key, value and allowed-range fragments
};

void PrintTo(const BadToml& b, std::ostream* os) { *os << b.label; }

class ConfigRejects : public ::testing::TestWithParam<BadToml> {};

TEST_P(ConfigRejects, WithAMessageNamingSourceLineKeyAndRange) {
  const BadToml& c = GetParam();
  Scenario s = builtin_scenario("cobem2019-tuned");
  const std::string before = dump_scenario_toml(s);
  try {
    apply_toml(s, c.text, "bad.toml");
    FAIL() << "accepted:\n" << c.text;
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    if (c.line > 0) {
      EXPECT_EQ(msg.rfind("bad.toml:" + std::to_string(c.line) + ": ", 0), 0U) << msg;
    } else {
      EXPECT_EQ(msg.rfind("bad.toml", 0), 0U) << msg;
    }
    for (const std::string& f : c.fragments) EXPECT_NE(msg.find(f), std::string::npos) << "missing \"" << f << "\" in: " << msg;
  }
  // A rejected file changes nothing.
  EXPECT_EQ(dump_scenario_toml(s), before);
}

const BadToml kBadToml[] = {
    {"unknown_key", "[plant]\nload_mass_kg = 10.0\nfoo = 1\n", 3,
     {"plant.foo", "is not a known key", "load_mass_kg", "supply_pressure_Pa"}},
    {"unknown_section", "[plnt]\nload_mass_kg = 10.0\n", 1, {"[plnt]", "not a known section", "plant", "controller"}},
    {"top_level_value", "lambda = 30.0\n", 1, {"lambda", "top level", "[section]"}},
    {"string_for_number", "[controller]\n\nlambda = \"30\"\n", 3, {"controller.lambda", "a string", "must be a number", "> 0"}},
    {"float_for_integer", "[gp]\nwindow = 30.5\n", 2, {"gp.window", "a float", "must be an integer", ">= 1"}},
    {"whole_float_for_integer", "[differentiator]\norder = 2.0\n", 2, {"differentiator.order", "must be an integer"}},
    {"array_for_scalar", "[controller]\nphi = [0.8]\n", 2, {"controller.phi", "an array", "must be a number"}},
    {"table_for_scalar", "[controller]\nphi = { a = 1 }\n", 2, {"controller.phi", "a table"}},
    {"bool_for_number", "[plant]\nload_mass_kg = true\n", 2, {"plant.load_mass_kg", "a boolean"}},
    {"number_for_string", "[trajectory]\nkind = 3\n", 2, {"trajectory.kind", "must be a string"}},
    {"integer_for_bool", "[controller]\nnominal_model = 1\n", 2, {"controller.nominal_model", "an integer"}},
    {"string_for_bool", "[controller]\nnominal_model = \"true\"\n", 2, {"controller.nominal_model", "a string"}},
    {"nan", "[controller]\nlambda = nan\n", 2, {"controller.lambda", "finite"}},
    {"inf", "[plant]\nload_mass_kg = inf\n", 2, {"plant.load_mass_kg", "finite"}},
    {"minus_inf", "[simulation]\n\n\nduration_s = -inf\n", 4, {"simulation.duration_s", "finite"}},
    {"nan_in_array", "[gp]\nlengthscales = [nan]\n", 2, {"gp.lengthscales[0]", "finite"}},
    {"negative_mass", "[plant]\nload_mass_kg = -50.0\n", 2, {"plant.load_mass_kg", "-50", "> 0"}},
    {"zero_density", "[plant]\nsupply_pressure_Pa = 7e6\nfluid_density_kg_m3 = 0.0\n", 3,
     {"plant.fluid_density_kg_m3", "= 0", "> 0"}},
    {"zero_volume", "[plant]\ntotal_volume_m3 = 0.0\n", 2, {"plant.total_volume_m3", "> 0"}},
    {"negative_damping", "[plant]\nload_damping_Ns_m = -1.0\n", 2, {"plant.load_damping_Ns_m", ">= 0"}},
    {"deadzone_crossed", "[plant]\ndeadzone_left_V = 1.0\ndeadzone_right_V = 0.5\n", 2,
     {"plant.deadzone_left_V", "plant.deadzone_right_V", "less than"}},
    {"deadzone_equal", "[plant]\ndeadzone_left_V = 0.9\n", 2, {"plant.deadzone_left_V", "less than"}},
    {"phi_zero", "[controller]\nphi = 0.0\n", 2, {"controller.phi", "= 0", "> 0"}},
    {"phi_negative", "[controller]\nphi = -0.8\n", 2, {"controller.phi", "-0.8", "> 0"}},
    {"lambda_zero", "[controller]\nlambda = 0\n", 2, {"controller.lambda", "> 0"}},
    {"lambda_negative", "[controller]\nlambda = -25.0\n", 2, {"controller.lambda", "-25", "> 0"}},
    {"b_hat_zero", "[controller]\nb_hat = 0.0\n", 2, {"controller.b_hat", "non-zero"}},
    {"window_zero", "[gp]\nwindow = 0\n", 2, {"gp.window", "= 0", ">= 1"}},
    {"window_negative", "[gp]\nwindow = -3\n", 2, {"gp.window", "-3", "out of range"}},
    {"seed_negative", "[sensor]\nseed = -1\n", 2, {"sensor.seed", "out of range"}},
    {"ratio_not_integer", "[simulation]\nsim_rate_hz = 500.0\ncontrol_rate_hz = 300.0\n", 2,
     {"simulation.sim_rate_hz", "simulation.control_rate_hz", "500 / 300", "integer"}},
    {"control_faster_than_sim", "[simulation]\nsim_rate_hz = 100.0\ncontrol_rate_hz = 500.0\n", 3,
     {"simulation.control_rate_hz", "500"}},
    {"duration_negative", "[simulation]\nduration_s = -1.0\n", 2, {"simulation.duration_s", "[0, 1e+06]"}},
    {"noise_negative", "[sensor]\nnoise_std_m = -1e-6\n", 2, {"sensor.noise_std_m", ">= 0"}},
    {"trajectory_beyond_stroke", "[trajectory]\namplitude_m = 1.5\n", 0,
     {"trajectory", "3", "divergence.max_abs_position_m", "2"}},
    {"stroke_below_trajectory", "[divergence]\nmax_abs_position_m = 0.3\n", 0,
     {"0.4", "divergence.max_abs_position_m", "0.3"}},
    {"p2p_beyond_stroke", "[trajectory]\nkind = \"point-to-point\"\nend_m = -2.5\n", 0,
     {"2.5", "divergence.max_abs_position_m"}},
    {"unknown_trajectory_kind", "[trajectory]\nkind = \"triangle\"\n", 2,
     {"trajectory.kind", "triangle", "cosine", "sine", "point-to-point"}},
    {"unknown_compensator", "[controller]\ncompensator = \"magic\"\n", 2,
     {"controller.compensator", "magic", "none", "gp", "oracle"}},
    {"unknown_label", "[controller]\nlabel = \"guess\"\n", 2, {"controller.label", "guess", "estimate-difference"}},
    {"unknown_boundary_layer", "[controller]\nboundary_layer = \"wide\"\n", 2,
     {"controller.boundary_layer", "wide", "fixed", "sampled"}},
    {"unknown_integrator", "[simulation]\nintegrator = \"euler\"\n", 2, {"simulation.integrator", "euler", "rk4", "cvode"}},
    {"unknown_discretization", "[differentiator]\ndiscretization = \"rk\"\n", 2,
     {"differentiator.discretization", "rk", "euler", "proper", "implicit"}},
    {"unknown_differentiator_kind", "[differentiator]\nkind = \"kalman\"\n", 2,
     {"differentiator.kind", "kalman", "levant"}},
    {"differentiator_order_high", "[differentiator]\norder = 9\n", 2, {"differentiator.order", "9", "[1, 5]"}},
    {"differentiator_order_low", "[differentiator]\norder = 1\n", 2, {"differentiator.order", ">= 2"}},
    {"unknown_feature", "[gp]\nfeatures = [\"s\", \"q\"]\nfeature_scales = [1.0, 1.0]\n", 2,
     {"gp.features", "\"q\"", "u_prev"}},
    {"duplicate_feature", "[gp]\nfeatures = [\"s\", \"s\"]\nfeature_scales = [1.0, 1.0]\n", 2, {"gp.features", "twice"}},
    {"feature_scales_count", "[gp]\nfeature_scales = [1.0, 2.0]\n", 2, {"gp.feature_scales", "2 entries", "one per"}},
    {"feature_scale_zero", "[gp]\nfeature_scales = [0.0]\n", 2, {"gp.feature_scales[0]", "> 0"}},
    {"duplicate_key", "[controller]\nlambda = 1.0\nlambda = 2.0\n", 3, {}},
    {"duplicate_section", "[plant]\nload_mass_kg = 1.0\n[controller]\nphi = 1.0\n[plant]\nload_mass_kg = 2.0\n", 5, {}},
    {"syntax_error", "[controller\nlambda = 1.0\n", 1, {}},
    {"bad_value_syntax", "[controller]\nlambda = 1.0.0\n", 2, {}},
};

INSTANTIATE_TEST_SUITE_P(AllPaths, ConfigRejects, ::testing::ValuesIn(kBadToml),
                         [](const auto& param_info) { return std::string(param_info.param.label); });

// The GP hyperparameters are validated by the gp piece, whose messages say
// "noise_std" / "lengthscales" / "window policy" without the "gp." section:
// the loader then cannot locate the line either (TomlLoader::where matches
// field names as message prefixes). Issue 6 wants the key and the line.
// These rows are expected to fail until the messages carry the full key.
const BadToml kBadGpToml[] = {
    {"gp_noise_negative", "[gp]\nnoise_std = -0.1\n", 2, {"gp.noise_std", ">= 0"}},
    {"gp_signal_zero", "[gp]\nsignal_std = 0.0\n", 2, {"gp.signal_std", "> 0"}},
    {"gp_lengthscale_zero", "[gp]\nlengthscales = [0.0]\n", 2, {"gp.lengthscales", "> 0"}},
    {"gp_lengthscales_count", "[gp]\nlengthscales = [1.0, 2.0]\n", 2, {"gp.lengthscales", "2 entries"}},
    {"gp_unknown_policy", "[gp]\npolicy = \"lifo\"\n", 2, {"gp.policy", "lifo", "fifo"}},
};

INSTANTIATE_TEST_SUITE_P(GpMessages, ConfigRejects, ::testing::ValuesIn(kBadGpToml),
                         [](const auto& param_info) { return std::string(param_info.param.label); });

// BUG: sections that reuse a struct validated with hard-coded key prefixes
// name the wrong key, so the loader cannot find the line either:
//  - [nominal] (EhaParams::validate, src/plant/eha_params.cpp, called from
//    ControllerParams::validate in src/control/controller.cpp) reports
//    "plant.load_mass_kg = -1 ..." for nominal.load_mass_kg;
//  - [jerk_differentiator] (DifferentiatorParams::validate,
//    src/estimate/differentiator.cpp) reports "differentiator.order = 9 ...".
// Expected to fail until the messages carry the section they came from.
const BadToml kWrongSectionToml[] = {
    {"nominal_mass_negative", "[controller]\nnominal_model = true\n[nominal]\nload_mass_kg = -1.0\n", 4,
     {"nominal.load_mass_kg", "> 0"}},
    {"jerk_differentiator_order", "[controller]\nlabel = \"jerk-differentiator\"\n[jerk_differentiator]\norder = 9\n", 4,
     {"jerk_differentiator.order", "[1, 5]"}},
};

INSTANTIATE_TEST_SUITE_P(WrongSection, ConfigRejects, ::testing::ValuesIn(kWrongSectionToml),
                         [](const auto& param_info) { return std::string(param_info.param.label); });

TEST(ConfigRejects, DuplicateKeyIsAParseErrorNamingTheKey) {
  Scenario s;
  try {
    apply_toml(s, "[controller]\nlambda = 1.0\nlambda = 2.0\n", "dup.toml");
    FAIL() << "duplicate key accepted";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("dup.toml:3: ", 0), 0U) << msg;
    EXPECT_NE(msg.find("lambda"), std::string::npos) << msg;
  }
}

// ---------------------------------------------------------------------------
// load_scenario_file: missing, empty and binary files.

class TempDir {
 public:
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "ehagp_io_test_XXXXXX").string();
    path_ = mkdtemp(tmpl.data());
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string file(const std::string& name, const std::string& content) const {
    const std::string p = (path_ / name).string();
    std::ofstream(p, std::ios::binary) << content;
    return p;
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string load_error(const std::string& path) {
  try {
    load_scenario_file(path, Scenario{});
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(LoadScenarioFile, ReadsAFile) {
  TempDir dir;
  const std::string p = dir.file("ok.toml", "[controller]\nlambda = 40.0\n");
  const Scenario s = load_scenario_file(p, builtin_scenario("cobem2019-tuned"));
  EXPECT_EQ(s.controller.smc.lambda, 40.0);
  EXPECT_EQ(s.controller.smc.b_hat, 380.0);  // from the base
}

TEST(LoadScenarioFile, MissingFile) {
  TempDir dir;
  const std::string p = (dir.path() / "nope.toml").string();
  const std::string msg = load_error(p);
  EXPECT_EQ(msg.rfind(p, 0), 0U) << msg;
  EXPECT_NE(msg.find("cannot open"), std::string::npos) << msg;
}

TEST(LoadScenarioFile, EmptyAndBlankFiles) {
  TempDir dir;
  for (const char* content : {"", "   \n\t\r\n\n"}) {
    const std::string p = dir.file("empty.toml", content);
    const std::string msg = load_error(p);
    EXPECT_EQ(msg.rfind(p, 0), 0U) << msg;
    EXPECT_NE(msg.find("empty"), std::string::npos) << msg;
  }
}

TEST(LoadScenarioFile, CommentOnlyFileIsValid) {
  // Not empty by the loader's rule: a file of comments is a valid TOML document with no keys.
  TempDir dir;
  const std::string p = dir.file("comments.toml", "# nothing to change\n");
  EXPECT_NO_THROW(load_scenario_file(p, Scenario{}));
}

TEST(LoadScenarioFile, BinaryFile) {
  TempDir dir;
  const std::string p = dir.file("bin.toml", std::string("[plant]\nload_mass_kg = 1\0\x01\x02\xff", 25));
  const std::string msg = load_error(p);
  EXPECT_EQ(msg.rfind(p, 0), 0U) << msg;
  EXPECT_NE(msg.find("NUL"), std::string::npos) << msg;
}

TEST(LoadScenarioFile, ErrorsNameTheFileAndLine) {
  TempDir dir;
  const std::string p = dir.file("bad.toml", "# comment\n[controller]\nlambda = 1.0\nphi = -2.0\n");
  const std::string msg = load_error(p);
  EXPECT_EQ(msg.rfind(p + ":4: controller.phi", 0), 0U) << msg;
  EXPECT_NE(msg.find("> 0"), std::string::npos) << msg;
}

TEST(LoadScenarioFile, InvalidUtf8IsRejected) {
  TempDir dir;
  const std::string p = dir.file("latin1.toml", "[scenario]\nname = \"caf\xe9\"\n");
  const std::string msg = load_error(p);
  EXPECT_EQ(msg.rfind(p + ":2:", 0), 0U) << msg;
}

// ---------------------------------------------------------------------------
// apply_override.

TEST(ApplyOverride, Number) {
  Scenario s;
  apply_override(s, "controller.lambda=30");
  EXPECT_EQ(s.controller.smc.lambda, 30.0);
  apply_override(s, "plant.load_mass_kg=62.5");
  EXPECT_EQ(s.plant.load_mass_kg, 62.5);
  apply_override(s, "gp.window=12");
  EXPECT_EQ(s.controller.gp.window, 12U);
}

TEST(ApplyOverride, BareWordIsAString) {
  Scenario s;
  apply_override(s, "trajectory.kind=sine");
  EXPECT_EQ(s.trajectory.kind, TrajectoryKind::kSine);
  apply_override(s, "trajectory.kind=\"point-to-point\"");
  EXPECT_EQ(s.trajectory.kind, TrajectoryKind::kPointToPoint);
  apply_override(s, "controller.boundary_layer=sampled");
  EXPECT_EQ(s.controller.smc.boundary_layer, BoundaryLayer::kSampled);
  apply_override(s, "differentiator.discretization=euler");
  EXPECT_EQ(s.controller.differentiator.discretization, LevantDiscretization::kExplicitEuler);
}

TEST(ApplyOverride, ArrayWithTwoFeatures) {
  Scenario s;
  s.controller.gp.features = {GpFeature::kS, GpFeature::kX};
  s.controller.gp.feature_scales = {1.0, 1.0};
  apply_override(s, "gp.lengthscales=[1.0, 2.0]");
  EXPECT_EQ(s.controller.gp.hyper.lengthscales, (std::vector<double>{1.0, 2.0}));
  apply_override(s, "gp.features=[\"xdot\", \"s\"]");
  EXPECT_EQ(s.controller.gp.features, (std::vector<GpFeature>{GpFeature::kXdot, GpFeature::kS}));
}

TEST(ApplyOverride, ScalarForAListIsAListOfOne) {
  Scenario s;
  apply_override(s, "gp.lengthscales=7.5");
  EXPECT_EQ(s.controller.gp.hyper.lengthscales, (std::vector<double>{7.5}));
}

std::string override_error(Scenario& s, const std::string& a) {
  try {
    apply_override(s, a);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ApplyOverride, Rejections) {
  struct Row {
    const char* assignment;
    std::vector<std::string> fragments;
  };
  const Row rows[] = {
      {"foo", {"--set", "expected section.key=value"}},
      {"controller.lambda", {"--set", "expected section.key=value"}},
      {"lambda=30", {"--set", "expected section.key=value"}},
      {".lambda=30", {"--set", "expected section.key=value"}},
      {"controller.=30", {"--set", "expected section.key=value"}},
      {"a.b=1", {"--set", "[a]", "not a known section"}},
      {"controller.nope=1", {"--set", "controller.nope", "not a known key", "lambda"}},
      {"controller.lambda=-1", {"--set", "controller.lambda", "-1", "> 0"}},
      {"controller.lambda=abc", {"--set", "controller.lambda", "must be a number"}},
      {"controller.lambda=nan", {"--set", "controller.lambda", "finite"}},
      {"gp.window=2.5", {"--set", "gp.window", "must be an integer"}},
      {"trajectory.kind=triangle", {"--set", "trajectory.kind", "triangle", "cosine"}},
      {"simulation.control_rate_hz=300", {"--set", "integer"}},
      {"gp.features=[\"s\", \"x\"]", {"--set", "gp.feature_scales", "one per"}},
  };
  for (const Row& r : rows) {
    Scenario s = builtin_scenario("cobem2019-tuned");
    const std::string before = dump_scenario_toml(s);
    const std::string msg = override_error(s, r.assignment);
    EXPECT_EQ(msg.rfind("--set", 0), 0U) << r.assignment << ": " << msg;
    for (const std::string& f : r.fragments) {
      EXPECT_NE(msg.find(f), std::string::npos) << r.assignment << ": missing \"" << f << "\" in: " << msg;
    }
    EXPECT_EQ(dump_scenario_toml(s), before) << r.assignment << " changed the scenario";
  }
}

// Regression: the table handed to apply_table is built in code, so its nodes
// have source line 0; messages once started "--set:0: ...", which locates
// nothing. Expected "--set: ..." (or "--set <assignment>: ...").
TEST(ApplyOverride, MessagesCarryNoLineZero) {
  for (const char* a : {"a.b=1", "controller.nope=1", "controller.lambda=-1", "controller.lambda=abc"}) {
    Scenario s;
    const std::string msg = override_error(s, a);
    EXPECT_EQ(msg.find("--set:0:"), std::string::npos) << msg;
    EXPECT_EQ(msg.rfind("--set: ", 0) == 0 || msg.rfind(std::string("--set ") + a, 0) == 0, true) << msg;
  }
}

TEST(ApplyOverrides, RelatedFieldsTogether) {
  // One at a time, gp.features = [s, x] fails (one scale for two features);
  // applied together with the scales and lengthscales, the set is valid.
  Scenario s;
  apply_overrides(s, {"gp.features=[\"s\", \"x\"]", "gp.feature_scales=[1.0, 2.0]", "gp.lengthscales=[5.0, 6.0]"});
  EXPECT_EQ(s.controller.gp.features, (std::vector<GpFeature>{GpFeature::kS, GpFeature::kX}));
  EXPECT_EQ(s.controller.gp.feature_scales, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(s.controller.gp.hyper.lengthscales, (std::vector<double>{5.0, 6.0}));
}

TEST(ApplyOverrides, LastValueWins) {
  Scenario s;
  apply_overrides(s, {"controller.lambda=10", "controller.phi=0.5", "controller.lambda=20"});
  EXPECT_EQ(s.controller.smc.lambda, 20.0);
  EXPECT_EQ(s.controller.smc.phi, 0.5);
}

TEST(ApplyOverrides, OneBadAssignmentAppliesNothing) {
  Scenario s;
  const std::string before = dump_scenario_toml(s);
  EXPECT_THROW(apply_overrides(s, {"controller.lambda=10", "controller.phi=-1"}), ConfigError);
  EXPECT_THROW(apply_overrides(s, {"controller.lambda=10", "nonsense"}), ConfigError);
  EXPECT_EQ(dump_scenario_toml(s), before);
}

TEST(ApplyOverride, TwoLengthscalesWithOneFeature) {
  // The gp piece's message says "lengthscales has 2 entries" (see kBadGpToml):
  // only the value part is asserted here; the key is asserted in GpMessages.
  Scenario s;
  const std::string msg = override_error(s, "gp.lengthscales=[1.0, 2.0]");
  EXPECT_EQ(msg.rfind("--set", 0), 0U) << msg;
  EXPECT_NE(msg.find("lengthscales"), std::string::npos) << msg;
  EXPECT_NE(msg.find("2 entries"), std::string::npos) << msg;
  EXPECT_EQ(s.controller.gp.hyper.lengthscales, (std::vector<double>{50.0}));
}

}  // namespace
}  // namespace ehagp
