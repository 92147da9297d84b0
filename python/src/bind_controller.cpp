// The controller kinds (control/controller_kinds.hpp), stepped from Python as on a rig.

#include <pybind11/stl.h>

#include <cmath>

#include "bindings.hpp"
#include "ehagp/common/field_error.hpp"
#include "ehagp/control/controller.hpp"
#include "ehagp/control/controller_kinds.hpp"
#include "ehagp/io/errors.hpp"
#include "ehagp/scenario/scenario.hpp"

namespace ehagp::python {
namespace {

// The kind's law for the scenario, as on a rig (no oracle); kind "" is the scenario's.
std::unique_ptr<Controller> make_for(const Scenario& s, const std::string& kind) {
  Scenario chosen = s;
  if (!kind.empty()) {
    try {
      select_controller(chosen, kind);
    } catch (const FieldError& e) {
      throw ConfigError(e.what());
    }
  }
  chosen.validate();
  return make_controller(chosen.controller, chosen.trajectory, chosen.simulation.control_period_s());
}

}  // namespace

void bind_controller(py::module_& m) {
  py::class_<ReferenceSample>(m, "ReferenceSample", "x_d and its derivatives at one tick")
      .def_readonly("position", &ReferenceSample::position, "x_d, m")
      .def_readonly("velocity", &ReferenceSample::velocity, "x_d', m/s")
      .def_readonly("acceleration", &ReferenceSample::acceleration, "x_d'', m/s^2")
      .def_readonly("jerk", &ReferenceSample::jerk, "x_d''', m/s^3");

  py::class_<ControlOutput>(m, "ControlOutput",
                            "What one controller tick computed; the sliding-mode columns are NaN for other kinds")
      .def_readonly("u", &ControlOutput::u, "applied voltage, V (after saturation)")
      .def_readonly("x_hat", &ControlOutput::x_hat, "the law's estimates [x (m), x' (m/s), x'' (m/s^2)]")
      .def_readonly("ref", &ControlOutput::ref, "the reference x_d and its derivatives")
      .def_property_readonly("s", [](const ControlOutput& c) { return c.smc.s; }, "sliding variable of eq. (10), m/s^2")
      .def_property_readonly("f_hat", [](const ControlOutput& c) { return c.smc.f_hat; }, "f_hat used in eq. (12), m/s^3")
      .def_property_readonly("d_hat", [](const ControlOutput& c) { return c.smc.d_hat; }, "compensator mean, m/s^3")
      .def_property_readonly("sigma_d", [](const ControlOutput& c) { return c.smc.sigma_d; }, "compensator std, m/s^3")
      .def_property_readonly("kappa", [](const ControlOutput& c) { return c.smc.kappa; }, "kappa of Algorithm 1 line 12, m/s^3")
      .def_property_readonly("phi", [](const ControlOutput& c) { return c.smc.phi; }, "boundary layer used this tick, m/s^2")
      .def_property_readonly("label", [](const ControlOutput& c) { return c.smc.label; },
                             "disturbance observed for the previous tick, m/s^3 (NaN at first)")
      .def_readonly("flags", &ControlOutput::flags,
                    "bits: 1 saturated, 2 GP repair, 4 oracle requested but not given, 8 period jitter, 16 no "
                    "reference, 32 bad sample (y not finite: u = 0 V)")
      .def("__repr__", [](const ControlOutput& c) {
        return "ControlOutput(u=" + std::to_string(c.u) + " V, s=" + std::to_string(c.smc.s) +
               ", d_hat=" + std::to_string(c.smc.d_hat) + ", sigma_d=" + std::to_string(c.smc.sigma_d) + ")";
      });

  py::class_<Controller>(m, "Controller")
      .def(py::init([](const Scenario& s, const std::string& kind) { return make_for(s, kind); }), py::arg("scenario"),
           py::arg("kind") = "")
      .def("step", [](Controller& c, double t, double y) { return c.step({t, y}); }, py::arg("t"), py::arg("y"),
           "One tick at the measured time t (s) with the measured position y (m), tracking the scenario's "
           "trajectory. Allocates nothing in C++. A non-finite y gives u = 0 V with flag 32.")
      .def("reset", &Controller::reset, "Back to the state before the first tick (the GP forgets its pairs).")
      .def_property_readonly("control_period_s", &Controller::control_period_s, "Tc, s");

  py::class_<SmcController, Controller>(m, "SmcController")
      .def(py::init([](const Scenario& s) {
             s.validate();
             return std::make_unique<SmcController>(s.controller, s.trajectory, s.simulation.control_period_s());
           }),
           py::arg("scenario"))
      .def_property_readonly("b_hat", &SmcController::b_hat, "b_hat of eq. (12) in use, m/(s^3 V)")
      .def_property_readonly("gp_size", [](const SmcController& c) { return c.gp() ? c.gp()->size() : 0; },
                             "pairs in the GP window (0 without a GP)");

  m.def("controller_kinds", [] {
    py::list rows;
    for (const ControllerKind& k : controller_kinds()) {
      py::dict d;
      d["name"] = std::string(k.name);
      d["description"] = std::string(k.description);
      d["reads"] = std::string(k.reads);
      d["simulator_only"] = k.simulator_only;
      rows.append(d);
    }
    return rows;
  });
}

}  // namespace ehagp::python
