#pragma once
// Helpers for the tests of the runtime on the *generated* models: Eigen views
// of the emitted functions, reproducible random regular states, states with
// feet on the ground plane z = 0, velocities with prescribed foot
// velocities, and independent (dense, full-pivot LU) reference solves of the
// impact map. Nothing here calls the runtime's solvers: the references are
// assembled from the model functions and Eigen only.

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "dense_linear_algebra.hpp"
#include "leg3.hpp"
#include "pendulum2.hpp"
#include "semisimple.hpp"
#include "tripod12.hpp"
#include "tripod15.hpp"
#include "tripodyn/contacts.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn::rtm {

using models::leg3;
using models::pendulum2;
using models::semisimple;
using models::tripod12;
using models::tripod15;

using Eigen::MatrixXd;
using Eigen::VectorXd;

/// The model functions at one q, as Eigen objects.
template <class M>
struct Eval {
  typename M::Params p{};
  typename M::Constants consts{};
  typename M::Trig t{};
  Vector<M> q;
  explicit Eval(const Vector<M>& qv, typename M::Params params = {}) : p(params), consts(M::constants(params)), q(qv) { M::trig(q.data(), t); }
  Matrix<M> D() const {
    Matrix<M> m;
    M::mass_matrix(t, q.data(), consts, m.data());
    return m;
  }
  Vector<M> g() const {
    Vector<M> v;
    M::gravity(t, q.data(), consts, v.data());
    return v;
  }
  Vector<M> h(const Vector<M>& qd) const {
    Vector<M> v;
    M::nonlinear_effects(t, q.data(), qd.data(), consts, v.data());
    return v;
  }
  Vector<M> tau(const Vector<M>& qd, const Vector<M>& qdd) const {
    Vector<M> v;
    M::inverse_dynamics(t, q.data(), qd.data(), qdd.data(), consts, v.data());
    return v;
  }
  double K(const Vector<M>& qd) const { return M::kinetic_energy(t, q.data(), qd.data(), consts); }
  double P() const { return M::potential_energy(t, q.data(), consts); }
  Eigen::Vector3d pos(int k) const {
    Eigen::Vector3d v;
    M::contact_position(k, t, q.data(), consts, v.data());
    return v;
  }
  ContactJacobian<M> J(int k) const {
    ContactJacobian<M> j;
    M::contact_jacobian(k, t, q.data(), consts, j.data());
    return j;
  }
  Eigen::Vector3d Jdot_qd(int k, const Vector<M>& qd) const {
    Eigen::Vector3d v;
    M::contact_jdot_qd(k, t, q.data(), qd.data(), consts, v.data());
    return v;
  }
  /// Jacobians of the contacts `feet` stacked (rows 3i..3i+2 = feet[i]), dense.
  MatrixXd J(const std::vector<int>& feet) const {
    MatrixXd out(3 * static_cast<Eigen::Index>(feet.size()), M::nq);
    for (std::size_t i = 0; i < feet.size(); ++i) out.middleRows(3 * static_cast<Eigen::Index>(i), 3) = J(feet[i]);
    return out;
  }
};

/// A seeded random source.
struct Rng {
  std::mt19937_64 gen;
  explicit Rng(std::uint64_t seed) : gen(seed) {}
  double u(double a, double b) { return std::uniform_real_distribution<double>(a, b)(gen); }
  template <class M>
  Vector<M> vec(double a, double b) {
    Vector<M> v;
    for (int i = 0; i < M::nq; ++i) v(i) = u(a, b);
    return v;
  }
};

