// Data<M>: the q-terms (trig, D, its factorisation, contact Jacobians) are
// computed once per configuration and reused by the algorithms that follow
// at the same q; the results are identical to those of a fresh Data.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

#include "runtime_test_helpers.hpp"
#include "tripodyn/constrained_dynamics.hpp"
#include "tripodyn/data.hpp"
#include "tripodyn/forward_dynamics.hpp"
#include "tripodyn/impact.hpp"
#include "tripodyn/simulate.hpp"
#include "same_bits.hpp"

using namespace tripodyn;
using namespace tripodyn::testing;
using T12 = telescopic_tripod12;
using P2 = closed_form_pendulum2;

namespace {

using tripodyn::test::same_bits;

struct Outputs {
  Vector<T12> fd_qdd, cd_qdd, im_qd_plus, ri_qd_plus;
  StackedVector<T12> cd_lambda, im_Lambda;
};

/// Forward dynamics, constrained dynamics, impact map and resolve_impact at
/// one (q, q̇), either chained on one Data or each on a fresh one.
Outputs run_all(const T12::Params& p, const Vector<T12>& q, const Vector<T12>& qd, const Vector<T12>& tau,
                Data<T12>* shared) {
  Outputs o;
  const auto S = ContactSet<T12>::of({0, 2});
  ImpactOptions opt;
  opt.restitution = 0.2;
  Data<T12> d1(p), d2(p), d3(p), d4(p);
  Data<T12>& a = shared ? *shared : d1;
  Data<T12>& b = shared ? *shared : d2;
  Data<T12>& c = shared ? *shared : d3;
  Data<T12>& d = shared ? *shared : d4;
  REQUIRE(forward_dynamics<T12>(a, q, qd, tau).ok());
  o.fd_qdd = a.qdd;
  REQUIRE(constrained_dynamics<T12>(b, q, qd, tau, S).ok());
  o.cd_qdd = b.qdd;
  o.cd_lambda = b.lambda;
  REQUIRE(impact_map<T12>(c, q, qd, ContactSet<T12>::all(), 0.3).ok());
  o.im_qd_plus = c.qd_plus;
  o.im_Lambda = c.Lambda;
  const auto r = resolve_impact<T12>(d, q, qd, ContactSet<T12>::all(), opt);
  REQUIRE(r.ok());
  o.ri_qd_plus = r.qd_plus;
  return o;
}

void check_same(const Outputs& x, const Outputs& y) {
  CHECK(same_bits(x.fd_qdd, y.fd_qdd));
  CHECK(same_bits(x.cd_qdd, y.cd_qdd));
  CHECK(same_bits(x.cd_lambda, y.cd_lambda));
  CHECK(same_bits(x.im_qd_plus, y.im_qd_plus));
  CHECK(same_bits(x.im_Lambda, y.im_Lambda));
  CHECK(same_bits(x.ri_qd_plus, y.ri_qd_plus));
}

}  // namespace

TEST_CASE("algorithms chained at one q factorise D once, with identical results", "[data]") {
  StateSampler<T12> s(11);
  const T12::Params p{};
  for (int trial = 0; trial < 5; ++trial) {
    const Vector<T12> q = s.q(), qd = s.qd(), tau = s.qd();
    Data<T12> data(p);
    const Outputs chained = run_all(p, q, qd, tau, &data);
    // Four algorithms, one configuration: each q-term computed once.
    CHECK(data.evaluations.trig == 1);
    CHECK(data.evaluations.mass_matrix == 1);
    CHECK(data.evaluations.factorizations == 1);
    CHECK(data.evaluations.contact_jacobians == 1);
    CHECK(same_bits(data.configuration(), q));
    check_same(chained, run_all(p, q, qd, tau, nullptr));
  }
}

