#pragma once
/// @file tripodyn.hpp
/// The whole runtime in one include. Every algorithm takes a Data<M>
/// (data.hpp) and the state, Pinocchio style, and writes its result into a
/// member of data named after it:
///
/// | algorithm                                    | result                      |
/// |----------------------------------------------|-----------------------------|
/// | inverse_dynamics(data, q, q̇, q̈)             | data.tau                    |
/// | mass_matrix(data, q)                          | data.D (full, symmetric)    |
/// | gravity(data, q)                              | data.g                      |
/// | nonlinear_effects(data, q, q̇)                | data.h = C q̇ + g           |
/// | coriolis_matrix / coriolis_times_velocity     | data.C / data.Cqd           |
/// | inverse_dynamics_derivatives(data, q, q̇, q̈) | data.dtau_dq, data.dtau_dqd |
/// | gravity_derivative(data, q)                   | data.dg_dq                  |
/// | kinetic/potential/mechanical_energy           | returned                    |
/// | contact_jacobians(data, q)                    | data.J_all                  |
/// | contact_jacobian / contact_position / _jdot_qd | returned                   |
/// | forward_dynamics(data, q, q̇, τ)              | data.qdd                    |
/// | constrained_dynamics(data, q, q̇, τ, S)       | data.qdd, data.lambda       |
/// | impact_map / resolve_impact                   | data.qd_plus, data.Lambda   |
/// | linearized_forward_dynamics, simulate         | their own result structs    |
/// | simulate_hybrid(data, q0, q̇0, mode0, u, ...)  | HybridResult: state, events |
///
/// Each computes the sines and cosines of q through data, so they always
/// belong to q (reused, not recomputed, while q stays bitwise the same).
/// The emitted statics (`M::inverse_dynamics(trig, q, q̇, q̈, k, τ)`, ...)
/// stay available as the low level: raw arrays, and a Trig the caller keeps
/// in step with q (docs/generated-code.md).

#include "tripodyn/types.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/data.hpp"

#include "tripodyn/inverse_dynamics.hpp"
#include "tripodyn/mass_matrix.hpp"
#include "tripodyn/gravity.hpp"
#include "tripodyn/nonlinear_effects.hpp"
#include "tripodyn/coriolis.hpp"
#include "tripodyn/derivatives.hpp"
#include "tripodyn/energy.hpp"
#include "tripodyn/contacts.hpp"
#include "tripodyn/contact_kinematics.hpp"

#include "tripodyn/forward_dynamics.hpp"
#include "tripodyn/constrained_dynamics.hpp"
#include "tripodyn/impact.hpp"
#include "tripodyn/linearization.hpp"
#include "tripodyn/simulate.hpp"
#include "tripodyn/hybrid/simulate_hybrid.hpp"
