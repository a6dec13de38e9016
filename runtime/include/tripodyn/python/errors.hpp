#pragma once
/// @file python/errors.hpp
/// A runtime algorithm that returns a non-ok Outcome (a singular mass
/// matrix, redundant contacts, no consistent contact set) raises
/// tripodyn.DynamicsError (python/tripodyn/errors.py, a RuntimeError) with
/// the status, the failing coordinate or contact and, in a batch, the state.
/// Bad arguments are ValueErrors (array_arguments.hpp), never DynamicsErrors.

#include <pybind11/pybind11.h>

#include <string>

#include "tripodyn/model_concept.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn::python {

namespace py = pybind11;

/// The outcome in words, with the coordinate or contact its index names.
template <GeneratedModel M>
std::string outcome_text(const Outcome& o) {
  std::string s = o.what();
  if (o.index >= 0 && o.status == Status::singular_mass_matrix && o.index < M::nq)
    s += std::string(" (pivot of coordinate ") + M::coordinate_names[static_cast<std::size_t>(o.index)] + ")";
  if (o.index >= 0 && o.status == Status::singular_contact_constraints && o.index < M::n_contacts)
    s += std::string(" (at contact ") + M::contact_names[static_cast<std::size_t>(o.index)] + ")";
  return s;
}

/// Raises tripodyn.DynamicsError for `o`, from `function`, at batch state `row` (-1: one state).
template <GeneratedModel M>
[[noreturn]] void raise_dynamics_error(const char* function, const Outcome& o, py::ssize_t row) {
  std::string message = std::string(function) + ": " + outcome_text<M>(o);
  if (row >= 0) message += " at state " + std::to_string(row);
  const py::object error_type = py::module_::import("tripodyn.errors").attr("DynamicsError");
  const py::object error = error_type(message, py::arg("status") = std::string(to_string(o.status)),
                                      py::arg("index") = o.index, py::arg("state") = row);
  PyErr_SetObject(error_type.ptr(), error.ptr());
  throw py::error_already_set();
}

}  // namespace tripodyn::python
