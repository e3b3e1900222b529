// The `cfq._cfq` extension: a thin layer over the library for the Python package in python/cfq
// (docs/python.md). Plain data crosses it: scenarios, one environment's step as a tuple, a vector
// environment's steps as numpy arrays, experiment results as arrays and dicts. The GIL is released around
// every call that runs C++ for long: a vector step, a run, an exact flow, value iteration. One file per
// concern: bind_scenario, bind_worlds, bind_experiment (with python_agent).
#include <pybind11/pybind11.h>

#include <filesystem>

#include "bindings.hpp"
#include "cfq/core/io_error.hpp"
#include "cfq/scenario/error.hpp"

namespace py = pybind11;
using namespace cfq;

PYBIND11_MODULE(_cfq, m) {
  m.doc() = "cfq's C++ core; use the cfq package (make_env, make_vec_env, run)";
  // Bad input is a ValueError with the located one-line message the CLI prints; an I/O failure an OSError.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const scenario::ScenarioError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const core::IoError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const std::filesystem::filesystem_error& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });

  python::bind_scenario(m);
  python::bind_worlds(m);
  python::bind_experiment(m);
}
