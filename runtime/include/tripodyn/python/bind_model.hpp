#pragma once
/// @file python/bind_model.hpp
/// The Python module of one generated model M (written per model by
/// tripodyn_add_python_module(), cmake/TripodynPython.cmake):
///
///     PYBIND11_MODULE(tripodyn_model_leg3, module) {
///       auto cls = tripodyn::python::bind_model<tripodyn::models::leg3>(module);
///       tripodyn::python::bind_analysis<tripodyn::models::leg3>(cls);
///     }
///
/// makes `module.Model`, the class that tripodyn.models.leg3() instantiates:
/// the model's facts (names, coordinates, contacts, parameters), its
/// parameters as attributes (bind_params.hpp), the runtime algorithms on
/// one state or a batch (bind_dynamics.hpp, bind_contacts.hpp,
/// bind_solvers.hpp, bind_simulate.hpp) and its viewer page (bind_view.hpp). The analyses are bound on the
/// class it returns: bind_analysis<M>(cls) binds every one the model can
/// use, bind_phase_portrait / bind_push / bind_three_leg one each (the
/// module source includes only the headers of those it binds). One
/// translation unit per model compiles all of it.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

#include "tripodyn/python/bind_contacts.hpp"
#include "tripodyn/python/bind_dynamics.hpp"
#include "tripodyn/python/bind_params.hpp"
#include "tripodyn/python/bind_reference_loop.hpp"
#include "tripodyn/python/bind_simulate.hpp"
#include "tripodyn/python/bind_solvers.hpp"
#include "tripodyn/python/bind_view.hpp"
#include "tripodyn/python/model_state.hpp"

namespace tripodyn::python {

/// A tuple of the names in a std::array of const char*.
template <class Names>
py::tuple name_tuple(const Names& names) {
  py::tuple t(names.size());
  for (std::size_t i = 0; i < names.size(); ++i) t[i] = py::str(names[i]);
  return t;
}

template <GeneratedModel M>
void bind_model_facts(py::class_<ModelState<M>>& cls) {
  cls.def_property_readonly("name", [](const ModelState<M>&) { return M::name; });
  cls.def_property_readonly("nq", [](const ModelState<M>&) { return M::nq; }, "Number of coordinates.");
  cls.def_property_readonly("coordinate_names", [](const ModelState<M>&) { return name_tuple(M::coordinate_names); });
  cls.def_property_readonly("contact_names", [](const ModelState<M>&) { return name_tuple(M::contact_names); });
  if constexpr (requires { M::description; M::model_file; M::passive_coordinates; M::posture; }) {
    cls.def_property_readonly("description", [](const ModelState<M>&) { return M::description; });
    cls.def_property_readonly("model_file", [](const ModelState<M>&) { return M::model_file; });
    cls.def_property_readonly("passive_coordinates", [](const ModelState<M>&) {
      py::tuple t(M::passive_coordinates.size());
      for (std::size_t i = 0; i < M::passive_coordinates.size(); ++i) t[i] = M::passive_coordinates[i];
      return t;
    }, "Indices of the coordinates no actuator drives.");
    cls.def_property_readonly("posture", [](const ModelState<M>&) {
      py::array_t<double> q(M::nq);
      for (int i = 0; i < M::nq; ++i) q.mutable_data()[i] = M::posture[static_cast<std::size_t>(i)];
      return q;
    }, "The model file's reference posture.");
  }
  cls.def("__repr__", [](const ModelState<M>&) {
    return std::string("<tripodyn model ") + M::name + ": " + std::to_string(M::nq) + " coordinates, " +
           std::to_string(M::n_contacts) + " contacts>";
  });
}

template <GeneratedModel M>
py::class_<ModelState<M>> bind_model(py::module_& module) {
  module.doc() = std::string("tripodyn's generated model ") + M::name + " (use tripodyn.models." + M::name + "())";
  module.attr("name") = M::name;
  py::class_<ModelState<M>> cls(module, "Model");
  cls.def(py::init<>(), "The model with the model file's parameter values.");
  bind_model_facts<M>(cls);
  bind_params<M>(module, cls);
  bind_dynamics_terms<M>(cls);
  bind_energies<M>(cls);
  bind_derivatives<M>(cls);
  bind_contacts<M>(cls);
  bind_forward_dynamics<M>(cls);
  bind_impact<M>(cls);
  bind_simulate<M>(cls);
  bind_reference_loop<M>(cls);
  bind_view<M>(cls);
  return cls;
}

}  // namespace tripodyn::python
