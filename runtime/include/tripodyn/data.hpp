#pragma once
/// @file data.hpp
/// One Data<M> per model, as Pinocchio has one Data for all algorithms:
/// the parameters and their constants, and every workspace and result of
/// the runtime algorithms (forward_dynamics.hpp, constrained_dynamics.hpp,
/// impact.hpp, simulate.hpp). Algorithms take `(Data<M>&, q, ...)`.
///
/// Every public member holds what its name says, and its comment names the
/// algorithms that set it (one header each, tripodyn.hpp for all): data.D
/// is only ever the full D(q), written by mass_matrix (and the algorithms
/// that need D itself, the impact map); forward and constrained dynamics
/// factorise D with the model's own factorisation, which computes D
/// itself, and leave data.D as it was (a model that emits no
/// factorisation, a hand-written one, has data.D computed and factorised).
///
/// Terms that depend on q alone — the sines and cosines, D(q), its
/// factorisation, the contact Jacobians of every contact — are computed by
/// the steps below and kept together with the q they belong to
/// (Data::configuration()). A later algorithm at the same q (bitwise equal,
/// same pivot tolerance) reuses them: forward dynamics, constrained
/// dynamics and the impact map at one q factorise D once. A different q
/// recomputes them; so does set_params() and invalidate(). Terms that also
/// depend on q̇, τ or a contact set (h, J̇ q̇, the KKT system) are computed on
/// every call. Data::evaluations counts the q-terms actually computed, so
/// callers and tests can see the reuse.
///
/// Nothing here allocates: every member is fixed-size or has a fixed
/// maximum size (types.hpp).

#include <array>
#include <cstddef>
#include <type_traits>

#include <Eigen/Core>

#include "tripodyn/contact_schur.hpp"
#include "tripodyn/contacts.hpp"
#include "tripodyn/mass_matrix_factorization.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/sparse_ltdl.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

namespace detail {
/// A Data member of a model without the function that sets it: no data,
/// and nothing a matrix could be read from.
struct Absent {};
/// T where M emits its derivatives (DifferentiableModel), else Absent.
template <class M, class T>
using IfDifferentiable = std::conditional_t<DifferentiableModel<M>, T, Absent>;
/// T's zero, or Absent.
template <class T>
T zero_or_absent() {
  if constexpr (std::is_same_v<T, Absent>) {
    return {};
  } else {
    return T::Zero();
  }
}
}  // namespace detail

/// How many times each q-only term was computed (not reused).
struct DataEvaluations {
  std::size_t trig = 0;
  std::size_t mass_matrix = 0;
  std::size_t factorizations = 0;
  std::size_t contact_jacobians = 0;  ///< evaluations of the Jacobians of all contacts
};

namespace detail {
/// The compute steps' access to Data's private cache (the steps below, in
/// this header, are its only users).
struct DataAccess {
  template <class Data>
  static auto& cache(Data& d) noexcept {
    return d.cache_;
  }
};
}  // namespace detail

template <GeneratedModel M>
class Data {
 public:
  using Params = typename M::Params;
  using Constants = typename M::Constants;

  explicit Data(const Params& p = Params{}) : params_(p), constants_(M::constants(p)) {}

  /// New parameters: recomputes the constants and drops the q-terms.
  void set_params(const Params& p) {
    params_ = p;
    constants_ = M::constants(p);
    invalidate();
  }
  const Params& params() const noexcept { return params_; }
  const Constants& constants() const noexcept { return constants_; }

  /// Drops the q-terms: the next algorithm recomputes them.
  void invalidate() noexcept {
    cache_.trig = cache_.mass = cache_.factor = cache_.jacobians = false;
  }
  /// The q the kept q-terms belong to (meaningful if has_configuration()).
  const Vector<M>& configuration() const noexcept { return cache_.q; }
  bool has_configuration() const noexcept { return cache_.trig; }

  // --- q-terms (those of configuration()) -------------------------------------
  typename M::Trig trig{};  ///< sin/cos of q: every algorithm (compute_trig)
  /// The full, symmetric mass matrix D(q): mass_matrix, factorize_mass_matrix,
  /// impact_map, resolve_impact, simulate (at q0). Forward and constrained
  /// dynamics do not write it where the model emits its factorisation:
  /// after them, it is D at the q of the last of those (call mass_matrix
  /// for D at q).
  Matrix<M> D = Matrix<M>::Zero();

