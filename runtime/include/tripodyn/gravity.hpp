#pragma once
/// @file gravity.hpp
/// The generalised gravity g(q) = ∂P/∂q (thesis eq. 2.15), Pinocchio's
/// `computeGeneralizedGravity`, into data.g.

#include "tripodyn/data.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

/// g(q) into data.g.
template <GeneratedModel M>
const Vector<M>& gravity(Data<M>& data, const Vector<M>& q) {
  compute_trig(data, q);
  M::gravity(data.trig, q.data(), data.constants(), data.g.data());
  return data.g;
}

}  // namespace tripodyn
