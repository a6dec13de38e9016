// The friction-feasible kick-and-swing gait of tripod15 (friction_gait_parameters, docs/gait.md):
// what its controller adds does what it says (the internal forces change the feet's forces and
// nothing else; the static torques hold any stance at rest), the gait is a fixed point of the
// return map with its multipliers inside the unit circle, and the hybrid simulator's slip guard
// lets it walk at μ = 0.7 and stops it at μ = 0.6 (its friction ratio, 0.63, in between).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "tripod15_gait.hpp"
#include "tripodyn/tripodyn.hpp"

namespace test_hybrid_friction_gait {

using namespace tripodyn::gait;

namespace {

using M = tripodyn::models::tripod15;
using Vec = tripodyn::Vector<M>;
using Mode = tripodyn::Mode<M>;

/// The fixed point Newton finds from four steps started at rest (example_kick_and_swing_gait --friction),
/// as a start: the test checks P(s) = s itself.
SectionCoordinates friction_gait_section() {
  SectionCoordinates s;
  s << 0.0010727685, 0.5233556883, 1.0525331773, -0.0000033840, 0.5073461581, 1.0744216142, -0.0010707538,
      0.5233643313, 1.0525274170, -0.0913298697, -0.1582520153, -0.0911597149, -0.0008859794, -0.1589360635,
      0.2755132968;
  return s;
}

/// A state of three-leg stance off every symmetry, moving: the section state above with other rates.
void stance_state(Vec& q, Vec& qd, tripodyn::Data<M>& d) {
  SectionCoordinates s = friction_gait_section();
  s.tail<6>() << 0.05, -0.03, 0.02, 0.1, -0.2, 0.15;
  REQUIRE(section_lift<M>(s, q, qd, d));
}

}  // namespace

TEST_CASE("friction gait: the internal forces change the feet's forces, not the motion", "[hybrid][gait]") {
  tripodyn::Data<M> d;
  Vec q, qd;
  stance_state(q, qd, d);
  StepParameters plain = friction_gait_parameters(), spread = plain;
  plain.distribute_forces = false;
  for (const Mode mode : {Mode::all(), Mode::of({0, 1})}) {
    StepController<M> a(plain), b(spread);
    // the three-leg stance records its reference for the swing: the same state for both
    a(0.0, q, qd, Mode::all());
    b(0.0, q, qd, Mode::all());
    const double t = mode == Mode::all() ? 0.1 : 0.35;
    const Vec ta = a(t, q, qd, mode), tb = b(t, q, qd, mode);
    tripodyn::Data<M> da, db;
    REQUIRE(tripodyn::constrained_dynamics(da, q, qd, ta, mode).ok());
    REQUIRE(tripodyn::constrained_dynamics(db, q, qd, tb, mode).ok());
    CHECK((da.qdd - db.qdd).norm() <= 1e-9 * (1.0 + da.qdd.norm()));  // the motion is the same
    CHECK(tb.head<6>().norm() == 0.0);                                 // nothing acts on the platform
    // what the distribution minimises: Σ_k (|λ_t,k| / max(λ_n,k, min_normal_weight))²
    double ratio_a = 0.0, ratio_b = 0.0;
    Eigen::Vector3d sum_a = Eigen::Vector3d::Zero(), sum_b = Eigen::Vector3d::Zero();
    for (int k : mode) {
      const Eigen::Vector3d fa = da.force(k), fb = db.force(k);
      CHECK(fb.z() == Approx(fa.z()).margin(1e-9));  // the pairs of forces along the feet's lines are horizontal
      ratio_a += fa.head<2>().squaredNorm() / std::pow(std::max(fa.z(), spread.min_normal_weight), 2);
      ratio_b += fb.head<2>().squaredNorm() / std::pow(std::max(fb.z(), spread.min_normal_weight), 2);
      sum_a += fa;
      sum_b += fb;
    }
    CHECK((sum_a - sum_b).norm() <= 1e-9 * sum_a.norm());  // no net force
    CHECK(ratio_b <= ratio_a + 1e-12);
  }
}

TEST_CASE("friction gait: the static torques hold a three-leg stance at rest", "[hybrid][gait]") {
  tripodyn::Data<M> d;
  Vec q, qd;
  stance_state(q, qd, d);
  StepParameters p;  // PD, kick and force distribution off: τ is the static torques alone
  p.kp = p.kd = p.kp_land = p.kd_land = 0.0;
  p.push = p.pull = 0.0;
  p.kick_start = 0.3;
  p.gravity_feedforward = true;
  StepController<M> control(p);
  const Vec zero = Vec::Zero();
  const Vec tau = control(0.1, q, zero, Mode::all());
  REQUIRE(tripodyn::constrained_dynamics(d, q, zero, tau, Mode::all()).ok());
  CHECK(d.qdd.norm() < 1e-9);
  for (int k = 0; k < 3; ++k) CHECK(d.force(k).head<2>().norm() < 1e-9);  // on normal forces alone
}

TEST_CASE("friction gait: a fixed point with its multipliers inside the unit circle", "[hybrid][gait]") {
  const StepParameters p = friction_gait_parameters();
  const SectionCoordinates s = friction_gait_section();
  const GaitStep st = gait_step<M>(s, p, {}, true);
  REQUIRE(st.ok);
  CHECK((st.next - s).norm() <= 1e-8);
  CHECK(st.max_friction_ratio < 0.65);
  CHECK(st.min_normal_force > 5.0);
  CHECK(st.max_abs_torque < 10.0);
  const auto J = tripodyn::central_difference_jacobian(gait_map<M>(p), Eigen::VectorXd(s), 1e-5);
  REQUIRE(J);
  const Eigen::VectorXcd mu = tripodyn::floquet_multipliers(*J);
  for (int i = 0; i < mu.size(); ++i) CHECK(std::abs(mu(i)) < 1.0);
}

TEST_CASE("friction gait: walks with the slip guard at mu = 0.7, slips at mu = 0.6", "[hybrid][gait]") {
  const StepParameters p = friction_gait_parameters();
  SectionCoordinates s = friction_gait_section();
  for (int k = 0; k < 6; ++k) {
    const GaitStep st = gait_step<M>(s, p, {}, false, 0.7);
    INFO("step " << k << ": " << st.reason);
    REQUIRE(st.ok);
    s = st.next;
  }
  const GaitStep slipping = gait_step<M>(friction_gait_section(), p, {}, false, 0.6);
  CHECK_FALSE(slipping.ok);
  CHECK(std::string(slipping.reason).find("slips") != std::string::npos);
  // the step without what the friction gait adds slips at mu = 0.7
  const GaitStep old = gait_step<M>(rest_section<M>(), gait_parameters(), {}, false, 0.7);
  CHECK_FALSE(old.ok);
}

namespace {

/// The centre of the circle through the feet of the section state s (canonical frame), and the feet.
Eigen::Vector2d feet_circumcentre(const SectionCoordinates& s) {
  tripodyn::Data<M> d;
  Vec q, qd;
  REQUIRE(section_lift<M>(s, q, qd, d));
  Eigen::Vector2d p[3];
  for (int k = 0; k < 3; ++k) p[k] = tripodyn::contact_position(d, q, k).head<2>();
  // |O − p0|² = |O − p1|² = |O − p2|²: two linear equations
  Eigen::Matrix2d A;
  A << (p[1] - p[0]).transpose(), (p[2] - p[0]).transpose();
  const Eigen::Vector2d b(0.5 * (p[1].squaredNorm() - p[0].squaredNorm()), 0.5 * (p[2].squaredNorm() - p[0].squaredNorm()));
  return A.partialPivLu().solve(b);
}

}  // namespace

TEST_CASE("turning gait: a prescribed turn per step, the side offset solved beside s; it turns about the feet's circumcentre",
          "[hybrid][gait]") {
  // z* = (s*, step_side) that newton_root finds for (P(s) − s, turn − 3e-4 rad) = 0 from the friction gait's s*
  // and a 5 mm offset (docs/gait.md); the test checks the equations themselves
  Eigen::Matrix<double, 16, 1> z;
  z << 0.0014075992, 0.5235953181, 1.0526941169, 0.0019015210, 0.5073491529, 1.0744128991, -0.0009262689,
      0.5231233075, 1.0519972910, -0.1022573344, -0.1519447375, -0.0911578377, 0.0186209856, -0.0826160039,
      0.3195299722, 0.0051836504;
  StepParameters p = friction_gait_parameters();
  p.step_side = z(15);
  p.side_end = 1.0;
  const SectionCoordinates s = z.head<15>();
  const GaitStep st = gait_step<M>(s, p, {}, true, 0.7);  // with the slip guard on
  REQUIRE(st.ok);
  CHECK((st.next - s).norm() <= 1e-8);
  const double turn = st.yaw_turn - relabelling_turn<M>();
  CHECK(turn == Approx(3e-4).margin(1e-9));
  CHECK(st.max_friction_ratio < 0.7);
  // a period-1 orbit of the relabelled map is a rotation g about the feet's circumcentre O (docs/gait.md): the
  // world frame of the next section is the start's moved by (translation, yaw_turn), and g fixes O
  const Eigen::Vector2d O = feet_circumcentre(s);
  const Eigen::Vector2d gO = st.translation + Eigen::Rotation2Dd(st.yaw_turn) * O;
  CHECK((gO - O).norm() < 1e-6);
  CHECK(st.translation.norm() > 1e-3);  // the platform moves each step: it goes round O
  CHECK((st.translation - O).norm() == Approx(O.norm()).epsilon(1e-6));
}

}  // namespace test_hybrid_friction_gait
