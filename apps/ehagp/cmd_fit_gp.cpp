// `ehagp fit-gp LOG.csv`: the GP hyperparameters (sigma_eps, sigma_f, gamma of
// eqs. 6, 14) that maximize the log marginal likelihood of the pairs the
// controller trained on in a logged run, printed and written as a [gp] TOML
// snippet for --config.

#include <chrono>
#include <cmath>
#include <functional>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "command.hpp"
#include "fit_check.hpp"
#include "ehagp/common/field_error.hpp"
#include "ehagp/control/controller.hpp"
#include "ehagp/control/controller_modes.hpp"
#include "ehagp/control/gp_features.hpp"
#include "ehagp/control/training_pair.hpp"
#include "ehagp/gp/hyperparameter_fit.hpp"
#include "ehagp/record/atomic_file.hpp"
#include "ehagp/io/config_file.hpp"
#include "ehagp/io/errors.hpp"
#include "ehagp/io/fit_warnings.hpp"
#include "ehagp/io/file_roles.hpp"
#include "ehagp/io/log_table.hpp"
#include "ehagp/io/logged_training_set.hpp"
#include "ehagp/common/text.hpp"
#include "progress_throttle.hpp"

namespace ehagp::cli {
namespace {

namespace fs = std::filesystem;

// As typed; fit_gp resolves the names through the name tables of GpFeature and GpPriorMean.
struct FitGpOptions {
  std::string log;
  std::vector<std::string> features{"s"};
  std::vector<double> scales;  // empty: 1 / std of each feature
  std::size_t max_points = 1000;
  std::size_t restarts = 5;
  std::size_t screening_points = 300;
  std::uint64_t seed = 1;
  bool isotropic = false;
  // held-input: the run used gp.prior_mean = held-input, so the GP's targets are
  // label + b_hat u[k-1] (the jerk the input does not explain); b_hat is the run's.
  std::string prior_mean = "zero";
  double b_hat = 0.0;
  std::string out;
  bool check = false;     // --check: the closed loop before and after (fit_check.hpp)
  std::string scenario;   // --scenario for --check when no config.toml is beside the log
  bool prior_mean_given = false;  // --prior-mean / --b-hat on the command line: they win over config.toml
  bool b_hat_given = false;
};

// The run's gp.prior_mean and b_hat from the config.toml beside its log.csv (the
// run folder's effective configuration), where the command line did not give them.
FitGpOptions with_run_config(FitGpOptions o) {
  const fs::path config = fs::path(o.log).parent_path() / "config.toml";
  if ((o.prior_mean_given && o.b_hat_given) || !fs::is_regular_file(config)) return o;
  const Scenario run = load_scenario_file(config.string(), Scenario{});
  if (!o.prior_mean_given) o.prior_mean = std::string(mode_name(run.controller.gp.prior_mean));
  if (!o.b_hat_given) {
    o.b_hat = SmcController(run.controller, run.trajectory, 1.0 / run.simulation.control_rate_hz).b_hat();
  }
  std::cerr << "fit-gp: prior mean " << o.prior_mean << ", b_hat " << shortest_double(o.b_hat) << " from "
            << config.string() << "\n";
  return o;
}

std::string toml_array(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + toml_float(v[i]);
  return s + "]";
}

std::string toml_array(const std::vector<std::string>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + quote(v[i]);
  return s + "]";
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

// 1 / std of each column, or the given scales; throws for a constant column or a bad --scales.
std::vector<double> feature_scales(const FitGpOptions& o, const std::vector<GpFeature>& features,
                                   const LoggedGpPairs& pairs) {
  if (!o.scales.empty()) {
    if (o.scales.size() != o.features.size()) {
      throw ConfigError("--scales has " + std::to_string(o.scales.size()) + " values: it needs one per feature (" +
                        std::to_string(o.features.size()) + ": " + join(o.features) + ")");
    }
    try {
      FeatureMap(features, o.scales);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(std::string("--scales: ") + e.what());
    }
    return o.scales;
  }
  return standardizing_scales(pairs, o.features, o.log);
}

struct Coverage {
  double loo = 0.0;     // labels within 2 sigma of the leave-one-out prediction (noise included)
  double d_true = NAN;  // d_true within 2 sigma_latent of the posterior mean (the run's metric), in-sample
  std::size_t d_true_count = 0;
};

Coverage coverage(const GpTrainingSet& data, const GpHyperparameters& hp, const Eigen::VectorXd& d_true) {
  const TrainingPosterior post = training_posterior(data, hp);
  Coverage c;
  std::size_t loo = 0, truth = 0;
  for (Eigen::Index i = 0; i < data.targets.size(); ++i) {
    if (std::abs(data.targets(i) - post.loo_mean(i)) <= 2.0 * std::sqrt(post.loo_variance(i))) ++loo;
    if (!std::isfinite(d_true(i))) continue;
    ++c.d_true_count;
    if (std::abs(d_true(i) - post.mean(i)) <= 2.0 * std::sqrt(std::max(post.latent_variance(i), 0.0))) ++truth;
  }
  c.loo = static_cast<double>(loo) / static_cast<double>(data.targets.size());
  if (c.d_true_count > 0) c.d_true = static_cast<double>(truth) / static_cast<double>(c.d_true_count);
  return c;
}

// max |dL/dtheta_j| over the theta_j strictly inside the box (at a bound it need not vanish).
double interior_gradient(const GpFitResult& fit) {
  const Eigen::VectorXd theta = to_log_parameters(fit.hyperparameters);
  const Eigen::VectorXd lo = to_log_parameters(fit.bounds.lower), hi = to_log_parameters(fit.bounds.upper);
  double g = 0.0;
  for (Eigen::Index j = 0; j < theta.size(); ++j) {
    if (theta(j) > lo(j) && theta(j) < hi(j)) g = std::max(g, std::abs(fit.gradient(j)));
  }
  return g;
}

// Hyperparameters at a bound of the search box, as advice.
std::string bound_notes(const GpFitResult& fit, const std::vector<std::string>& features) {
  const Eigen::VectorXd theta = to_log_parameters(fit.hyperparameters);
  const Eigen::VectorXd lo = to_log_parameters(fit.bounds.lower), hi = to_log_parameters(fit.bounds.upper);
  const Eigen::Index last = theta.size() - 1;
  std::ostringstream os;
  for (Eigen::Index j = 0; j <= last; ++j) {
    const bool at_lo = theta(j) <= lo(j), at_hi = theta(j) >= hi(j);
    if (!at_lo && !at_hi) continue;
    const std::string side = at_lo ? "lower" : "upper";
    if (j == 0) {
      os << "note: signal_std is at its " << side << " bound\n";
    } else if (j == last) {
      os << "note: noise_std is at its " << side << " bound\n";
    } else {
      const std::string name = theta.size() == 3 ? "the lengthscale" : "the lengthscale of " + features[j - 1];
      os << "note: " << name << " is at its " << side << " bound"
         << (at_hi ? " (the labels are flat or nearly linear along it: an RBF kernel stretched to its limit)" : "")
         << "\n";
    }
  }
  return os.str();
}

std::string snippet(const FitGpOptions& o, GpPriorMean prior_mean, const GpFitResult& fit,
                    const std::vector<double>& scales, std::size_t points, const Coverage& cov) {
  const GpHyperparameters& hp = fit.hyperparameters;
  std::ostringstream os;
  os << "# GP hyperparameters fitted by `ehagp fit-gp` to " << o.log << " (" << points
     << " pairs): log marginal likelihood " << shortest_double(fit.log_marginal_likelihood)
     << ", leave-one-out 2-sigma coverage " << shortest_double(cov.loo) << ".\n"
     << "# Lengthscales are in units of the scaled features (feature_scales x signal).\n"
     << "# To apply them over a built-in scenario, put on top of this file\n"
     << "#   [scenario]\n"
     << "#   base = \"cobem2019-tuned\"\n"
     << "# and run `ehagp run --config THIS_FILE`; without it --config applies them over the paper's\n"
     << "# defaults. Or pass the keys with --set:\n"
     << "#   ehagp run --scenario cobem2019-tuned --set gp.noise_std=" << toml_float(hp.noise_std)
     << " --set gp.signal_std=" << toml_float(hp.signal_std) << " \\\n"
     << "#     --set 'gp.lengthscales=" << toml_array(hp.lengthscales) << "' --set 'gp.features="
     << toml_array(o.features) << "' --set 'gp.feature_scales=" << toml_array(scales) << "'\n"
     << "[gp]\n"
     << "noise_std = " << toml_float(hp.noise_std) << "\n"
     << "signal_std = " << toml_float(hp.signal_std) << "\n"
     << "lengthscales = " << toml_array(hp.lengthscales) << "\n"
     << "features = " << toml_array(o.features) << "\n"
     << "feature_scales = " << toml_array(scales) << "\n"
     << "prior_mean = \"" << mode_name(prior_mean) << "\"\n";
  return os.str();
}

// fit_warnings on stderr, in the CLI's words.
std::string useless_fit_warning(const GpHyperparameters& hp, const LoggedGpPairs& pairs, bool held) {
  const FitWarnings w =
      fit_warnings(hp, pairs, held, {" (try --check)", "--prior-mean held-input", "--set gp.prior_mean=held-input"});
  std::string text;
  if (!w.explains_little.empty()) text += "fit-gp: warning: " + w.explains_little + "\n";
  if (!w.held_input_advice.empty()) text += "fit-gp: " + w.held_input_advice + "\n";
  return text;
}

// Progress on stderr, at most one line a second (the first after a second).
std::function<void(const GpFitProgress&)> throttled_progress() {
  const auto start = std::chrono::steady_clock::now();
  auto throttle = std::make_shared<ProgressThrottle>(std::chrono::seconds(1), start);
  return [start, throttle](const GpFitProgress& p) {
    if (!throttle->due(p.done >= p.total)) return;
    const auto now = std::chrono::steady_clock::now();
    std::cerr << "fit-gp: " << (p.refining ? "refinement" : "restart") << ", " << p.done << " of " << p.total
              << " searches done, " << fixed(std::chrono::duration<double>(now - start).count(), 1) << " s\n";
  };
}

int fit_gp(const FitGpOptions& given) {
  const FitGpOptions o = with_run_config(given);
  std::vector<GpFeature> features;
  try {
    for (const std::string& name : o.features) features.push_back(parse_mode<GpFeature>("--features", name));
    FeatureMap(features, std::vector<double>(features.size(), 1.0));  // count, duplicates
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("--features: ") + e.what());
  }
  if (o.max_points < 2) throw ConfigError("--max-points = " + std::to_string(o.max_points) + ": it must be >= 2");
  if (o.restarts < 1) throw ConfigError("--restarts = 0: it must be >= 1");
  GpPriorMean prior_mean = GpPriorMean::kZero;
  try {
    prior_mean = parse_mode<GpPriorMean>("--prior-mean", o.prior_mean);
  } catch (const FieldError& e) {
    throw ConfigError(e.what());
  }
  const bool held = prior_mean == GpPriorMean::kHeldInput;
  if (held && !(std::isfinite(o.b_hat) && o.b_hat != 0.0)) {
    throw ConfigError("--prior-mean held-input needs the run's b_hat (finite, non-zero): --b-hat, or a config.toml beside the log");
  }

  refuse_outputs_over_inputs({{o.out, "--out"}},
                             {{o.log, "the log"},
                              {(fs::path(o.log).parent_path() / "config.toml").string(), "the run's config.toml"},
                              {o.scenario, "--scenario"}});
  const LogTable table = LogTable::read_file(o.log, log_columns_for_pairs(features));
  const LoggedGpPairs pairs = logged_gp_pairs(table, features, o.log);
  if (pairs.labels.size() < 2) throw InputError(o.log + ": only one complete pair: nothing to fit");
  const std::vector<double> scales = feature_scales(o, features, pairs);
  Eigen::VectorXd d_true;
  const GpTrainingSet data = logged_training_set(pairs, scales, o.max_points, held ? o.b_hat : 0.0, d_true);

  GpFitOptions fit_options;
  fit_options.ard = !o.isotropic;
  fit_options.restarts = o.restarts;
  fit_options.seed = o.seed;
  fit_options.screening_points = o.screening_points;
  fit_options.progress = throttled_progress();
  GpFitResult fit;
  try {
    fit = fit_hyperparameters(data, fit_options);
  } catch (const std::invalid_argument& e) {
    throw InputError(o.log + ": " + e.what());
  }
  const Coverage cov = coverage(data, fit.hyperparameters, d_true);

  const GpHyperparameters& hp = fit.hyperparameters;
  std::cout << "fit-gp: " << o.log << ": " << data.size() << " of " << pairs.labels.size() << " pairs ("
            << pairs.ticks << " ticks), features " << join(o.features) << ", scales " << toml_array(scales) << "\n"
            << "  noise_std    = " << shortest_double(hp.noise_std) << "\n"
            << "  signal_std   = " << shortest_double(hp.signal_std) << "\n"
            << "  lengthscales = " << toml_array(hp.lengthscales) << "\n"
            << "  log marginal likelihood = " << shortest_double(fit.log_marginal_likelihood) << " (restart "
            << fit.best_restart + 1 << " of " << fit.restarts.size() << ", " << fit.iterations << " iterations, "
            << (fit.converged ? "converged" : "NOT converged") << (fit.screened ? ", screened" : "")
            << ", max |dL/dlog theta| inside the box = " << shortest_double(interior_gradient(fit)) << ")\n"
            << "  2-sigma coverage of the labels, leave-one-out = " << shortest_double(cov.loo) << "\n";
  if (cov.d_true_count > 0) {
    std::cout << "  2-sigma coverage of d_true by the latent band, in-sample = " << shortest_double(cov.d_true)
              << "\n";
  }
  std::cout << bound_notes(fit, o.features);
  std::cerr << useless_fit_warning(hp, pairs, held);
  const std::string text = snippet(o, prior_mean, fit, scales, data.size(), cov);
  if (o.out.empty()) {
    std::cout << "\n" << text;
  } else {
    write_file_atomically(o.out, text);
    std::cerr << "fit-gp: wrote " << o.out << "\n";
  }
  if (o.check) {
    std::vector<std::string> fitted{"gp.noise_std=" + toml_float(hp.noise_std),
                                    "gp.signal_std=" + toml_float(hp.signal_std),
                                    "gp.lengthscales=" + toml_array(hp.lengthscales),
                                    "gp.features=" + toml_array(o.features),
                                    "gp.feature_scales=" + toml_array(scales),
                                    "gp.prior_mean=" + quote(mode_name(prior_mean))};
    std::cout << "\n" << check_fit(o.log, o.scenario, fitted);
  }
  return kExitOk;
}

}  // namespace

void add_fit_gp_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<FitGpOptions>();
  CLI::App* cmd = app.add_subcommand(
      "fit-gp", "fit the GP hyperparameters to a logged run by maximum marginal likelihood; print a [gp] TOML snippet");
  cmd->add_option("log", opts->log, "log.csv written by `ehagp run`")->required();
  cmd->add_option("--features", opts->features, "GP input, comma-separated: " + mode_list<GpFeature>())
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--scales", opts->scales, "one factor per feature, comma-separated (default: 1 / std of each)")
      ->delimiter(',');
  cmd->add_option("--max-points", opts->max_points, "pairs fitted, evenly spaced in time (O(N^3) per step)")
      ->capture_default_str();
  cmd->add_option("--restarts", opts->restarts, "starting points: one from the data, the rest seeded draws")
      ->capture_default_str();
  cmd->add_option("--screening-points", opts->screening_points,
                  "restarts search an evenly spaced subset of this many pairs, the best two are refined on all (0: off)")
      ->capture_default_str();
  cmd->add_option("--seed", opts->seed, "seed of the restart draws")->capture_default_str();
  cmd->add_flag("--isotropic", opts->isotropic, "one lengthscale for all features (default: one each, ARD)");
  CLI::Option* prior = cmd->add_option("--prior-mean", opts->prior_mean,
                                       "the run's gp.prior_mean (default: from config.toml beside the log, if there): one of " +
                                           mode_list<GpPriorMean>())
      ->capture_default_str();
  CLI::Option* b_hat = cmd->add_option("--b-hat", opts->b_hat,
                                       "the run's b_hat (default: from config.toml beside the log, if there)");
  cmd->add_option("--out", opts->out, "write the TOML snippet here (default: print it)");
  cmd->add_flag("--check", opts->check,
                "re-run the closed loop (SMC+GP) of the log's scenario with the run's [gp] and with the fitted one, "
                "and report the RMS error of both");
  cmd->add_option("--scenario", opts->scenario,
                  "the scenario --check runs when no config.toml is beside the log (a built-in name or a file)");
  cmd->callback([opts, prior, b_hat, &action] {
    opts->prior_mean_given = prior->count() > 0;
    opts->b_hat_given = b_hat->count() > 0;
    action = [opts] { return fit_gp(*opts); };
  });
}

}  // namespace ehagp::cli
