// _ehagp: the C++ library of ehagp for Python. The package ehagp (ehagp/__init__.py)
// wraps it with keyword arguments, result objects and the Dask sweep.

#include "bindings.hpp"
#include "ehagp/io/errors.hpp"

PYBIND11_MODULE(_ehagp, m) {
  namespace py = pybind11;
  m.doc() = "ehagp C++ core: scenarios, closed-loop runs, the SMC controller, the online GP, sweeps";
  // Input the user must fix is a ValueError with the CLI's message (the CLI exits 2 on these).
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ehagp::ConfigError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const ehagp::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  ehagp::python::bind_scenario(m);
  ehagp::python::bind_run(m);
  ehagp::python::bind_controller(m);
  ehagp::python::bind_gp(m);
  ehagp::python::bind_sweep(m);
}
