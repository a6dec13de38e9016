#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

#include "runtime_test_helpers.hpp"
#include "tripodyn/impact.hpp"

using namespace tripodyn;
using namespace tripodyn::testing;
using T12 = telescopic_tripod12;
using PM = point_mass3;

namespace {

// qd with J_S qd = target (per foot), plus a random part in the null space of J_S.
Vector<T12> velocity_with_foot_velocities(const T12::Params& p, const Vector<T12>& q, ContactSet<T12> S,
                                          const Eigen::VectorXd& target, StateSampler<T12>& s) {
  T12::Trig t;
  T12::trig(q.data(), t);
  StackedJacobian<T12> J;
  stacked_jacobian<T12>(t, q, p, S, J);
  const Eigen::MatrixXd Jd = J;
  const Vector<T12> r = s.qd();
  const Eigen::VectorXd corr = Jd.transpose() * ldlt_solve(Jd * Jd.transpose(), target - Jd * r);
  return r + corr;
}

}  // namespace

TEST_CASE("point mass impact has the closed form", "[impact]") {
  const PM::Params p{9.81, 2.0};
  const Vector<PM> q(0.0, 0.0, 0.0), v(0.4, -0.3, -1.5);
  Data<PM> data(p);
  for (double e : {0.0, 0.5, 1.0}) {
    const auto res = impact_map<PM>(data, q, v, ContactSet<PM>::of({0}), e);
    REQUIRE(res.ok());
    CHECK(data.qd_plus.isApprox(Vector<PM>(0.0, 0.0, 1.5 * e), 1e-14));
    CHECK(Vector3(data.Lambda).isApprox(-p.m * Vector3(0.4, -0.3, (1 + e) * -1.5), 1e-14));

    ImpactOptions opt;
    opt.restitution = e;
    const auto r = resolve_impact<PM>(data, q, v, ContactSet<PM>::of({0}), opt);
    REQUIRE(r.ok());
    CHECK(r.impacting == ContactSet<PM>::of({0}));
    CHECK(r.stance_before.empty());
    CHECK(r.active == ContactSet<PM>::of({0}));
    CHECK(r.consistent_sets == 1);
    CHECK(r.qd_plus.isApprox(Vector<PM>(0.0, 0.0, 1.5 * e), 1e-14));
    CHECK(r.impulse[0].isApprox(-p.m * Vector3(0.4, -0.3, (1 + e) * -1.5), 1e-14));
    CHECK(r.impulse[1].isZero());
    CHECK(r.kinetic_energy_before == Approx(0.5 * p.m * v.squaredNorm()));
    CHECK(r.kinetic_energy_after == Approx(0.5 * p.m * e * e * 1.5 * 1.5).margin(1e-14));
    CHECK(r.velocity_before[0].isApprox(Vector3(v)));
    // e > 0: it bounces and leaves the ground; e = 0: it stays.
    CHECK(r.contacts_after == (e > 0 ? ContactSet<PM>{} : ContactSet<PM>::of({0})));
  }
}

TEST_CASE("restitution outside [0, 1] is rejected", "[impact]") {
  Data<PM> data;
  const Vector<PM> q = Vector<PM>::Zero(), v(0, 0, -1);
  for (double e : {-0.1, 1.5, std::numeric_limits<double>::quiet_NaN()}) {
    CHECK(impact_map<PM>(data, q, v, ContactSet<PM>::of({0}), e).status == Status::invalid_restitution);
    ImpactOptions opt;
    opt.restitution = e;
    CHECK(resolve_impact<PM>(data, q, v, ContactSet<PM>::all(), opt).status ==
          Status::invalid_restitution);
  }
}

TEST_CASE("a separating foot takes no impulse", "[impact]") {
  Data<PM> data;
  const Vector<PM> v(0.2, 0.0, 0.7);
  const auto r = resolve_impact<PM>(data, Vector<PM>::Zero(), v, ContactSet<PM>::of({0}));
  REQUIRE(r.ok());
  CHECK(r.impacting.empty());
  CHECK(r.active.empty());
  CHECK(r.qd_plus == v);
  CHECK(r.kinetic_energy_after == Approx(r.kinetic_energy_before));
}

TEST_CASE("redundant feet: the singular set is skipped and the ambiguity counted", "[impact]") {
  Data<PM> data;
  const Vector<PM> v(0.4, -0.3, -1.5);
  CHECK(impact_map<PM>(data, Vector<PM>::Zero(), v, ContactSet<PM>::all(), 0.0).status ==
        Status::singular_contact_constraints);
  const auto r = resolve_impact<PM>(data, Vector<PM>::Zero(), v, ContactSet<PM>::all());
  REQUIRE(r.ok());
  CHECK(r.singular_sets == 1);
  CHECK(r.consistent_sets == 2);                       // {mass} or {mass_again}
  CHECK(r.active == ContactSet<PM>::of({0}));          // the lowest bitmask
  CHECK(r.qd_plus.isZero(1e-14));
}

