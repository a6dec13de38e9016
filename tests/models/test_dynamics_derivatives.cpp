// The emitted derivatives of the dynamics (∂τ/∂q, ∂τ/∂q̇ from
// M::inverse_dynamics_derivatives, ∂g/∂q from M::gravity_derivative) and
// the runtime's linearised forward dynamics (A, B), against
//  - complex-step differentiation of the emitted functions themselves (the
//    generator's templates of them over the number type, <model>_templated.hpp
//    from tripodyn-gen --templated): f(x + ih e_i) = f(x) + ih f'(x) e_i + O(h²), so
//    Im f / h is the derivative to rounding, with no cancellation;
//  - central finite differences of Orocos KDL's inverse dynamics (an
//    independent implementation);
//  - identities: ∂τ/∂q at q̇ = q̈ = 0 is ∂g/∂q, ∂τ/∂q̇ at q̇ = 0 vanishes,
//    ∂g/∂q is symmetric (a Hessian of the potential).

#include <catch2/catch.hpp>

#include <Eigen/LU>

#include <complex>

#include "leg3_templated.hpp"
#include "pendulum2_templated.hpp"
#include "semisimple_templated.hpp"
#include "tripod12_templated.hpp"
#include "tripod15_templated.hpp"
#include "kdl_peer.hpp"
#include "model_test_support.hpp"
#include "tripodyn/linearization.hpp"

namespace test_dynamics_derivatives {

using namespace tripodyn;
using namespace tripodyn::test;

namespace {

using cplx = std::complex<double>;
constexpr double kStep = 1e-30;  // complex step: no cancellation, so as small as we like

template <class M>
struct Derivatives {
  Mat<M> dtau_dq, dtau_dqd, dg_dq;
  Derivatives(const Vec<M>& q, const Vec<M>& qd, const Vec<M>& qdd,
              const typename M::Constants& k = M::constants(typename M::Params{})) {
    typename M::Trig t;
    M::trig(q.data(), t);
    M::inverse_dynamics_derivatives(t, q.data(), qd.data(), qdd.data(), k, dtau_dq.data(), dtau_dqd.data());
    M::gravity_derivative(t, q.data(), k, dg_dq.data());
  }
};

/// The complex-step Jacobians of the templated emitted functions of model
/// CS (tripodyn::models::templated::<model>) on std::complex<double>.
template <class M, class CS>
struct ComplexStep {
  typename M::Constants p = M::constants(typename M::Params{});
  using CVec = Eigen::Matrix<cplx, M::nq, 1>;
  using CMat = Eigen::Matrix<cplx, M::nq, M::nq>;

  static CVec complex(const Vec<M>& v) { return v.template cast<cplx>(); }

  CVec tau(const CVec& q, const CVec& qd, const CVec& qdd) const {
    typename CS::template TrigOf<cplx> t;
    CS::trig(q.data(), t);
    CVec out;
    CS::inverse_dynamics(t, q.data(), qd.data(), qdd.data(), p, out.data());
    return out;
  }
  CVec g(const CVec& q) const {
    typename CS::template TrigOf<cplx> t;
    CS::trig(q.data(), t);
    CVec out;
    CS::gravity(t, q.data(), p, out.data());
    return out;
  }
  /// q̈ = D⁻¹ (τ − h) with the emitted D and h, solved by Eigen's LU in complex
  /// arithmetic: forward dynamics by another route than the runtime's LTDL.
  CVec qdd(const CVec& q, const CVec& qd, const CVec& tau) const {
    typename CS::template TrigOf<cplx> t;
    CS::trig(q.data(), t);
    CMat D;
    CVec h;
    CS::mass_matrix(t, q.data(), p, D.data());
    CS::nonlinear_effects(t, q.data(), qd.data(), p, h.data());
    return D.partialPivLu().solve(tau - h);
  }

