// The online GP on its own, the hyperparameter fit, and the GP pairs of a log.

#include <pybind11/stl.h>

#include <chrono>
#include <functional>
#include <optional>
#include <span>
#include <sstream>
#include <string>

#include "bindings.hpp"
#include "ehagp/common/name_table.hpp"
#include "ehagp/common/text.hpp"
#include "ehagp/control/gp_features.hpp"
#include "ehagp/gp/hyperparameter_fit.hpp"
#include "ehagp/gp/online_gp.hpp"
#include "ehagp/gp/shared_online_gp.hpp"
#include "ehagp/io/errors.hpp"
#include "ehagp/io/fit_warnings.hpp"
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

// f(OnlineGp&) under the GP's mutex, waited for without the GIL.
template <class F>
auto locked(SharedOnlineGp& gp, F&& f) {
  py::gil_scoped_release release;
  return gp.with([&](OnlineGp& g) { return std::invoke(f, g); });
}

// Above about this many multiply-adds (rows x capacity x (capacity + dim), a few ms), predict
// runs on a worker thread while this one watches for Ctrl-C; below, the thread would cost more.
constexpr double kInlinePredictWork = 4.0e6;

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i > 0 ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

std::string values_text(std::span<const double> x) {
  std::string s = "[";
  for (std::size_t i = 0; i < x.size(); ++i) s += (i > 0 ? ", " : "") + shortest_double(x[i]);
  return s + "]";
}

struct FitStopped {};  // thrown by the fit's progress callback to end it on Ctrl-C

py::dict hyper_dict(const GpHyperparameters& h) {
  py::dict d;
  d["noise_std"] = h.noise_std;
  d["signal_std"] = h.signal_std;
  d["lengthscales"] = h.lengthscales;
  return d;
}

}  // namespace

