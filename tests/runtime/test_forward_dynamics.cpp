#include <catch2/catch.hpp>

#include <cmath>

#include "runtime_test_helpers.hpp"
#include "tripodyn/energy.hpp"
#include "tripodyn/forward_dynamics.hpp"

using namespace tripodyn;
using namespace tripodyn::testing;
using P2 = closed_form_pendulum2;
using T12 = telescopic_tripod12;

TEST_CASE("pendulum2 forward dynamics is thesis eq. 3.17-3.18 solved for the accelerations", "[forward]") {
  const P2::Params p{9.81, 1.3};
  const double d = 0.9, phi = 0.25, dd = 0.3, w = -0.8, f = 2.0;
  Data<P2> data(p);
  const auto info = forward_dynamics<P2>(data, Vector<P2>(d, phi), Vector<P2>(dd, w), Vector<P2>(f, 0.0));
  REQUIRE(info.ok());
  // m ddd - m d w^2 + m g cos(phi) = f;  m d^2 wd + 2 m d dd w - m g d sin(phi) = 0
  CHECK(data.qdd(0) == Approx(d * w * w - p.g * std::cos(phi) + f / p.m));
  CHECK(data.qdd(1) == Approx((p.g * std::sin(phi) - 2.0 * dd * w) / d));
}

TEST_CASE("forward dynamics inverts inverse dynamics on the tripod (tree LTDL)", "[forward]") {
  StateSampler<T12> s(21);
  const T12::Params p{};
  Data<T12> data(p);
  for (int trial = 0; trial < 10; ++trial) {
    const Vector<T12> q = s.q(), qd = s.qd(), qdd = s.qd();
    T12::Trig t;
    T12::trig(q.data(), t);
    Vector<T12> tau;
    T12::inverse_dynamics(t, q.data(), qd.data(), qdd.data(), p, tau.data());
    REQUIRE(forward_dynamics<T12>(data, q, qd, tau).ok());
    CHECK((data.qdd - qdd).norm() <= 1e-9 * (1.0 + qdd.norm()));
  }
}

TEST_CASE("forward dynamics reports a singular mass matrix instead of garbage", "[forward]") {
  Data<P2> data;
  const auto info = forward_dynamics<P2>(data, Vector<P2>(0.0, 0.1), Vector<P2>(-1.0, 0.0), Vector<P2>::Zero());
  CHECK(info.status == Status::singular_mass_matrix);
  CHECK(info.index == 1);  // phi1: D_11 = m d^2 = 0
  CHECK(data.qdd.array().isNaN().all());
  CHECK(std::string(to_string(info.status)) == "singular mass matrix");

  // tripod12-like degeneracy of the telescopic tripod: leg B vertical (a_B = 0), its yaw moves no mass.
  StateSampler<T12> s(2);
  Vector<T12> q = s.q();
  q(7) = 0.0;
  Data<T12> d12;
  const auto info12 = forward_dynamics<T12>(d12, q, s.qd(), Vector<T12>::Zero());
  CHECK(info12.status == Status::singular_mass_matrix);
  CHECK(info12.index == 6);  // psi_B
}

TEST_CASE("mechanical energy is K + P", "[forward]") {
  Data<P2> data;
  CHECK(mechanical_energy<P2>(data, Vector<P2>(2.0, 0.0), Vector<P2>(1.0, 0.5)) ==
        Approx(0.5 * (1.0 + 4.0 * 0.25) + 9.81 * 2.0));
}