  /// L^T D L of D(q) (mass_matrix_factorization.hpp: the model's own, or
  /// the generic one on D): forward_dynamics, constrained_dynamics, the
  /// impact map, factorize_mass_matrix(_for_solve).
  MassMatrixFactorization<M> factor;
  FactorizationInfo factor_info{};  ///< outcome of that factorisation
  StackedJacobian<M> J_all;         ///< Jacobians of all contacts (row block k = contact k): contact_jacobians

  // --- per call ----------------------------------------------------------------
  Vector<M> h = Vector<M>::Zero();    ///< C(q, q̇) q̇ + g(q): nonlinear_effects, forward/constrained dynamics
  Vector<M> tau = Vector<M>::Zero();  ///< τ = D q̈ + C q̇ + g: inverse_dynamics
  Vector<M> g = Vector<M>::Zero();    ///< g(q): gravity
  Vector<M> Cqd = Vector<M>::Zero();  ///< C(q, q̇) q̇: coriolis_times_velocity
  Matrix<M> C = Matrix<M>::Zero();    ///< C(q, q̇): coriolis_matrix
  Vector<M> qdd = Vector<M>::Zero();  ///< q̈: forward_dynamics, constrained_dynamics

  // constrained dynamics: the KKT system and its Schur complement
  ContactSet<M> contacts{};  ///< S of the last constrained_dynamics (whose lambda force() reads; impact_map leaves it)
  StackedJacobian<M> J;      ///< J_S (3|S| x nq): constrained_dynamics, impact_map
  StackedVector<M> Jdot_qd;  ///< J̇_S q̇: constrained_dynamics
  ContactSchur<M> schur;     ///< J_S D^-1 J_Sᵀ: constrained_dynamics, impact_map
  StackedVector<M> rhs;      ///< right-hand side of the Schur system
  StackedVector<M> lambda;   ///< λ: forces on the feet, 3 per foot of S in index order, world axes: constrained_dynamics

  // impact map
  StackedVector<M> v_minus;               ///< J_S q̇⁻: impact_map
  StackedVector<M> Lambda;                ///< Λ: impulses, 3 per foot of S: impact_map
  Vector<M> qd_plus = Vector<M>::Zero();  ///< q̇⁺: impact_map

  // derivatives (derivatives.hpp): matrices where M emits them, else Absent
  // (after the members above, whose places the hot paths' code depends on)
  using DerivativeMatrix = detail::IfDifferentiable<M, Matrix<M>>;
  /// ∂τ/∂q of inverse dynamics: inverse_dynamics_derivatives
  [[no_unique_address]] DerivativeMatrix dtau_dq = detail::zero_or_absent<DerivativeMatrix>();
  /// ∂τ/∂q̇ of inverse dynamics: inverse_dynamics_derivatives
  [[no_unique_address]] DerivativeMatrix dtau_dqd = detail::zero_or_absent<DerivativeMatrix>();
  /// ∂g/∂q: gravity_derivative
  [[no_unique_address]] DerivativeMatrix dg_dq = detail::zero_or_absent<DerivativeMatrix>();

  DataEvaluations evaluations{};  ///< counts of the q-terms computed (not reused)

  /// Force on contact k (world axes) from the last constrained_dynamics;
  /// zero if k is not in S.
  Vector3 force(int k) const {
    const int r = contacts.rank(k);
    return r < 0 ? Vector3::Zero() : Vector3(lambda.template segment<3>(3 * r));
  }


 private:
  /// Which q-terms hold for which q: maintained by the compute steps below
  /// (compute_trig, compute_mass_matrix, factorize_mass_matrix,
  /// compute_contact_jacobians) alone.
  struct Cache {
    Vector<M> q = Vector<M>::Zero();
    bool trig = false, mass = false, factor = false, jacobians = false;
    double pivot_tolerance = 0.0;
    const double* pivot_reference = nullptr;
  };
  friend struct detail::DataAccess;
  Cache cache_{};
  Params params_;
  Constants constants_;
};

/// sin/cos of q into data.trig (kept if data already holds q).
template <GeneratedModel M>
void compute_trig(Data<M>& data, const Vector<M>& q) {
  auto& c = detail::DataAccess::cache(data);
  if (c.trig && (c.q.array() == q.array()).all()) return;  // NaN never equals: recomputed
  data.invalidate();  // every q-term is stale (the pivot options count only with c.factor)
  c.q = q;
  M::trig(q.data(), data.trig);
  c.trig = true;
  ++data.evaluations.trig;
}