TEST_CASE("a different q, tolerance or parameter set recomputes the q-terms", "[data]") {
  StateSampler<T12> s(12);
  T12::Params p{};
  const Vector<T12> q = s.q(), qd = s.qd(), tau = s.qd();
  Data<T12> data(p);
  REQUIRE(forward_dynamics<T12>(data, q, qd, tau).ok());
  REQUIRE(data.evaluations.factorizations == 1);

  SECTION("q changed in its last bit") {
    Vector<T12> q2 = q;
    q2(4) = std::nextafter(q2(4), 2.0);
    REQUIRE(forward_dynamics<T12>(data, q2, qd, tau).ok());
    CHECK(data.evaluations.trig == 2);
    CHECK(data.evaluations.factorizations == 2);
    Data<T12> fresh(p);
    REQUIRE(forward_dynamics<T12>(fresh, q2, qd, tau).ok());
    CHECK(same_bits(data.qdd, fresh.qdd));
    CHECK(same_bits(data.D, fresh.D));
  }
  SECTION("another pivot tolerance refactorises, D is kept") {
    REQUIRE(forward_dynamics<T12>(data, q, qd, tau, PivotOptions{1e-6}).ok());
    CHECK(data.evaluations.mass_matrix == 1);
    CHECK(data.evaluations.factorizations == 2);
  }
  SECTION("set_params recomputes the constants and drops the q-terms") {
    p.M = 2.5;
    p.mf = 0.05;
    data.set_params(p);
    CHECK(data.constants().M == 2.5);
    CHECK_FALSE(data.has_configuration());
    REQUIRE(forward_dynamics<T12>(data, q, qd, tau).ok());
    CHECK(data.evaluations.factorizations == 2);
    Data<T12> fresh(p);
    REQUIRE(forward_dynamics<T12>(fresh, q, qd, tau).ok());
    CHECK(same_bits(data.qdd, fresh.qdd));
    CHECK((data.qdd - ldlt_solve(mass_matrix_at<T12>(p, q), tau - nonlinear_effects_at<T12>(p, q, qd))).norm() <=
          1e-10 * (1.0 + data.qdd.norm()));
  }
  SECTION("invalidate drops them") {
    data.invalidate();
    REQUIRE(forward_dynamics<T12>(data, q, qd, tau).ok());
    CHECK(data.evaluations.factorizations == 2);
  }
  SECTION("a NaN configuration is never taken as cached") {
    Vector<T12> qn = q;
    qn(0) = std::numeric_limits<double>::quiet_NaN();
    compute_trig(data, qn);
    compute_trig(data, qn);
    CHECK(data.evaluations.trig == 3);
  }
}

TEST_CASE("simulate: the check at an accepted state reuses the step's factorisation", "[data]") {
  // Without zooming, the run asks for a factorisation at every evaluation
  // of the right-hand side and at every checked state. Euler and RK4 check
  // x_{n+1}, then evaluate their first stage there: with one Data that
  // stage reuses the check's factorisation, so every state is factorised
  // once. dopri5 evaluates its last stage at the step's end state (FSAL),
  // which the check at the step end then reuses.
  for (Integrator i : {Integrator::euler, Integrator::rk4, Integrator::dopri5}) {
    Data<P2> data;
    SimulationOptions o;
    o.integrator = i;
    o.dt = i == Integrator::dopri5 ? 0.25 : 1e-2;  // dopri5: several steps per output
    o.resolve_pivot_dips = false;
    const auto r = simulate<P2>(data, Vector<P2>(1.0, 0.5), Vector<P2>(0.0, 2.0), Vector<P2>::Zero(), 0.0, 1.0,
                                NoObserver{}, o);
    REQUIRE(r.ok());
    const std::size_t f = data.evaluations.factorizations;
    std::printf("simulate %s: %zu steps, %zu evaluations, %zu outputs: %zu factorisations\n", to_string(i), r.steps,
                r.rhs_evaluations, r.observations, f);
    if (i == Integrator::dopri5) {
      // Asked for: evaluations + outputs + one step-end check per step (all
      // but the step clipped to t1 and the like are reused).
      CHECK(r.steps > 10 * r.observations);
      CHECK(f < r.rhs_evaluations + r.observations + r.steps / 10);
    } else {
      // Asked for: evaluations + steps + 1 (checks); done: one per state and per later stage.
      CHECK(f == r.rhs_evaluations + 1);
    }
  }
}

TEST_CASE("force(k) still reads the last constrained dynamics after an impact map on the same Data", "[data]") {
  StateSampler<T12> s(12);
  const T12::Params p{};
  const Vector<T12> q = s.q(), qd = s.qd(), tau = s.qd();
  const auto S = ContactSet<T12>::of({0, 2});
  Data<T12> data(p);
  REQUIRE(constrained_dynamics<T12>(data, q, qd, tau, S).ok());
  const Vector3 f0 = data.force(0), f1 = data.force(1), f2 = data.force(2);
  CHECK(f0.norm() > 0.0);
  CHECK(f1.norm() == 0.0);  // foot 1 is not in S
  REQUIRE(impact_map<T12>(data, q, qd, ContactSet<T12>::all(), 0.3).ok());
  CHECK(same_bits(data.force(0), f0));
  CHECK(same_bits(data.force(1), f1));
  CHECK(same_bits(data.force(2), f2));
}
