#pragma once
/// @file types.hpp
/// Eigen aliases sized by a generated model, and the status values every
/// runtime algorithm returns.
///
/// Every alias is fixed-size, or dynamic with a compile-time maximum
/// (`Eigen::Matrix<double, Dynamic, ..., MaxRows, MaxCols>`): such objects
/// live on the stack or inside a Data struct, and resizing them within the
/// maximum never allocates. Matrices are column-major, like the raw arrays
/// of the generated code (`D[i + nq*j]` is row i, column j), so
/// `M::mass_matrix(t, q, k, D.data())` fills a `Matrix<M>` directly.

#include <Eigen/Core>

#include "tripodyn/model_concept.hpp"

namespace tripodyn {

/// Rows of all contacts of M stacked (3 per contact); for a model without
/// contacts 3, the rows of one contact, so that the max-size types below keep
/// the shapes Eigen accepts (a column-major matrix with at most one row and
/// several columns is not one of them). Such a model's contact sets are
/// empty: the objects are resized to 0 rows and never allocate.
template <GeneratedModel M>
inline constexpr int max_contact_rows = M::n_contacts > 0 ? 3 * M::n_contacts : 3;

/// Eigen's storage option for a rows x cols matrix: column-major (as the
/// generated arrays), except a single row of several columns, which Eigen
/// accepts only row-major (a model with one coordinate has 1 x (3|S|)
/// StackedJacobianT). The memory layout of a single row is the same.
constexpr int storage_order(int rows, int cols) noexcept {
  return rows == 1 && cols != 1 ? Eigen::RowMajor : Eigen::ColMajor;
}

/// Size of the largest KKT system of M: nq + 3 n_contacts.
template <GeneratedModel M>
inline constexpr int max_kkt_size = M::nq + max_contact_rows<M>;

using Vector3 = Eigen::Vector3d;

/// Generalized coordinates, velocities, accelerations or forces (nq).
template <GeneratedModel M>
using Vector = Eigen::Matrix<double, M::nq, 1>;

/// nq x nq matrix (mass matrix D, Coriolis matrix C).
template <GeneratedModel M>
using Matrix = Eigen::Matrix<double, M::nq, M::nq>;

/// Jacobian of one contact point, 3 x nq.
template <GeneratedModel M>
using ContactJacobian = Eigen::Matrix<double, 3, M::nq>;

/// Jacobians of a contact set stacked, (3|S|) x nq, |S| <= n_contacts.
template <GeneratedModel M>
using StackedJacobian = Eigen::Matrix<double, Eigen::Dynamic, M::nq, Eigen::ColMajor, max_contact_rows<M>, M::nq>;

/// A vector over the stacked contact rows (3|S|): J qd, Jdot qd, forces, impulses.
template <GeneratedModel M>
using StackedVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, max_contact_rows<M>, 1>;

/// (3|S|) x (3|S|): the operational-space inverse inertia J D^-1 J^T.
template <GeneratedModel M>
using StackedMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, max_contact_rows<M>, max_contact_rows<M>>;

/// nq x (3|S|): D^-1 J^T.
template <GeneratedModel M>
using StackedJacobianT =
    Eigen::Matrix<double, M::nq, Eigen::Dynamic, storage_order(M::nq, Eigen::Dynamic), M::nq, max_contact_rows<M>>;

/// Outcome of a runtime algorithm. Algorithms return a status instead of
/// throwing or returning garbage; `ok` is the only value whose results may
/// be used.
enum class Status : int {
  ok = 0,
  singular_mass_matrix,          ///< a pivot of the LTDL/LDLT of D is <= tolerance (see pivot_index)
  singular_contact_constraints,  ///< J D^-1 J^T is rank-deficient (redundant or degenerate contacts)
  invalid_restitution,           ///< restitution e outside [0, 1]
  no_consistent_contact_set,     ///< no subset of the candidate feet satisfies the impact conditions
  non_finite_state,              ///< NaN or infinity in the state or its derivative
  invalid_argument,              ///< e.g. a time interval or step that cannot be used
  integration_failed,            ///< the adaptive integrator found no acceptable step size
  step_budget_exhausted,         ///< a run took more steps than SimulationOptions::max_steps
  // stop reasons of the hybrid simulator (hybrid/simulate_hybrid.hpp)
  zeno_sequence,           ///< many impacts in a short time (HybridOptions::zeno_impacts within zeno_window)
  slip,                    ///< a stance foot's |λ_t| exceeded μ λ_n (sliding is not modelled)
  fall,                    ///< no foot on the ground for too long, or the platform below its height
  joint_limit,             ///< a coordinate reached one of its limits
  torque_limit,            ///< the controller's torque reached its limit
  event_budget_exhausted,  ///< more events than HybridOptions::max_events
};

/// A short English description of a status, for messages.
constexpr const char* to_string(Status s) noexcept {
  switch (s) {
    case Status::ok: return "ok";
    case Status::singular_mass_matrix: return "singular mass matrix";
    case Status::singular_contact_constraints: return "singular contact constraints (rank-deficient J D^-1 J^T)";
    case Status::invalid_restitution: return "restitution outside [0, 1]";
    case Status::no_consistent_contact_set: return "no consistent contact set";
    case Status::non_finite_state: return "non-finite state";
    case Status::invalid_argument: return "invalid argument";
    case Status::integration_failed: return "integration failed (no acceptable step size)";
    case Status::step_budget_exhausted: return "step budget exhausted (more steps than max_steps)";
    case Status::zeno_sequence: return "Zeno sequence (many impacts in a short time)";
    case Status::slip: return "a stance foot slips (|lambda_t| > mu lambda_n; sliding is not modelled)";
    case Status::fall: return "fall (no foot on the ground for too long, or the platform below its height)";
    case Status::joint_limit: return "a coordinate reached its limit";
    case Status::torque_limit: return "a torque reached its limit";
    case Status::event_budget_exhausted: return "event budget exhausted (more events than max_events)";
  }
  return "unknown status";
}

/// What every runtime algorithm returns (forward_dynamics, constrained_dynamics,
/// the impact map, the linearisation, simulate, the factorisations): a
/// status, where it failed, and a printable reason. The algorithms' result
/// types are Outcomes with their details added (FactorizationInfo,
/// ConstraintInfo, ConstrainedDynamicsResult, ImpactResult,
/// SimulationResult). A status is returned, never thrown: exceptions are
/// for programming errors alone (a contact index out of range).
struct Outcome {
  Status status = Status::ok;
  /// Where it failed, -1 if nowhere: the coordinate of the failing pivot of
  /// D (singular_mass_matrix), the contact of the failing pivot of
  /// J D^-1 Jᵀ (singular_contact_constraints).
  int index = -1;
  constexpr bool ok() const noexcept { return status == Status::ok; }
  constexpr const char* what() const noexcept { return to_string(status); }
};

}  // namespace tripodyn