  /// column i = Im f(x + i h e_i) / h
  template <class F>
  static Mat<M> jacobian(const Vec<M>& x, F f) {
    Mat<M> J;
    for (int i = 0; i < M::nq; ++i) {
      CVec xc = complex(x);
      xc[i] += cplx(0.0, kStep);
      J.col(i) = f(xc).imag() / kStep;
    }
    return J;
  }
};

template <class M, class CS>
void check_against_complex_step(unsigned seed) {
  States<M> s(seed);
  const ComplexStep<M, CS> cs;
  for (int trial = 0; trial < 10; ++trial) {
    const Vec<M> q = s.q(), qd = s.qd(), qdd = s.qd();
    const Derivatives<M> d(q, qd, qdd);
    using CVec = typename ComplexStep<M, CS>::CVec;
    const CVec qc = cs.complex(q), qdc = cs.complex(qd), qddc = cs.complex(qdd);
    INFO("trial " << trial);
    CHECK(rel_err(d.dtau_dq, cs.jacobian(q, [&](const CVec& x) { return cs.tau(x, qdc, qddc); })) < 1e-12);
    CHECK(rel_err(d.dtau_dqd, cs.jacobian(qd, [&](const CVec& x) { return cs.tau(qc, x, qddc); })) < 1e-12);
    CHECK(rel_err(d.dg_dq, cs.jacobian(q, [&](const CVec& x) { return cs.g(x); })) < 1e-12);
    // identities
    CHECK(rel_err(d.dg_dq, Mat<M>(d.dg_dq.transpose())) < 1e-12);
    const Derivatives<M> at_rest(q, Vec<M>::Zero(), Vec<M>::Zero());
    CHECK(rel_err(at_rest.dtau_dq, d.dg_dq) < 1e-12);
    const Derivatives<M> no_velocity(q, Vec<M>::Zero(), qdd);
    CHECK(no_velocity.dtau_dqd.cwiseAbs().maxCoeff() < 1e-12);
  }
}

template <class M, class CS>
void check_linearization(unsigned seed) {
  States<M> s(seed);
  const ComplexStep<M, CS> cs;
  LinearizationData<M> data;
  Data<M> fd;  // default parameters, as cs.p
  using CVec = typename ComplexStep<M, CS>::CVec;
  constexpr int n = M::nq;
  for (int trial = 0; trial < 10; ++trial) {
    const Vec<M> q = s.q(), qd = s.qd(), tau = s.qd();
    REQUIRE(linearized_forward_dynamics<M>(fd, q, qd, tau, data).ok());
    const CVec qc = cs.complex(q), qdc = cs.complex(qd), tauc = cs.complex(tau);
    INFO("trial " << trial);
    CHECK(rel_err(fd.qdd, Vec<M>(cs.qdd(qc, qdc, tauc).real())) < 1e-12);
    CHECK(data.A.template topLeftCorner<n, n>().isZero(0.0));
    CHECK(data.A.template topRightCorner<n, n>().isIdentity(0.0));
    CHECK(data.B.template topRows<n>().isZero(0.0));
    const Mat<M> dqdd_dq = cs.jacobian(q, [&](const CVec& x) { return cs.qdd(x, qdc, tauc); });
    const Mat<M> dqdd_dqd = cs.jacobian(qd, [&](const CVec& x) { return cs.qdd(qc, x, tauc); });
    const Mat<M> dqdd_dtau = cs.jacobian(tau, [&](const CVec& x) { return cs.qdd(qc, qdc, x); });
    // D⁻¹ amplifies rounding by its condition number: compare relative to it
    const double tol = 1e-12 * std::max(1.0, data.dqdd_dtau.cwiseAbs().maxCoeff());
    CHECK(rel_err(Mat<M>(data.A.template bottomLeftCorner<n, n>()), dqdd_dq) < tol);
    CHECK(rel_err(Mat<M>(data.A.template bottomRightCorner<n, n>()), dqdd_dqd) < tol);
    CHECK(rel_err(Mat<M>(data.B.template bottomRows<n>()), dqdd_dtau) < tol);
  }
}

/// Central differences of KDL's inverse dynamics (step 1e-6: truncation and
/// rounding both near 1e-10).
template <class M, class Peer>
void check_against_kdl(Peer& peer, unsigned seed) {
  States<M> s(seed);
  constexpr double h = 1e-6;
  for (int trial = 0; trial < 5; ++trial) {
    const Vec<M> q = s.q(), qd = s.qd(), qdd = s.qd();
    const Derivatives<M> d(q, qd, qdd);
    Mat<M> dq, dqd;
    for (int i = 0; i < M::nq; ++i) {
      Vec<M> plus, minus, x1 = q, x2 = q;
      x1[i] += h;
      x2[i] -= h;
      peer.inverse_dynamics(x1.data(), qd.data(), qdd.data(), plus.data());
      peer.inverse_dynamics(x2.data(), qd.data(), qdd.data(), minus.data());
      dq.col(i) = (plus - minus) / (2 * h);
      x1 = qd;
      x2 = qd;
      x1[i] += h;
      x2[i] -= h;
      peer.inverse_dynamics(q.data(), x1.data(), qdd.data(), plus.data());
      peer.inverse_dynamics(q.data(), x2.data(), qdd.data(), minus.data());
      dqd.col(i) = (plus - minus) / (2 * h);
    }
    INFO("trial " << trial);
    CHECK(rel_err(d.dtau_dq, dq) < 1e-7);
    CHECK(rel_err(d.dtau_dqd, dqd) < 1e-7);
  }
}

}  // namespace

TEST_CASE("derivatives of the dynamics equal complex-step derivatives of the emitted code", "[derivatives]") {
  check_against_complex_step<models::leg3, models::templated::leg3>(1);
  check_against_complex_step<models::pendulum2, models::templated::pendulum2>(2);
  check_against_complex_step<models::semisimple, models::templated::semisimple>(3);
  check_against_complex_step<models::tripod15, models::templated::tripod15>(4);
  check_against_complex_step<models::tripod12, models::templated::tripod12>(5);
}

TEST_CASE("linearised forward dynamics equals complex-step derivatives of D^-1 (tau - h)", "[derivatives]") {
  check_linearization<models::leg3, models::templated::leg3>(6);
  check_linearization<models::pendulum2, models::templated::pendulum2>(7);
  check_linearization<models::semisimple, models::templated::semisimple>(8);
  check_linearization<models::tripod15, models::templated::tripod15>(9);
  check_linearization<models::tripod12, models::templated::tripod12>(10);
}

TEST_CASE("derivatives of inverse dynamics equal finite differences of KDL", "[derivatives][kdl]") {
  kdl_peer::Leg3Peer leg3;
  check_against_kdl<models::leg3>(leg3, 11);
  auto tripod15 = kdl_peer::TreePeer::tripod15();
  check_against_kdl<models::tripod15>(tripod15, 12);
  auto tripod12 = kdl_peer::TreePeer::tripod12();
  check_against_kdl<models::tripod12>(tripod12, 13);
}

}  // namespace test_dynamics_derivatives
