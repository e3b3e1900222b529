#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <string>
#include <vector>

#include "bindings.hpp"
#include "cfq/experiment/load.hpp"
#include "cfq/scenario/emit.hpp"
#include "cfq/scenario/variant_selection.hpp"

namespace cfq::python {

namespace py = pybind11;

namespace {

std::vector<scenario::Scenario> load(const std::string& path, const std::vector<std::string>& overrides) {
  return experiment::load_scenarios(path, overrides);
}

}  // namespace

void bind_scenario(py::module_& m) {
  py::class_<scenario::Scenario>(m, "Scenario")
      .def_readonly("name", &scenario::Scenario::name)
      .def_readonly("variant", &scenario::Scenario::variant)
      .def_readonly("source_file", &scenario::Scenario::source_file)
      .def_readonly("seed", &scenario::Scenario::seed)
      .def_property_readonly("max_steps", [](const scenario::Scenario& s) { return s.experiment.max_steps; })
      // The effective scenario, every default filled and every file path absolute: what a pickled
      // environment keeps of its scenario (load_scenarios reads it back as the same scenario).
      .def("to_yaml", [](const scenario::Scenario& s) { return scenario::to_yaml(s); })
      .def("__repr__",
           [](const scenario::Scenario& s) { return "<cfq.Scenario " + s.name + "/" + s.variant + ">"; });
  m.def("load_scenarios", &load, py::arg("path"), py::arg("overrides") = std::vector<std::string>{},
        py::call_guard<py::gil_scoped_release>());
  m.def("select_variants", &scenario::select_variants, py::arg("variants"), py::arg("names"),
        py::arg("path"));
}

}  // namespace cfq::python
