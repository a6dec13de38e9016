#pragma once
/// @file python/bind_analysis.hpp
/// Every analysis of the analysis layer (runtime/include/tripodyn/analysis)
/// that a model can use: the phase portrait on a model with one passive
/// coordinate, the push where it also has a contact, the three-leg stance
/// and the kick-and-swing gait on a tripod15-family model. The module of a model whose analyses are
/// known includes and binds only those (tripodyn_add_python_module's
/// ANALYSES), which saves parsing the others' headers.

#include <pybind11/pybind11.h>

#include "tripodyn/python/bind_gait.hpp"
#include "tripodyn/python/bind_phase_portrait.hpp"
#include "tripodyn/python/bind_push.hpp"
#include "tripodyn/python/bind_three_leg.hpp"

namespace tripodyn::python {

template <GeneratedModel M>
void bind_analysis(py::class_<ModelState<M>>& cls) {
  if constexpr (SinglePassiveModel<M>) {
    bind_phase_portrait<M>(cls);
    if constexpr (M::n_contacts > 0) bind_push<M>(cls);
  }
  if constexpr (analysis::TripodModel<M>) {
    bind_three_leg<M>(cls);
    bind_gait<M>(cls);
  }
}

}  // namespace tripodyn::python
