#pragma once
/// @file mass_matrix.hpp
/// The mass matrix D(q) (thesis eq. 2.15), Pinocchio's `crba`.
///
/// `mass_matrix(data, q)` writes the full, symmetric D(q) into data.D (the
/// emitted M::mass_matrix). It is kept for q: a second call at the same q,
/// or the impact map there, reuses it. Forward and constrained dynamics do
/// not write data.D (the model's factorisation computes what it reads of D
/// itself), so data.D is D at the q of the last algorithm that computed
/// it: mass_matrix, factorize_mass_matrix, impact_map, resolve_impact.

#include "tripodyn/data.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

/// D(q) into data.D.
template <GeneratedModel M>
const Matrix<M>& mass_matrix(Data<M>& data, const Vector<M>& q) {
  compute_mass_matrix(data, q);
  return data.D;
}

}  // namespace tripodyn
