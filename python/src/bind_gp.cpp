// The online GP on its own, the hyperparameter fit, and the GP pairs of a log.

#include <pybind11/stl.h>

#include <cmath>
#include <sstream>

#include "bindings.hpp"
#include "ehagp/common/name_table.hpp"
#include "ehagp/control/gp_features.hpp"
#include "ehagp/gp/hyperparameter_fit.hpp"
#include "ehagp/gp/online_gp.hpp"
#include "ehagp/io/errors.hpp"
#include "ehagp/io/log_table.hpp"
#include "ehagp/io/logged_training_set.hpp"

namespace ehagp::python {
namespace {

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

const char* add_result_name(GpAddResult r) {
  switch (r) {
    case GpAddResult::kAdded: return "added";
    case GpAddResult::kAddedWithJitter: return "added-with-jitter";
    case GpAddResult::kRejectedNonFinite: return "rejected-non-finite";
    case GpAddResult::kRejectedWrongDimension: return "rejected-wrong-dimension";
    case GpAddResult::kRejectedIllConditioned: return "rejected-ill-conditioned";
    case GpAddResult::kRejectedFull: return "rejected-full";
  }
  return "unknown";
}

py::dict hyper_dict(const GpHyperparameters& h) {
  py::dict d;
  d["noise_std"] = h.noise_std;
  d["signal_std"] = h.signal_std;
  d["lengthscales"] = h.lengthscales;
  return d;
}

}  // namespace

void bind_gp(py::module_& m) {
  py::class_<OnlineGp>(m, "OnlineGp")
      .def(py::init([](std::size_t dim, std::size_t window, double noise_std, double signal_std,
                       const std::vector<double>& lengthscales, const std::string& policy, double prior_mean) {
             return std::make_unique<OnlineGp>(dim, window, GpHyperparameters{noise_std, signal_std, lengthscales},
                                               make_window_policy(parse_mode<WindowPolicyKind>("policy", policy)),
                                               PriorMean::constant(prior_mean));
           }),
           py::arg("dim"), py::arg("window"), py::arg("noise_std"), py::arg("signal_std"), py::arg("lengthscales"),
           py::arg("policy"), py::arg("prior_mean"))
      .def("add",
           [](OnlineGp& gp, const DoubleArray& x, double y) {
             return add_result_name(gp.add(std::span<const double>(x.data(), static_cast<std::size_t>(x.size())), y));
           },
           py::arg("x"), py::arg("y"))
      .def("predict",
           [](OnlineGp& gp, const DoubleArray& X) {
             const std::size_t d = gp.input_dim();
             if (X.ndim() > 2 || (X.ndim() == 2 && static_cast<std::size_t>(X.shape(1)) != d) ||
                 (X.ndim() < 2 && d != 1 && static_cast<std::size_t>(X.size()) != d)) {
               throw std::invalid_argument("predict: X must have rows of " + std::to_string(d) +
                                           " values (an array of shape (n, " + std::to_string(d) + "))");
             }
             const std::size_t rows = static_cast<std::size_t>(X.size()) / d;
             std::vector<double> mean(rows), std(rows);
             {
               py::gil_scoped_release release;
               for (std::size_t i = 0; i < rows; ++i) {
                 const GpPrediction p = gp.predict(std::span<const double>(X.data() + i * d, d));
                 mean[i] = p.mean;
                 std[i] = std::sqrt(p.latent_variance);
               }
             }
             return py::make_tuple(as_array(std::move(mean)), as_array(std::move(std)));
           },
           py::arg("X"))
      .def_property_readonly("size", &OnlineGp::size)
      .def_property_readonly("capacity", &OnlineGp::capacity)
      .def_property_readonly("dim", &OnlineGp::input_dim)
      .def_property_readonly("policy", [](const OnlineGp& gp) { return std::string(gp.policy().name()); })
      .def("clear", &OnlineGp::clear)
      .def("check_consistency", &OnlineGp::check_consistency)
      .def_property_readonly("diagnostics", [](const OnlineGp& gp) {
        const GpDiagnostics& g = gp.diagnostics();
        py::dict d;
        d["added"] = g.added;
        d["evicted"] = g.evicted;
        d["jitter_repairs"] = g.jitter_repairs;
        d["rejected"] = g.rejected;
        d["invalid_queries"] = g.invalid_queries;
        d["variance_clamps"] = g.variance_clamps;
        return d;
      });

  m.def("fit_gp_log",
        [](const std::string& text, const std::string& source, const std::vector<std::string>& feature_names,
           std::vector<double> scales, std::size_t max_points, double prior_shift, bool ard, std::size_t restarts,
           std::uint64_t seed, std::size_t screening_points) {
          std::vector<GpFeature> features;
          try {
            for (const std::string& name : feature_names) features.push_back(parse_mode<GpFeature>("--features", name));
            FeatureMap(features, std::vector<double>(features.size(), 1.0));  // count, duplicates
          } catch (const std::invalid_argument& e) {
            throw ConfigError(std::string("--features: ") + e.what());
          }
          std::istringstream in(text);
          const LogTable table = LogTable::read(in, source, log_columns_for_pairs(features));
          const LoggedGpPairs pairs = logged_gp_pairs(table, features, source);
          if (pairs.labels.size() < 2) throw InputError(source + ": only one complete pair: nothing to fit");
          if (scales.empty()) {
            scales = standardizing_scales(pairs, feature_names, source);
          } else {
            if (scales.size() != features.size()) {
              throw ConfigError("--scales has " + std::to_string(scales.size()) +
                                " values: it needs one per feature (" + std::to_string(features.size()) + ")");
            }
            try {
              FeatureMap(features, scales);
            } catch (const std::invalid_argument& e) {
              throw ConfigError(std::string("--scales: ") + e.what());
            }
          }
          Eigen::VectorXd d_true;
          const GpTrainingSet data = logged_training_set(pairs, scales, max_points, prior_shift, d_true);
          GpFitOptions options;
          options.ard = ard;
          options.restarts = restarts;
          options.seed = seed;
          options.screening_points = screening_points;
          const GpFitResult fit =
              call_interruptible([&](const std::atomic<bool>*) { return fit_hyperparameters(data, options); });
          py::dict d = hyper_dict(fit.hyperparameters);
          d["features"] = feature_names;
          d["feature_scales"] = scales;
          d["pairs"] = data.size();
          d["log_marginal_likelihood"] = fit.log_marginal_likelihood;
          d["converged"] = fit.converged;
          d["iterations"] = fit.iterations;
          d["lower"] = hyper_dict(fit.bounds.lower);
          d["upper"] = hyper_dict(fit.bounds.upper);
          return d;
        },
        py::arg("log_text"), py::arg("source"), py::arg("features"), py::arg("scales"), py::arg("max_points"),
        py::arg("prior_shift"), py::arg("ard"), py::arg("restarts"), py::arg("seed"), py::arg("screening_points"),
        "Maximum marginal likelihood hyperparameters of the GP pairs of a log.csv text (ehagp fit-gp). "
        "Ctrl-C is honoured when the fit returns (the fitter has no stop flag).");
}

}  // namespace ehagp::python
