#pragma once
/// @file python/bind_analysis.hpp
/// The analysis layer (runtime/include/tripodyn/analysis) on the models
/// that can use it; nothing of it is compiled for the others.

#include <pybind11/pybind11.h>

#include "tripodyn/python/model_state.hpp"

namespace tripodyn::python {

namespace py = pybind11;

template <GeneratedModel M>
void bind_analysis(py::class_<ModelState<M>>&) {}

}  // namespace tripodyn::python
