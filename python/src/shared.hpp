// What the bindings of the `cfq._cfq` extension share: the spaces of a scenario (built once per environment)
// and numpy arrays from vectors.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "cfq/discretisation/macro_states.hpp"
#include "cfq/experiment/spaces.hpp"
#include "cfq/world/layout.hpp"

namespace cfq::python {

namespace py = pybind11;

using experiment::Space;

// The spaces of a scenario object given from Python (it may have been changed since it was loaded, so the
// front door's spaces are not its own): built once per environment.
inline Space space_of(const scenario::Scenario& s) {
  return experiment::build_space(s);
}

template <typename T>
inline py::array_t<T> array_of(const std::vector<T>& values, std::vector<py::ssize_t> shape) {
  py::array_t<T> out(shape);
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

// Integers as Gymnasium's vector infos hold them: int64.
inline py::array_t<std::int64_t> int64s_of(const std::vector<int>& values) {
  py::array_t<std::int64_t> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

template <typename T>
inline py::array_t<bool> bools_of(const std::vector<T>& values) {
  py::array_t<bool> out(static_cast<py::ssize_t>(values.size()));
  bool* data = out.mutable_data();
  for (std::size_t i = 0; i < values.size(); ++i) data[i] = values[i] != 0;
  return out;
}

}  // namespace cfq::python
