#pragma once
/// @file python/bind_analysis.hpp
/// The analysis layer (runtime/include/tripodyn/analysis) on the models
/// that can use it, and nothing of it compiled for the others: the phase
/// portrait on a model with one passive coordinate, the push where it also
/// has a contact, the three-leg stance on a tripod15-family model.

#include <pybind11/pybind11.h>

#include "tripodyn/analysis/three_leg_stance.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/python/model_state.hpp"

namespace tripodyn::python {

namespace py = pybind11;

template <class M>
concept SinglePassiveModel = GeneratedModel<M> && requires { M::passive_coordinates; M::posture; } &&
                             M::passive_coordinates.size() == 1;

}  // namespace tripodyn::python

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
  if constexpr (analysis::TripodModel<M>) bind_three_leg<M>(cls);
}

}  // namespace tripodyn::python