/// A random configuration of M away from its singular configurations:
/// pendulum2 d in [0.3, 1.5]; tripod12 foot tilt q2 in [0.3, 1.2] (q2 = 0:
/// yaw and twist share an axis); tripod15 Euler pitch q5 in [-1, 1]
/// (+-pi/2: yaw and roll share an axis); semisimple theta2c in [-1, 1]
/// (d1 + d2 cos theta2c = 0 puts leg C's knee mass on the hip-yaw axis).
template <class M>
Vector<M> random_q(Rng& r) {
  Vector<M> q = r.vec<M>(-1.2, 1.2);
  if constexpr (std::is_same_v<M, pendulum2>) q(0) = r.u(0.3, 1.5);
  if constexpr (std::is_same_v<M, tripod12>) q(1) = r.u(0.3, 1.2);
  if constexpr (std::is_same_v<M, tripod15>) q(4) = r.u(-1.0, 1.0);
  if constexpr (std::is_same_v<M, semisimple>) {
    q(0) = r.u(-0.5, 0.5);
    q(2) = r.u(-1.0, 1.0);
  }
  return q;
}

/// qd with the foot velocities J_feet qd = target (3 per foot), plus a random
/// part in the null space of J_feet (the robot's free motion: rolling about
/// the stance feet, moving legs).
template <class M>
Vector<M> velocity_with_foot_velocities(const Vector<M>& q, const std::vector<int>& feet, const VectorXd& target,
                                        Rng& r, double null_scale = 1.0) {
  const MatrixXd J = Eval<M>(q).J(feet);
  const VectorXd rnd = r.vec<M>(-null_scale, null_scale);
  const Eigen::CompleteOrthogonalDecomposition<MatrixXd> cod(J);
  const VectorXd v = rnd + cod.solve(target - J * rnd);
  return v;
}

// ---------------------------------------------------------------------------
// tripod15 with its feet on the ground plane z = 0
// ---------------------------------------------------------------------------

/// The platform orientation (Z-Y-X Euler angles q4, q5, q6) and height q3
/// that put the three feet of tripod15, with the leg angles of q (q7..q15),
/// on the plane z = 0, the platform above it. Returns false if the feet do
/// not span a plane. q1, q2 (x, y) and q4 (yaw) are kept.
inline bool place_tripod15_on_ground(Vector<tripod15>& q) {
  // Feet in the platform frame: the base pose at zero is the identity.
  Vector<tripod15> qb = q;
  for (int i = 0; i < 6; ++i) qb(i) = 0.0;
  const Eval<tripod15> e0(qb);
  const Eigen::Vector3d a = e0.pos(0), b = e0.pos(1), c = e0.pos(2);
  Eigen::Vector3d n = (b - a).cross(c - a);
  if (!(n.norm() > 1e-9)) return false;
  n.normalize();
  if (n.dot(-a) < 0) n = -n;  // from the feet towards the platform centre
  // R^T e_z = n with R = Rz(q4) Ry(q5) Rx(q6): R^T e_z = (-s5, c5 s6, c5 c6).
  q(4) = -std::asin(std::clamp(n.x(), -1.0, 1.0));
  q(5) = std::atan2(n.y(), n.z());
  // Height: foot A at z = 0 (then B and C too).
  q(2) = 0.0;
  const Eval<tripod15> e1(q);
  q(2) = -e1.pos(0).z();
  return true;
}

/// Leg angles of tripod15 for a standing posture: hip yaw in [-0.5, 0.5],
/// hip pitch in [0.3, 0.9], knee in [0.6, 1.5] (feet below the hips).
inline void random_standing_legs(Vector<tripod15>& q, Rng& r) {
  for (int leg = 0; leg < 3; ++leg) {
    q(6 + 3 * leg) = r.u(-0.5, 0.5);
    q(7 + 3 * leg) = r.u(0.3, 0.9);
    q(8 + 3 * leg) = r.u(0.6, 1.5);
  }
}

/// A standing tripod15: three feet on z = 0, platform above.
inline Vector<tripod15> random_standing_tripod15(Rng& r) {
  for (;;) {
    Vector<tripod15> q = Vector<tripod15>::Zero();
    q(0) = r.u(-0.5, 0.5);
    q(1) = r.u(-0.5, 0.5);
    q(3) = r.u(-3.0, 3.0);
    random_standing_legs(q, r);
    if (!place_tripod15_on_ground(q)) continue;
    if (std::abs(q(4)) > 1.0) continue;  // keep the Euler pitch regular
    return q;
  }
}