void bind_gp(py::module_& m) {
  // Python threads share one OnlineGp: every call goes through SharedOnlineGp's mutex, and
  // the mutex is only ever awaited without the GIL (else a thread holding it could wait for
  // the GIL held by a thread waiting for it).
  py::class_<SharedOnlineGp>(m, "OnlineGp")
      .def(py::init([](std::size_t dim, std::size_t window, double noise_std, double signal_std,
                       const std::vector<double>& lengthscales, const std::string& policy, double prior_mean) {
             return std::make_unique<SharedOnlineGp>(
                 dim, window, GpHyperparameters{noise_std, signal_std, lengthscales},
                 make_window_policy(parse_mode<WindowPolicyKind>("policy", policy)), PriorMean::constant(prior_mean));
           }),
           py::arg("dim"), py::arg("window"), py::arg("noise_std"), py::arg("signal_std"), py::arg("lengthscales"),
           py::arg("policy"), py::arg("prior_mean"))
      .def("add",
           [](SharedOnlineGp& gp, const DoubleArray& x, double y) {
             const std::size_t d = gp.input_dim();
             if (x.ndim() > 1 || static_cast<std::size_t>(x.size()) != d) {
               throw py::value_error("add: x must hold " + std::to_string(d) + " value" + (d == 1 ? "" : "s") +
                                     " (shape (" + std::to_string(d) + ",)), got shape " + shape_text(x));
             }
             const std::span<const double> values(x.data(), d);
             GpAddResult r{};
             {
               py::gil_scoped_release release;
               r = gp.add(values, y);
             }
             if (r == GpAddResult::kRejectedNonFinite) {
               throw py::value_error("add: x and y must be finite, got x = " + values_text(values) +
                                     ", y = " + shortest_double(y) + " (the GP is unchanged)");
             }
             return add_result_name(r);
           },
           py::arg("x"), py::arg("y"))
      .def("predict",
           [](SharedOnlineGp& gp, const DoubleArray& X) {
             const std::size_t d = gp.input_dim();
             if (X.ndim() > 2 || (X.ndim() == 2 && static_cast<std::size_t>(X.shape(1)) != d) ||
                 (X.ndim() < 2 && d != 1 && static_cast<std::size_t>(X.size()) != d)) {
               throw py::value_error("predict: X must have rows of " + std::to_string(d) +
                                     " values (an array of shape (n, " + std::to_string(d) + ")), got shape " +
                                     shape_text(X));
             }
             const std::size_t rows = static_cast<std::size_t>(X.size()) / d;
             std::vector<double> mean(rows), std(rows);
             const std::span<const double> queries(X.data(), rows * d);
             const auto predict = [&](const std::atomic<bool>* stop) { return gp.predict(queries, mean, std, stop); };
             if (static_cast<double>(rows) * static_cast<double>(gp.capacity() * (gp.capacity() + d)) <
                 kInlinePredictWork) {
               py::gil_scoped_release release;
               predict(nullptr);
             } else {
               call_interruptible(predict);  // Ctrl-C: KeyboardInterrupt within 20 ms
             }
             return py::make_tuple(as_array(std::move(mean)), as_array(std::move(std)));
           },
           py::arg("X"))
      .def_property_readonly("size", [](SharedOnlineGp& gp) { return locked(gp, &OnlineGp::size); })
      .def_property_readonly("capacity", &SharedOnlineGp::capacity)
      .def_property_readonly("dim", &SharedOnlineGp::input_dim)
      .def_property_readonly("policy",
                             [](SharedOnlineGp& gp) {
                               return locked(gp, [](OnlineGp& g) { return std::string(g.policy().name()); });
                             })
      .def("clear", [](SharedOnlineGp& gp) { locked(gp, &OnlineGp::clear); })
      .def("check_consistency", [](SharedOnlineGp& gp) { return locked(gp, &OnlineGp::check_consistency); })
      .def_property_readonly("diagnostics", [](SharedOnlineGp& gp) {
        const GpDiagnostics g = locked(gp, [](OnlineGp& o) { return o.diagnostics(); });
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
           std::uint64_t seed, std::size_t screening_points, const py::object& progress) {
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
          // Progress goes from the fit's thread to this one (progress(done, total, elapsed_s) with the GIL);
          // a stop request ends the fit at the end of the search under way.
          LatestProgress<GpFitProgress> latest;
          const auto start = std::chrono::steady_clock::now();
          const auto poll = [&] {
            if (progress.is_none()) return;
            if (const auto p = latest.take()) {
              progress(p->done, p->total,
                       std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
            }
          };
          const std::optional<GpFitResult> fit = call_interruptible(
              [&](const std::atomic<bool>* stop) -> std::optional<GpFitResult> {
                options.progress = [&latest, stop](const GpFitProgress& p) {
                  latest.post(p);
                  if (stop->load()) throw FitStopped{};
                };
                try {
                  return fit_hyperparameters(data, options);
                } catch (const FitStopped&) {
                  return std::nullopt;  // call_interruptible raises the KeyboardInterrupt
                }
              },
              poll);
          poll();
          const FitWarnings warnings =
              fit_warnings(fit->hyperparameters, pairs, prior_shift != 0.0,
                           {"", "prior_mean=\"held-input\"", "gp__prior_mean=\"held-input\""});
          py::dict d = hyper_dict(fit->hyperparameters);
          d["features"] = feature_names;
          d["feature_scales"] = scales;
          d["pairs"] = data.size();
          d["log_marginal_likelihood"] = fit->log_marginal_likelihood;
          d["converged"] = fit->converged;
          d["iterations"] = fit->iterations;
          d["lower"] = hyper_dict(fit->bounds.lower);
          d["upper"] = hyper_dict(fit->bounds.upper);
          d["warnings"] = std::vector<std::string>{warnings.explains_little, warnings.held_input_advice};
          return d;
        },
        py::arg("log_text"), py::arg("source"), py::arg("features"), py::arg("scales"), py::arg("max_points"),
        py::arg("prior_shift"), py::arg("ard"), py::arg("restarts"), py::arg("seed"), py::arg("screening_points"),
        py::arg("progress"),
        "Maximum marginal likelihood hyperparameters of the GP pairs of a log.csv text (ehagp fit-gp); "
        "warnings: [explains-little, held-input advice], each empty when it does not apply. "
        "progress(done, total, elapsed_s) after each search, from this thread. Ctrl-C stops the fit at the "
        "end of the search under way.");
}

}  // namespace ehagp::python