/// D(q) into data.D (kept if data already holds it for q).
template <GeneratedModel M>
void compute_mass_matrix(Data<M>& data, const Vector<M>& q) {
  compute_trig(data, q);
  auto& c = detail::DataAccess::cache(data);
  if (c.mass) return;
  M::mass_matrix(data.trig, q.data(), data.constants(), data.D.data());
  c.mass = true;
  ++data.evaluations.mass_matrix;
}

namespace detail {
/// Whether data holds the factorisation of D at its q for these pivot options.
template <GeneratedModel M>
bool holds_factorization(const Data<M>& data, const PivotOptions& opt) {
  const auto& c = DataAccess::cache(data);
  return c.factor && c.pivot_tolerance == opt.relative_tolerance && c.pivot_reference == opt.reference_diagonal;
}
/// Records the factorisation data.factor has just made at data's q with
/// these options: its outcome, the options, the count.
template <GeneratedModel M>
FactorizationInfo record_factorization(Data<M>& data, const PivotOptions& opt, const FactorizationInfo& info) {
  auto& c = DataAccess::cache(data);
  data.factor_info = info;
  c.factor = true;
  c.pivot_tolerance = opt.relative_tolerance;
  c.pivot_reference = opt.reference_diagonal;
  ++data.evaluations.factorizations;
  return data.factor_info;
}
/// data.factor := the factorisation of D at data's q: the model's own
/// (which computes D itself), else the generic one of data.D.
template <GeneratedModel M>
FactorizationInfo factorize_at_configuration(Data<M>& data, const PivotOptions& opt) {
  if constexpr (MassMatrixFactorization<M>::emitted) {
    return record_factorization(data, opt, data.factor.factorize(data.trig, data.configuration(), data.constants(), opt));
  } else {
    return record_factorization(data, opt, data.factor.factorize(data.D, opt));
  }
}
}  // namespace detail

/// D(q) and its L^T D L factorisation (kept if data already holds them for q
/// and the same tolerance). The returned info is also in data.factor_info.
template <GeneratedModel M>
FactorizationInfo factorize_mass_matrix(Data<M>& data, const Vector<M>& q, const PivotOptions& opt = {}) {
  compute_mass_matrix(data, q);
  if (detail::holds_factorization(data, opt)) return data.factor_info;
  return detail::factorize_at_configuration(data, opt);
}

/// The factorisation alone, for solves (forward and constrained dynamics,
/// the integrator's check of a state): as factorize_mass_matrix, but where
/// the model emits its factorisation, D itself is not computed into data.D
/// (the model's factorisation computes what it reads of D, in its own
/// layout). The same bits either way.
template <GeneratedModel M>
FactorizationInfo factorize_mass_matrix_for_solve(Data<M>& data, const Vector<M>& q, const PivotOptions& opt = {}) {
  if constexpr (MassMatrixFactorization<M>::emitted) {
    compute_trig(data, q);
    if (detail::holds_factorization(data, opt)) return data.factor_info;
    return detail::factorize_at_configuration(data, opt);
  } else {
    return factorize_mass_matrix(data, q, opt);
  }
}

/// The Jacobians of all contacts at q into data.J_all (kept if data already
/// holds them for q).
template <GeneratedModel M>
void compute_contact_jacobians(Data<M>& data, const Vector<M>& q) {
  compute_trig(data, q);
  auto& c = detail::DataAccess::cache(data);
  if (c.jacobians) return;
  stacked_jacobian<M>(data.trig, q, data.constants(), ContactSet<M>::all(), data.J_all);
  c.jacobians = true;
  ++data.evaluations.contact_jacobians;
}

/// J_S: the rows of data.J_all of the contacts in S, in index order.
template <GeneratedModel M>
void select_contact_rows(const StackedJacobian<M>& J_all, ContactSet<M> S, StackedJacobian<M>& J) {
  J.resize(3 * S.size(), M::nq);
  int i = 0;
  for (int k : S) J.template middleRows<3>(3 * i++) = J_all.template middleRows<3>(3 * k);
}

}  // namespace tripodyn
