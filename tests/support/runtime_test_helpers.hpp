#pragma once
// Helpers for the runtime tests: random states, finite differences, and a
// dense KKT reference solve.

#include <cmath>
#include <random>

#include <Eigen/Dense>

#include "closed_form_pendulum2.hpp"
#include "dense_linear_algebra.hpp"
#include "point_mass3.hpp"
#include "telescopic_tripod12.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn::testing {

/// A reproducible random state of M away from its singular configurations.
template <class M>
struct StateSampler;

/// What every sampler shares: the generator, uniform numbers, and rates
/// uniform in [-1, 1]. A sampler adds q() (where M's singularities are).
template <class M>
struct UniformSampler {
  std::mt19937 rng;
  explicit UniformSampler(unsigned seed) : rng(seed) {}
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
  Vector<M> qd() {
    Vector<M> v;
    for (int i = 0; i < M::nq; ++i) v(i) = uniform(-1.0, 1.0);
    return v;
  }
};

template <>
struct StateSampler<telescopic_tripod12> : UniformSampler<telescopic_tripod12> {
  using M = telescopic_tripod12;
  explicit StateSampler(unsigned seed = 1) : UniformSampler(seed) {}
  Vector<M> q() {
    Vector<M> x;
    x(0) = uniform(-0.2, 0.2);
    x(1) = uniform(-0.2, 0.2);
    x(2) = uniform(0.3, 0.6);
    for (int k = 0; k < 3; ++k) {
      x(3 + 3 * k) = uniform(-0.6, 0.6);  // yaw
      x(4 + 3 * k) = uniform(0.3, 0.9);   // swing, away from the vertical
      x(5 + 3 * k) = uniform(0.3, 0.7);   // length
    }
    return x;
  }
};

template <>
struct StateSampler<closed_form_pendulum2> : UniformSampler<closed_form_pendulum2> {
  using M = closed_form_pendulum2;
  explicit StateSampler(unsigned seed = 1) : UniformSampler(seed) {}
  Vector<M> q() {  // the rod length d away from 0, where D is singular
    Vector<M> x;
    x(0) = uniform(0.5, 1.5);
    x(1) = uniform(-1.0, 1.0);
    return x;
  }
};

template <>
struct StateSampler<point_mass3> : UniformSampler<point_mass3> {
  using M = point_mass3;
  explicit StateSampler(unsigned seed = 1) : UniformSampler(seed) {}
  Vector<M> q() { return qd(); }  // no singularity: any q in [-1, 1]^3
};

template <class M>
Matrix<M> mass_matrix_at(const typename M::Params& p, const Vector<M>& q) {
  typename M::Trig t;
  M::trig(q.data(), t);
  Matrix<M> D;
  M::mass_matrix(t, q.data(), p, D.data());
  return D;
}

template <class M>
Vector<M> nonlinear_effects_at(const typename M::Params& p, const Vector<M>& q, const Vector<M>& qd) {
  typename M::Trig t;
  M::trig(q.data(), t);
  Vector<M> h;
  M::nonlinear_effects(t, q.data(), qd.data(), p, h.data());
  return h;
}

template <class M>
ContactJacobian<M> contact_jacobian_at(const typename M::Params& p, const Vector<M>& q, int k) {
  typename M::Trig t;
  M::trig(q.data(), t);
  ContactJacobian<M> J;
  M::contact_jacobian(k, t, q.data(), p, J.data());
  return J;
}

template <class M>
Vector3 contact_position_at(const typename M::Params& p, const Vector<M>& q, int k) {
  typename M::Trig t;
  M::trig(q.data(), t);
  Vector3 x;
  M::contact_position(k, t, q.data(), p, x.data());
  return x;
}

template <class M>
Vector3 contact_jdot_qd_at(const typename M::Params& p, const Vector<M>& q, const Vector<M>& qd, int k) {
  typename M::Trig t;
  M::trig(q.data(), t);
  Vector3 x;
  M::contact_jdot_qd(k, t, q.data(), qd.data(), p, x.data());
  return x;
}

/// Reference: the full KKT system [D Jt; J 0] solved densely by full-pivot LU.
inline Eigen::VectorXd dense_kkt_solve(const Eigen::MatrixXd& D, const Eigen::MatrixXd& J, const Eigen::VectorXd& top,
                                       const Eigen::VectorXd& bottom, double sign_jt = 1.0) {
  const Eigen::Index n = D.rows(), m = J.rows();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
  K.topLeftCorner(n, n) = D;
  K.topRightCorner(n, m) = sign_jt * J.transpose();
  K.bottomLeftCorner(m, n) = J;
  Eigen::VectorXd rhs(n + m);
  rhs << top, bottom;
  return full_lu_solve(K, rhs);
}

}  // namespace tripodyn::testing