TEST_CASE("impact map on the tripod: restitution, momentum, eq. 3.28, dense KKT", "[impact]") {
  StateSampler<T12> s(41);
  const T12::Params p{};
  Data<T12> data(p);
  const ContactSet<T12> sets[] = {ContactSet<T12>::of({2}), ContactSet<T12>::of({0, 1}), ContactSet<T12>::all()};
  for (int trial = 0; trial < 5; ++trial) {
    const Vector<T12> q = s.q(), qdm = s.qd();
    const Matrix<T12> D = mass_matrix_at<T12>(p, q);
    for (const auto S : sets)
      for (double e : {0.0, 0.4, 1.0}) {
        const auto res = impact_map<T12>(data, q, qdm, S, e);
        REQUIRE(res.ok());
        // D (qd+ - qd-) = J_S^T Lambda
        CHECK((D * (data.qd_plus - qdm) - data.J.transpose() * data.Lambda).norm() <= 1e-10);
        for (int k : S) {
          const ContactJacobian<T12> Jk = contact_jacobian_at<T12>(p, q, k);
          const Vector3 vm = Jk * qdm, vp = Jk * data.qd_plus;
          CHECK(std::abs(vp.x()) <= 1e-10);  // no slip
          CHECK(std::abs(vp.y()) <= 1e-10);
          CHECK(vp.z() == Approx(-e * vm.z()).margin(1e-10));  // Newton restitution
        }
        // Reference: [D -J^T; J 0][qd+; Lambda] = [D qd-; -E J qd-] by full-pivot LU.
        Eigen::VectorXd bottom = -(data.J * qdm);
        for (int i = 0; i < S.size(); ++i) {
          bottom(3 * i) = 0.0;
          bottom(3 * i + 1) = 0.0;
          bottom(3 * i + 2) *= e;
        }
        const Eigen::VectorXd z = dense_kkt_solve(D, data.J, D * qdm, bottom, -1.0);
        CHECK((z.head(T12::nq) - data.qd_plus).norm() <= 1e-8 * (1.0 + qdm.norm()));
        CHECK((z.tail(3 * S.size()) - data.Lambda).norm() <= 1e-8 * (1.0 + data.Lambda.norm()));
        if (e == 0.0) CHECK((data.J * data.qd_plus).norm() <= 1e-10);  // eq. 3.28: feet at rest
      }
  }
}

TEST_CASE("kinetic energy does not rise at an impact", "[impact]") {
  StateSampler<T12> s(43);
  const T12::Params p{};
  Data<T12> data(p);
  for (int trial = 0; trial < 20; ++trial) {
    const Vector<T12> q = s.q();
    const Matrix<T12> D = mass_matrix_at<T12>(p, q);
    for (const auto S : {ContactSet<T12>::of({1}), ContactSet<T12>::of({0, 2}), ContactSet<T12>::all()}) {
      // e = 0 (eq. 3.28): for any pre-impact velocity.
      const Vector<T12> qdm = s.qd();
      REQUIRE(impact_map<T12>(data, q, qdm, S, 0.0).ok());
      CHECK(data.qd_plus.dot(D * data.qd_plus) <= qdm.dot(D * qdm) * (1 + 1e-12));
      // e in (0, 1]: feet approaching along the normal (no tangential velocity before).
      Eigen::VectorXd target = Eigen::VectorXd::Zero(3 * S.size());
      for (int i = 0; i < S.size(); ++i) target(3 * i + 2) = -s.uniform(0.1, 1.0);
      const Vector<T12> qdn = velocity_with_foot_velocities(p, q, S, target, s);
      for (double e : {0.3, 0.7, 1.0}) {
        REQUIRE(impact_map<T12>(data, q, qdn, S, e).ok());
        const double K0 = 0.5 * qdn.dot(D * qdn), K1 = 0.5 * data.qd_plus.dot(D * data.qd_plus);
        CHECK(K1 <= K0 * (1 + 1e-12));
        if (e == 1.0) CHECK(K1 == Approx(K0).epsilon(1e-9));  // elastic, normal only: conserved
      }
      // The energy balance K+ - K- = 1/2 ((E v)^T W (E v) - v^T W v), W = (J D^-1 J^T)^-1, any velocity.
      const double e = 0.6;
      REQUIRE(impact_map<T12>(data, q, qdm, S, e).ok());
      const Eigen::MatrixXd W = full_lu_inverse(data.J * full_lu_inverse(D) * data.J.transpose());
      Eigen::VectorXd v = data.J * qdm, Ev = Eigen::VectorXd::Zero(v.size());
      for (int i = 0; i < S.size(); ++i) Ev(3 * i + 2) = e * v(3 * i + 2);
      const double dK = 0.5 * (data.qd_plus.dot(D * data.qd_plus) - qdm.dot(D * qdm));
      CHECK(dK == Approx(0.5 * (Ev.dot(W * Ev) - v.dot(W * v))).epsilon(1e-8));
    }
  }
}

