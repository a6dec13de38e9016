#pragma once
/// @file python/bind_params.hpp
/// A model's parameters as attributes of `model.params`: the runtime ones
/// read and written (m.params.d2 = 0.45: the constants are recomputed at the
/// next call), the baked ones read-only (an AttributeError that says they
/// are baked and how to make them runtime parameters).

#include <pybind11/pybind11.h>

#include <cmath>
#include <string>
#include <string_view>

#include "tripodyn/python/array_arguments.hpp"
#include "tripodyn/python/model_state.hpp"

namespace tripodyn::python {

/// `model.params`: a view of the model's parameters (it keeps the model alive).
template <GeneratedModel M>
struct ParamsView {
  ModelState<M>* model;
};

/// Index of runtime parameter `name` in M::param_names, or -1 (baked).
template <GeneratedModel M>
int runtime_param_index(std::string_view name) {
  for (int i = 0; i < M::n_params; ++i)
    if (name == M::param_names[static_cast<std::size_t>(i)]) return i;
  return -1;
}

/// value for runtime parameter `info`: finite, and >= 0 where the model file documents a mass or an inertia.
template <class Info>
double checked_param_value(const Info& info, double value) {
  if (!std::isfinite(value))
    throw_value_error(std::string("params.") + info.name + ": expected a finite number, got " + std::to_string(value));
  const std::string_view doc = info.doc;
  if (value < 0.0 && (doc.find("mass") != doc.npos || doc.find("inertia") != doc.npos))
    throw_value_error(std::string("params.") + info.name + ": " + std::to_string(value) + " is negative, but it is a " +
                      info.doc + " (must be >= 0)");
  return value;
}

template <GeneratedModel M>
void bind_param_attribute(py::class_<ParamsView<M>>& view, const typename M::ParameterInfo& info) {
  const int i = runtime_param_index<M>(info.name);
  const std::string doc = std::string(info.doc) + (i < 0 ? " (baked: read-only)" : "");
  if (i >= 0) {
    const auto index = static_cast<std::size_t>(i);
    view.def_property(
        info.name, [index](const ParamsView<M>& v) { return v.model->param(index); },
        [index, &info](ParamsView<M>& v, double x) { v.model->set_param(index, checked_param_value(info, x)); },
        doc.c_str());
    return;
  }
  const double value = info.value;
  view.def_property(
      info.name, [value](const ParamsView<M>&) { return value; },
      [&info](ParamsView<M>&, py::object) {
        throw py::attribute_error(std::string("params.") + info.name + ": parameter '" + info.name + "' of model " +
                                  M::name + " is baked into the generated code (value " + info.value_text +
                                  ") and cannot be set at run time; to make it a runtime parameter, remove `baked: true` "
                                  "from it in its model file " + M::model_file + " and regenerate (rebuild)");
      },
      doc.c_str());
}

template <GeneratedModel M>
void bind_params(py::module_& module, py::class_<ModelState<M>>& cls) {
  py::class_<ParamsView<M>> view(module, "Params",
                                 "The parameters of the model file: runtime ones settable, baked ones read-only.");
  for (const auto& info : M::parameters) bind_param_attribute<M>(view, info);
  view.def("as_dict", [](const ParamsView<M>& v) {
    py::dict d;
    for (const auto& info : M::parameters) d[info.name] = py::cast(v).attr(info.name);
    return d;
  }, "Every parameter and its value.");
  view.def("__repr__", [](const ParamsView<M>& v) {
    std::string s = std::string(M::name) + ".Params(";
    bool first = true;
    for (const auto& info : M::parameters) {
      s += (first ? "" : ", ") + std::string(info.name) + "=" + std::string(py::repr(py::cast(v).attr(info.name))) +
           (runtime_param_index<M>(info.name) < 0 ? " (baked)" : "");
      first = false;
    }
    return s + ")";
  });
  cls.def_property_readonly("params", [](ModelState<M>& m) { return ParamsView<M>{&m}; }, py::keep_alive<0, 1>(),
                            "The parameters: m.params.d2 = 0.45 sets a runtime one.");
}

}  // namespace tripodyn::python
