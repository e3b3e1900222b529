// The bindings of the `cfq._cfq` extension, one function per concern (module.cpp calls them in turn).
#pragma once

#include <pybind11/pybind11.h>

namespace cfq::python {

// Scenario, load_scenarios, select_variants (bind_scenario.cpp).
void bind_scenario(pybind11::module_& m);
// World (one environment) and VectorWorld (N stepped together) (bind_worlds.cpp).
void bind_worlds(pybind11::module_& m);
// run (with agents written in Python: python_agent.hpp), exact_flow, optimum, tables (bind_experiment.cpp).
void bind_experiment(pybind11::module_& m);

}  // namespace cfq::python
