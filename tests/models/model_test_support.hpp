#pragma once
// Shared helpers for the tests of the generated models: Eigen views of the
// emitted functions, random regular states, finite differences.

#include <Eigen/Dense>

#include <random>

#include "dense_linear_algebra.hpp"
#include "leg3.hpp"
#include "pendulum2.hpp"
#include "semisimple.hpp"
#include "tripod12.hpp"
#include "tripod15.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn::test {

// the runtime's per-model Eigen types, under the short names the tests use
template <class M>
using Vec = tripodyn::Vector<M>;
template <class M>
using Mat = tripodyn::Matrix<M>;
template <class M>
using Jac = tripodyn::ContactJacobian<M>;

template <class M>
struct Eval {
  typename M::Params p{};
  typename M::Constants consts{};
  typename M::Trig t{};
  const double* q = nullptr;
  explicit Eval(const Vec<M>& qv, typename M::Params params = {}) : p(params), consts(M::constants(params)), q(qv.data()) { M::trig(q, t); }
  Mat<M> D() const {
    Mat<M> m;
    M::mass_matrix(t, q, consts, m.data());
    return m;
  }
  Mat<M> C(const Vec<M>& qd) const {
    Mat<M> m;
    M::coriolis_matrix(t, q, qd.data(), consts, m.data());
    return m;
  }
  Vec<M> Cqd(const Vec<M>& qd) const {
    Vec<M> v;
    M::coriolis_vector(t, q, qd.data(), consts, v.data());
    return v;
  }
  Vec<M> g() const {
    Vec<M> v;
    M::gravity(t, q, consts, v.data());
    return v;
  }
  Vec<M> h(const Vec<M>& qd) const {
    Vec<M> v;
    M::nonlinear_effects(t, q, qd.data(), consts, v.data());
    return v;
  }
  Vec<M> tau(const Vec<M>& qd, const Vec<M>& qdd) const {
    Vec<M> v;
    M::inverse_dynamics(t, q, qd.data(), qdd.data(), consts, v.data());
    return v;
  }
  double K(const Vec<M>& qd) const { return M::kinetic_energy(t, q, qd.data(), consts); }
  double P() const { return M::potential_energy(t, q, consts); }
  Eigen::Vector3d pos(int k) const {
    Eigen::Vector3d v;
    M::contact_position(k, t, q, consts, v.data());
    return v;
  }
  Jac<M> J(int k) const {
    Jac<M> j;
    M::contact_jacobian(k, t, q, consts, j.data());
    return j;
  }
  Eigen::Vector3d Jdot_qd(int k, const Vec<M>& qd) const {
    Eigen::Vector3d v;
    M::contact_jdot_qd(k, t, q, qd.data(), consts, v.data());
    return v;
  }
};

/// Random states away from each model's coordinate singularities.
template <class M>
struct States {
  std::mt19937_64 rng;
  explicit States(unsigned seed = 42) : rng(seed) {}
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
  Vec<M> q() {
    Vec<M> v;
    for (int i = 0; i < M::nq; ++i) v[i] = uniform(-1.2, 1.2);
    if constexpr (std::is_same_v<M, models::pendulum2>) v[0] = uniform(0.3, 1.5);  // rod length d > 0
    if constexpr (std::is_same_v<M, models::tripod12>) v[1] = uniform(0.3, 1.2);   // foot tilt away from 0 (yaw/twist axes align)
    if constexpr (std::is_same_v<M, models::tripod15>) v[4] = uniform(-1.0, 1.0);  // Euler pitch away from +-pi/2
    return v;
  }
  Vec<M> qd() {
    Vec<M> v;
    for (int i = 0; i < M::nq; ++i) v[i] = uniform(-2.0, 2.0);
    return v;
  }
};

/// max |a - b| / max(1, max |b|)
template <class A, class B>
double rel_err(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  const double scale = std::max(1.0, b.cwiseAbs().maxCoeff());
  return (a - b).cwiseAbs().maxCoeff() / scale;
}

}  // namespace tripodyn::test