// ---------------------------------------------------------------------------
// tripod12 with feet B and C on the ground plane z = 0
// ---------------------------------------------------------------------------

/// Adjusts the knees of legs B and C (q9, q12) by Newton's method so that
/// feet B and C are on z = 0 (foot A is the world origin). False if it
/// does not converge to a knee angle within (0.05, 2.8).
inline bool place_tripod12_on_ground(Vector<tripod12>& q) {
  for (int foot = 0; foot < 2; ++foot) {
    const int knee = foot == 0 ? 8 : 11;
    bool done = false;
    for (int it = 0; it < 50 && !done; ++it) {
      const Eval<tripod12> e(q);
      const double z = e.pos(foot).z();
      const double dz = e.J(foot)(2, knee);
      if (std::abs(z) < 1e-13) {
        done = true;
        break;
      }
      if (!(std::abs(dz) > 1e-6)) return false;
      q(knee) -= std::clamp(z / dz, -0.3, 0.3);
    }
    if (!done || !(q(knee) > 0.05 && q(knee) < 2.8)) return false;
  }
  return true;
}

/// A tripod12 standing on three feet: foot A at the origin, B and C on z = 0,
/// the platform above the ground. Leg A's posture is that of a standing
/// tripod15 leg (hip pitch th2, knee th3; found with feet B and C then on
/// the ground by symmetry): foot tilt q2 = pi/2 - th2 - th3 (+- a platform
/// tilt), knee q4 = th3, hip pitch q5 = th2; q2 is kept in [0.3, 1.2].
inline Vector<tripod12> random_standing_tripod12(Rng& r) {
  for (;;) {
    Vector<tripod12> q;
    const double th2 = r.u(0.2, 0.6), th3 = r.u(0.3, 0.7);
    q(0) = r.u(-3.0, 3.0);                                       // foot A yaw (heading)
    q(1) = 0.5 * std::numbers::pi - th2 - th3 + r.u(-0.1, 0.1);  // foot A tilt
    q(2) = r.u(-0.2, 0.2);                                       // twist
    q(3) = th3;                                                  // knee A
    q(4) = th2;                                                  // hip pitch A
    q(5) = r.u(-0.3, 0.3);                                       // hip yaw A
    for (int leg = 0; leg < 2; ++leg) {
      q(6 + 3 * leg) = r.u(-0.4, 0.4);
      q(7 + 3 * leg) = r.u(0.2, 0.9);
      q(8 + 3 * leg) = r.u(0.5, 1.5);
    }
    if (!(q(1) >= 0.3 && q(1) <= 1.2)) continue;
    if (!place_tripod12_on_ground(q)) continue;
    if (!q.allFinite()) continue;
    return q;
  }
}

// ---------------------------------------------------------------------------
// Independent reference for the impact map
// ---------------------------------------------------------------------------

/// The impact map at the feet `S` solved as one dense KKT system with
/// Eigen's FullPivLU:
///   [D  -J_S^T] [qd+   ]   [ D qd-      ]
///   [J_S  0   ] [Lambda] = [-E J_S qd-  ],  E = diag(0, 0, e) per foot.
struct ReferenceImpact {
  VectorXd qd_plus;
  VectorXd Lambda;  ///< 3 per foot of S, in the order of S
  bool regular = false;
};

template <class M>
ReferenceImpact reference_impact(const Vector<M>& q, const Vector<M>& qdm, const std::vector<int>& S, double e) {
  const Eval<M> ev(q);
  const MatrixXd D = ev.D();
  const MatrixXd J = ev.J(S);
  const Eigen::Index n = M::nq, m = J.rows();
  MatrixXd K = MatrixXd::Zero(n + m, n + m);
  K.topLeftCorner(n, n) = D;
  K.topRightCorner(n, m) = -J.transpose();
  K.bottomLeftCorner(m, n) = J;
  VectorXd rhs(n + m);
  VectorXd bottom = J * qdm;
  for (Eigen::Index i = 0; i < m; ++i) bottom(i) *= (i % 3 == 2) ? -e : 0.0;
  rhs << D * qdm, bottom;
  const testing::FullLuSolution lu = testing::full_lu_solve_checked(K, rhs);
  ReferenceImpact out;
  out.regular = lu.invertible;
  const VectorXd z = lu.x;
  out.qd_plus = z.head(n);
  out.Lambda = z.tail(m);
  return out;
}

