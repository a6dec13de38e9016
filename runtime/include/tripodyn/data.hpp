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
/// factorise D's lower triangle from a private workspace and leave data.D
/// as it was.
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
#include "tripodyn/model_concept.hpp"
#include "tripodyn/sparse_ltdl.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

namespace detail {
/// Models generated with mass_matrix_lower (tripodyn-gen emits it beside mass_matrix).
template <class M>
concept EmitsLowerMassMatrix = requires(const typename M::Trig& t, const double* x, const typename M::Constants& k,
                                        double* out) { M::mass_matrix_lower(t, x, k, out); };
/// Models generated with mass_matrix_lanes, whose layout the factorisation
/// reads (the legs are its repeated branches: in vectors with g++ on x86-64
/// and AVX2, unpacked into the loop over them elsewhere).
template <class M>
concept EmitsLaneMassMatrix =
    requires(const typename M::Trig& t, const double* x, const typename M::Constants& k, double* out) {
      M::mass_matrix_lanes(t, x, k, out, out);
      M::mass_matrix_lanes_layout.size;
    } && MassMatrixFactorization<M>::Ltdl::reads_branch_lanes(M::mass_matrix_lanes_layout);
/// Doubles of Data's lane workspace: the legs' rows of D as mass_matrix_lanes writes them.
template <class M>
constexpr std::size_t lane_mass_matrix_size() {
  if constexpr (EmitsLaneMassMatrix<M>) {
    return static_cast<std::size_t>(M::mass_matrix_lanes_layout.size);
  } else {
    return 0;
  }
}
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
  std::size_t mass_matrix_lower = 0;  ///< D's lower triangle alone, or as lanes (factorize_mass_matrix_for_solve)
  std::size_t factorizations = 0;
  std::size_t contact_jacobians = 0;  ///< evaluations of the Jacobians of all contacts
};

namespace detail {
/// The compute steps' access to Data's private cache and factorisation
/// workspace (the steps below, in this header, are its only users).
struct DataAccess {
  template <class Data>
  static auto& cache(Data& d) noexcept {
    return d.cache_;
  }
  template <class Data>
  static auto& D_lower(Data& d) noexcept {
    return d.D_lower_;
  }
  template <class Data>
  static auto& D_lanes(Data& d) noexcept {
    return d.D_lanes_;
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
    cache_.trig = cache_.mass = cache_.mass_lower = cache_.factor = cache_.jacobians = false;
  }
  /// The q the kept q-terms belong to (meaningful if has_configuration()).
  const Vector<M>& configuration() const noexcept { return cache_.q; }
  bool has_configuration() const noexcept { return cache_.trig; }

  // --- q-terms (those of configuration()) -------------------------------------
  typename M::Trig trig{};  ///< sin/cos of q: every algorithm (compute_trig)
  /// The full, symmetric mass matrix D(q): mass_matrix, factorize_mass_matrix,
  /// impact_map, resolve_impact, simulate (at q0). Forward and constrained
  /// dynamics do not write it: after them, it is D at the q of the last of
  /// those (call mass_matrix for D at q).
  Matrix<M> D = Matrix<M>::Zero();

 private:
  friend struct detail::DataAccess;
  /// The factorisation's input where forward and constrained dynamics make
  /// it without D: D's lower triangle (mass_matrix_lower), zero above it;
  /// where the model emits mass_matrix_lanes (tripod15), only the trunk's
  /// rows, the legs' rows being in D_lanes_ as the factorisation's lanes read
  /// them (detail::kept_lower_triangle puts the two together).
  Matrix<M> D_lower_ = Matrix<M>::Zero();
  alignas(32) std::array<double, detail::lane_mass_matrix_size<M>()> D_lanes_{};

 public:
  /// L^T D L of D(q): forward_dynamics, constrained_dynamics, the impact
  /// map, factorize_mass_matrix(_for_solve).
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
    bool trig = false, mass = false, mass_lower = false, factor = false, jacobians = false;
    double pivot_tolerance = 0.0;
    const double* pivot_reference = nullptr;
  };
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
/// data.factor := the factorisation of H (D at data's q, or its lower
/// triangle: the factorisation reads no other entry).
template <GeneratedModel M>
FactorizationInfo factorize_into(Data<M>& data, const Matrix<M>& H, const PivotOptions& opt) {
  return record_factorization(data, opt, data.factor.factorize(H, opt));
}
}  // namespace detail

/// D(q) and its L^T D L factorisation (kept if data already holds them for q
/// and the same tolerance). The returned info is also in data.factor_info.
template <GeneratedModel M>
FactorizationInfo factorize_mass_matrix(Data<M>& data, const Vector<M>& q, const PivotOptions& opt = {}) {
  compute_mass_matrix(data, q);
  if (detail::holds_factorization(data, opt)) return data.factor_info;
  return detail::factorize_into(data, data.D, opt);
}

/// The factorisation alone, for solves (forward and constrained dynamics,
/// the integrator's check of a state): as
/// factorize_mass_matrix, but where the model emits mass_matrix_lower, D
/// itself is not computed: its lower triangle, all the factorisation reads,
/// goes into Data's private workspace (kept for q like D) with about half the stores.
/// The same entries, so the same bits. If data already holds D for q, it is
/// factorised from D.
template <GeneratedModel M>
FactorizationInfo factorize_mass_matrix_for_solve(Data<M>& data, const Vector<M>& q, const PivotOptions& opt = {}) {
  if constexpr (detail::EmitsLowerMassMatrix<M>) {
    compute_trig(data, q);
    auto& c = detail::DataAccess::cache(data);
    auto& D_lower = detail::DataAccess::D_lower(data);
    if (detail::holds_factorization(data, opt)) return data.factor_info;
    if constexpr (detail::EmitsLaneMassMatrix<M>) {
      // the legs' rows as vectors, stored and loaded as such (docs/legs-as-lanes.md)
      if (!c.mass) {
        if (!c.mass_lower) {
          M::mass_matrix_lanes(data.trig, q.data(), data.constants(), D_lower.data(),
                               detail::DataAccess::D_lanes(data).data());
          c.mass_lower = true;
          ++data.evaluations.mass_matrix_lower;
        }
        const FactorizationInfo info =
            data.factor.factorize_from_lanes(D_lower, detail::DataAccess::D_lanes(data).data(), opt);
        return detail::record_factorization(data, opt, info);
      }
    } else if (!c.mass && !c.mass_lower) {
      M::mass_matrix_lower(data.trig, q.data(), data.constants(), D_lower.data());
      c.mass_lower = true;
      ++data.evaluations.mass_matrix_lower;
    }
    // one call of the factorisation, so that g++ still inlines leg3's
    return detail::factorize_into(data, c.mass ? data.D : D_lower, opt);
  } else {
    return factorize_mass_matrix(data, q, opt);
  }
}

namespace detail {
/// D's lower triangle as data keeps it for its q (after
/// factorize_mass_matrix_for_solve), zero above the diagonal: the private
/// workspace, with the legs' rows from the lanes where the model emits
/// mass_matrix_lanes; or from D, where data holds D for q. What the
/// factorisation read, for tests of that path (mass_matrix gives D).
template <GeneratedModel M>
Matrix<M> kept_lower_triangle(const Data<M>& data) {
  if (DataAccess::cache(data).mass) return data.D.template triangularView<Eigen::Lower>();
  Matrix<M> L = DataAccess::D_lower(data);
  if constexpr (EmitsLaneMassMatrix<M>)
    MassMatrixFactorization<M>::Ltdl::unpack_branch_lanes(DataAccess::D_lanes(data).data(), L);
  return L;
}
}  // namespace detail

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
