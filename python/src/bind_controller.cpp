// The controller of Algorithm 1, stepped from Python as on a rig.

#include <pybind11/stl.h>

#include <cmath>

#include "bindings.hpp"
#include "ehagp/control/controller.hpp"
#include "ehagp/scenario/scenario.hpp"

namespace ehagp::python {

void bind_controller(py::module_& m) {
  py::class_<ReferenceSample>(m, "ReferenceSample", "x_d and its derivatives at one tick")
      .def_readonly("position", &ReferenceSample::position, "x_d, m")
      .def_readonly("velocity", &ReferenceSample::velocity, "x_d', m/s")
      .def_readonly("acceleration", &ReferenceSample::acceleration, "x_d'', m/s^2")
      .def_readonly("jerk", &ReferenceSample::jerk, "x_d''', m/s^3");

  py::class_<ControlOutput>(m, "ControlOutput", "What one controller tick computed (Algorithm 1)")
      .def_readonly("u", &ControlOutput::u, "applied voltage, V (after saturation)")
      .def_readonly("x_hat", &ControlOutput::x_hat, "differentiator estimates [x (m), x' (m/s), x'' (m/s^2)]")
      .def_readonly("ref", &ControlOutput::ref, "the reference x_d and its derivatives")
      .def_readonly("s", &ControlOutput::s, "sliding variable of eq. (10), m/s^2")
      .def_readonly("f_hat", &ControlOutput::f_hat, "f_hat used in eq. (12) this tick, m/s^3")
      .def_readonly("d_hat", &ControlOutput::d_hat, "compensator mean, m/s^3")
      .def_readonly("sigma_d", &ControlOutput::sigma_d, "compensator std, m/s^3")
      .def_readonly("kappa", &ControlOutput::kappa, "kappa of Algorithm 1 line 12, m/s^3")
      .def_readonly("phi", &ControlOutput::phi, "boundary layer used this tick, m/s^2")
      .def_readonly("label", &ControlOutput::label, "disturbance observed for the previous tick, m/s^3 (NaN at first)")
      .def_readonly("flags", &ControlOutput::flags, "bits: 1 saturated, 2 GP repair, 4 oracle requested but not given, 8 period jitter, 16 no reference")
      .def("__repr__", [](const ControlOutput& c) {
        return "ControlOutput(u=" + std::to_string(c.u) + " V, s=" + std::to_string(c.s) +
               ", d_hat=" + std::to_string(c.d_hat) + ", sigma_d=" + std::to_string(c.sigma_d) + ")";
      });

  py::class_<SmcController>(m, "SmcController")
      .def(py::init([](const Scenario& s) {
             s.validate();
             return std::make_unique<SmcController>(s.controller, s.trajectory, 1.0 / s.simulation.control_rate_hz);
           }),
           py::arg("scenario"))
      .def("step",
           [](SmcController& c, double t, double y) { return c.step({t, y}); }, py::arg("t"), py::arg("y"),
           "One tick at the measured time t (s) with the measured position y (m), tracking the scenario's "
           "trajectory. Allocates nothing in C++.")
      .def("reset", &SmcController::reset, "Back to the state before the first tick (the GP forgets its pairs).")
      .def_property_readonly("b_hat", &SmcController::b_hat, "b_hat of eq. (12) in use, m/(s^3 V)")
      .def_property_readonly("gp_size", [](const SmcController& c) { return c.gp() ? c.gp()->size() : 0; },
                             "pairs in the GP window (0 without a GP)");
}

}  // namespace ehagp::python
