// Closed-loop runs (every log.csv column as a NumPy array) and open-loop replay.

#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <sstream>
#include <string>

#include "bindings.hpp"
#include "ehagp/common/text.hpp"
#include "ehagp/io/errors.hpp"
#include "ehagp/io/run_output.hpp"
#include "ehagp/plant/eha_plant.hpp"
#include "ehagp/scenario/run_scenario.hpp"
#include "ehagp/sim/open_loop.hpp"

namespace ehagp::python {
namespace {

std::vector<std::string> split_header(const std::string& header) {
  std::vector<std::string> names;
  std::stringstream ss(header);
  std::string name;
  while (std::getline(ss, name, ',')) names.push_back(name);
  return names;
}

// The rows of a run as the columns of log.csv (log_row_values, then flags), filled as they stream.
class ColumnRecorder final : public TickSink {
 public:
  explicit ColumnRecorder(std::size_t expected_rows) {
    for (auto& c : values_) c.reserve(expected_rows);
    flags_.reserve(expected_rows);
  }
  void on_tick(const TickRecord& row) override {
    const auto v = log_row_values(row);
    for (std::size_t i = 0; i < v.size(); ++i) values_[i].push_back(v[i]);
    flags_.push_back(row.flags);
  }
  py::dict to_dict() {
    const std::vector<std::string> names = split_header(log_csv_header());
    py::dict columns;
    for (std::size_t i = 0; i < values_.size(); ++i) columns[py::str(names[i])] = as_array(std::move(values_[i]));
    columns[py::str(names.back())] = as_array(std::move(flags_));
    return columns;
  }

 private:
  std::array<std::vector<double>, kLogValueColumns> values_;
  std::vector<std::uint32_t> flags_;
};

std::size_t expected_rows(const Scenario& s) {
  const double rows = s.simulation.duration_s * s.simulation.control_rate_hz + 2.0;
  return rows > 0.0 && rows < 4.0e6 ? static_cast<std::size_t>(rows) : 0;
}

// The arrays of a replay, one row per plant step.
struct ReplayColumns {
  std::vector<double> t, x, xdot, xddot, u, load_pressure, spool;
  OpenLoopSummary summary;
};

class ArrayVoltageSource final : public VoltageSource {
 public:
  ArrayVoltageSource(const double* t, const double* u, std::size_t n) : t_(t), u_(u), n_(n) {}
  bool next(VoltageSample& out) override {
    if (i_ >= n_) return false;
    out = {t_[i_], u_[i_]};
    ++i_;
    return true;
  }

 private:
  const double* t_;
  const double* u_;
  std::size_t n_;
  std::size_t i_ = 0;
};

// The checks `ehagp simulate` makes on U.csv before it writes anything (CsvVoltageSource):
// every t and u finite, t increasing; the row named by its index instead of file:line.
void check_voltage_arrays(const double* t, const double* u, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    for (const auto& [name, v] : {std::pair{"t", t[i]}, std::pair{"u", u[i]}}) {
      if (!std::isfinite(v)) {
        throw InputError(std::string("simulate: ") + name + "[" + std::to_string(i) + "] = " + shortest_double(v) +
                         " is not allowed: it must be finite");
      }
    }
    if (i > 0 && !(t[i] > t[i - 1])) {
      std::ostringstream os;
      os.precision(17);
      os << "simulate: t[" << i << "] = " << t[i] << " s does not increase (previous row: t = " << t[i - 1] << " s)";
      throw InputError(os.str());
    }
  }
}

// As `ehagp simulate` reports a divergence (then exits 3).
std::string divergence_message(const OpenLoopSummary& s) {
  std::ostringstream os;
  os << "simulate: diverged at t = " << s.diverged_time_s << " s: " << s.diverged_reason
     << " (the last row is that step)";
  return os.str();
}

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

}  // namespace

void bind_run(py::module_& m) {
  m.def("log_columns", [] { return split_header(log_csv_header()); }, "The columns of log.csv, in order.");

  m.def("run",
        [](const Scenario& scenario) {
          ColumnRecorder recorder(expected_rows(scenario));
          const Metrics metrics =
              call_interruptible([&](const std::atomic<bool>* stop) { return stream_scenario(scenario, &recorder, stop); });
          return py::make_tuple(metrics_json(metrics), recorder.to_dict());
        },
        py::arg("scenario"),
        "Runs the scenario; returns (metrics.json text, {log column: array}). Releases the GIL; Ctrl-C stops it.");

  m.def("simulate",
        [](const Scenario& scenario, const DoubleArray& t, const DoubleArray& u) {
          if (t.ndim() != 1 || u.ndim() != 1 || t.shape(0) != u.shape(0)) {
            throw InputError("simulate: t and u must be 1-D arrays of the same length (got " +
                             std::to_string(t.size()) + " and " + std::to_string(u.size()) + " values)");
          }
          scenario.validate();
          check_voltage_arrays(t.data(), u.data(), static_cast<std::size_t>(t.shape(0)));
          const EhaPlant plant(scenario.plant);
          ArrayVoltageSource source(t.data(), u.data(), static_cast<std::size_t>(t.shape(0)));
          ReplayColumns out = call_interruptible([&](const std::atomic<bool>* stop) {
            ReplayColumns c;
            try {
              c.summary = replay_open_loop(plant, scenario.simulation, source, [&c](const OpenLoopRow& r) {
                c.t.push_back(r.t);
                c.x.push_back(r.x[0]);
                c.xdot.push_back(r.x[1]);
                c.xddot.push_back(r.x[2]);
                c.u.push_back(r.u);
                c.load_pressure.push_back(r.load_pressure);
                c.spool.push_back(r.spool);
              }, stop);
            } catch (const std::runtime_error& e) {
              throw InputError(std::string("simulate: ") + e.what());
            }
            return c;
          });
          py::dict d;
          d["t"] = as_array(std::move(out.t));
          d["x"] = as_array(std::move(out.x));
          d["xdot"] = as_array(std::move(out.xdot));
          d["xddot"] = as_array(std::move(out.xddot));
          d["u"] = as_array(std::move(out.u));
          d["PL"] = as_array(std::move(out.load_pressure));
          d["xv"] = as_array(std::move(out.spool));
          d["sqrt_clamps"] = out.summary.sqrt_clamps;
          d["diverged"] = out.summary.diverged ? py::cast(divergence_message(out.summary)) : py::none();
          return d;
        },
        py::arg("scenario"), py::arg("t"), py::arg("u"),
        "Open-loop replay of u (V) held from each t (s) to the next, through the scenario's plant "
        "(ehagp simulate): columns t, x, xdot, xddot, u, PL, xv, one row per plant step; sqrt_clamps; diverged: "
        "None, or the CLI's message when a [divergence] bound was crossed (the last row is that step).");
}

}  // namespace ehagp::python