TEST_CASE("resolve_impact on the tripod: the chosen set is consistent and the largest", "[impact]") {
  StateSampler<T12> s(47);
  const T12::Params p{};
  Data<T12> data(p);
  int rows_seen[13] = {};
  for (int trial = 0; trial < 40; ++trial) {
    const Vector<T12> q = s.q();
    // Feet A and B at rest on the ground (two-leg stance), foot C landing.
    Eigen::VectorXd target = Eigen::VectorXd::Zero(9);
    target(8) = -s.uniform(0.2, 2.0);
    target(6) = s.uniform(-0.3, 0.3);
    const Vector<T12> qdm = velocity_with_foot_velocities(p, q, ContactSet<T12>::all(), target, s);
    for (double e : {0.0, 0.5}) {
      ImpactOptions opt;
      opt.restitution = e;
      opt.velocity_tolerance = 1e-7;
      const auto r = resolve_impact<T12>(data, q, qdm, ContactSet<T12>::all(), opt);
      REQUIRE(r.ok());
      CHECK(r.impacting == ContactSet<T12>::of({2}));
      CHECK(r.stance_before == ContactSet<T12>::of({0, 1}));
      if (e == 0.0) CHECK(r.kinetic_energy_after <= r.kinetic_energy_before * (1 + 1e-12));
      // Consistency of the chosen set.
      for (int k : r.active) CHECK(r.impulse[static_cast<std::size_t>(k)].z() >= -1e-9);
      for (int k : ContactSet<T12>::all() - r.active) {
        CHECK(r.velocity_after[static_cast<std::size_t>(k)].z() >= -1e-7);
        CHECK(r.impulse[static_cast<std::size_t>(k)].isZero());
      }
      // Brute force: no larger consistent set exists.
      for (std::uint32_t m = 0; m < 8; ++m) {
        const auto S = ContactSet<T12>::from_mask(m);
        if (S.size() <= r.active.size()) continue;
        REQUIRE(impact_map<T12>(data, q, qdm, S, e).ok());
        bool consistent = true;
        for (int i = 0; i < S.size(); ++i) consistent &= data.Lambda(3 * i + 2) >= -1e-9;
        for (int k : ContactSet<T12>::all() - S)
          consistent &= contact_jacobian_at<T12>(p, q, k).row(2).dot(data.qd_plus) >= -1e-7;
        CHECK(!consistent);
      }
      // The classification is that of the sets.
      const auto expect = classify_table_3_8(0b011, 0b111, r.contacts_after.mask());
      CHECK(r.outcome.row == expect.row);
      if (r.outcome.row == 0) CHECK(r.contacts_after.empty());  // only flight is outside the table here
      ++rows_seen[r.outcome.row];
    }
  }
  std::printf("two-leg stance, foot C lands (40 states x e in {0, 0.5}): Table 3.8 rows 1:%d 2:%d 3:%d 4:%d 5:%d, "
              "not in the table (flight):%d\n",
              rows_seen[1], rows_seen[2], rows_seen[3], rows_seen[4], rows_seen[5], rows_seen[0]);
}

namespace {
/// The point mass with a pinned foot of its model, as tripod12 has foot A:
/// always on the ground, not a contact the model has coordinates for.
struct point_mass3_pinned : point_mass3 {
  static constexpr std::array<const char*, 1> pinned_contacts{"foot_P"};
};
}  // namespace

TEST_CASE("a pinned foot of the model (tripod12 style) enters the classification", "[impact]") {
  using PP = point_mass3_pinned;
  // Without it the landing from flight is not in the table ...
  Data<PM> free_data;
  const Vector<PM> v(0.0, 0.0, -1.0);
  const auto from_flight = resolve_impact<PM>(free_data, Vector<PM>::Zero(), v, ContactSet<PM>::of({0}), ImpactOptions{});
  REQUIRE(from_flight.ok());
  CHECK(std::string(from_flight.outcome.description).find("landing from flight") != std::string::npos);
  // ... with it, the mass lands beside a foot that stays on the ground.
  Data<PP> data;
  ImpactOptions opt;
  auto r = resolve_impact<PP>(data, Vector<PP>::Zero(), v, ContactSet<PP>::of({0}), opt);
  REQUIRE(r.ok());
  CHECK(r.outcome.row == 0);  // one-leg stance, one foot lands and stays: two-leg, not in the table
  CHECK(std::string(r.outcome.description).find("not in Table 3.8") != std::string::npos);
  opt.restitution = 0.6;      // it bounces: one-leg stance (A) again, row 11
  r = resolve_impact<PP>(data, Vector<PP>::Zero(), v, ContactSet<PP>::of({0}), opt);
  REQUIRE(r.ok());
  CHECK(r.contacts_after.empty());
  CHECK(r.outcome.row == 11);
}