/// Thesis eq. 3.28 as printed: [D  dP/dq^T; dP/dq  0][qd+; F] = [D qd-; 0],
/// solved with FullPivLU (F = -Lambda: the thesis' force on the other side).
template <class M>
ReferenceImpact thesis_eq_3_28(const Vector<M>& q, const Vector<M>& qdm, const std::vector<int>& S) {
  const Eval<M> ev(q);
  const MatrixXd D = ev.D();
  const MatrixXd J = ev.J(S);
  const Eigen::Index n = M::nq, m = J.rows();
  MatrixXd K = MatrixXd::Zero(n + m, n + m);
  K.topLeftCorner(n, n) = D;
  K.topRightCorner(n, m) = J.transpose();
  K.bottomLeftCorner(m, n) = J;
  VectorXd rhs = VectorXd::Zero(n + m);
  rhs.head(n) = D * qdm;
  const testing::FullLuSolution lu = testing::full_lu_solve_checked(K, rhs);
  ReferenceImpact out;
  out.regular = lu.invertible;
  const VectorXd z = lu.x;
  out.qd_plus = z.head(n);
  out.Lambda = -z.tail(m);
  return out;
}

/// Members of a bitmask over contact indices, increasing.
inline std::vector<int> members(std::uint32_t mask) {
  std::vector<int> v;
  for (int k = 0; k < 32; ++k)
    if ((mask >> k) & 1u) v.push_back(k);
  return v;
}

/// Is the impact at S (a subset of the candidates) consistent: every foot in
/// S pushes (Lambda_z >= -tol), no candidate outside S penetrates
/// (v+_z >= -tol)? Computed with the dense reference.
template <class M>
bool reference_consistent(const Vector<M>& q, const Vector<M>& qdm, std::uint32_t candidates, std::uint32_t S, double e,
                          double tol = 1e-9, ReferenceImpact* out = nullptr) {
  const std::vector<int> s = members(S);
  const ReferenceImpact ref = reference_impact<M>(q, qdm, s, e);
  if (out) *out = ref;
  if (!ref.regular) return false;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (ref.Lambda(3 * static_cast<Eigen::Index>(i) + 2) < -tol) return false;
  const Eval<M> ev(q);
  for (int k : members(candidates & ~S))
    if (ev.J(k).row(2).dot(ref.qd_plus) < -tol) return false;
  return true;
}

/// Size of the largest consistent subset of the candidates (dense
/// reference), -1 if none.
template <class M>
int reference_largest_consistent_size(const Vector<M>& q, const Vector<M>& qdm, std::uint32_t candidates, double e,
                                      double tol = 1e-9) {
  int best = -1;
  for (std::uint32_t S = 0; S <= candidates; ++S) {
    if ((S & ~candidates) != 0) continue;
    const int size = __builtin_popcount(S);
    if (size <= best) continue;
    if (reference_consistent<M>(q, qdm, candidates, S, e, tol)) best = size;
  }
  return best;
}

/// The ContactSet of the contact indices `feet`.
template <class M>
ContactSet<M> contact_set(const std::vector<int>& feet) {
  ContactSet<M> s;
  for (int k : feet) s.insert(k);
  return s;
}

/// "1.0000000000000000,2.0,..." with 17 significant digits (for the CLI).
template <class V>
std::string csv(const V& v) {
  std::string s;
  char buf[40];
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%.17g", i ? "," : "", v(i));
    s += buf;
  }
  return s;
}

}  // namespace tripodyn::rtm
