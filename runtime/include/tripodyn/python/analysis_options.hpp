#pragma once
/// @file python/analysis_options.hpp
/// Keyword options of the analysis methods, read one by one into the C++
/// request: an option the method does not have, or a value of the wrong
/// kind, is a ValueError that names it.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <string>

#include "tripodyn/python/array_arguments.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/python/errors.hpp"

namespace tripodyn::python {

/// A model with one passive coordinate and a reference posture: the phase portrait's and the push's.
template <class M>
concept SinglePassiveModel = GeneratedModel<M> && requires { M::passive_coordinates; M::posture; } &&
                             M::passive_coordinates.size() == 1;

/// `value` as T; ValueError "method: option: expected <what>" otherwise.
template <class T>
T option_value(py::handle value, const char* method, const std::string& option, const char* what) {
  try {
    return value.cast<T>();
  } catch (const py::cast_error&) {
    throw_value_error(std::string(method) + ": " + option + ": expected " + what + ", got " + given_text(value));
  }
}

/// Two numbers (lo, hi), (s, q), ...
inline std::array<double, 2> option_pair(py::handle value, const char* method, const std::string& option) {
  return option_value<std::array<double, 2>>(value, method, option, "two numbers");
}

/// ValueError for an option `method` does not have.
[[noreturn]] inline void unknown_option(const char* method, const std::string& option, const char* options) {
  throw_value_error(std::string(method) + ": no option '" + option + "' (options: " + options + ")");
}

/// Raises tripodyn.DynamicsError for an analysis that found no answer (analysis::AnalysisFailure).
[[noreturn]] inline void raise_analysis_failure(const char* method, const std::string& what) {
  const py::object error_type = py::module_::import("tripodyn.errors").attr("DynamicsError");
  const py::object error = error_type(std::string(method) + ": " + what, py::arg("status") = "analysis failure");
  PyErr_SetObject(error_type.ptr(), error.ptr());
  throw py::error_already_set();
}

}  // namespace tripodyn::python
