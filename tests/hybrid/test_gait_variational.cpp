// DP of the kick-and-swing step's return map from the variational equations
// (tripodyn/gait/gait_step_jacobian.hpp) against central differences of the
// map itself (gait_step, an independent computation: 30 runs of the hybrid
// simulator), for tripod15, the prototype (tripod15_rt), the
// friction-feasible gait (whose controller is differenced) and a step whose
// lift-off the state triggers (the push ramped into the pull: the lift-off's
// saltation); and the pieces:
// the constrained dynamics' and the impact map's linearisations against
// central differences of constrained_dynamics and impact_map, the
// controller's analytic tangent against differences of the controller.
//
// Tolerance. The map's differences (step h = 1e-4 max(1, |s_i|)) have a
// truncation error h² |P‴| / 6 ≈ 1e-7 and the integrator's error over the
// step (1e-10 tolerances, the adaptive steps changing with s: about 1e-9)
// over 2h: ≈ 5e-6 (with h = 1e-5 that noise is 5e-5 in the platform-rate
// columns, whose entries are 1e-7 and below: the hold forgets the rates).
// The variational equations run at 1e-8 (VariationalOptions). So DP is
// compared column by column to 2e-5 of its largest entry (‖DP‖ ≈ 2-4):
// above that noise, far below a missing term (a saltation, the impact's
// ∂/∂q, the controller's dependence on the state each change DP by 1e-2 or
// more of its norm).
#include <catch2/catch.hpp>

#include <cmath>

#include "tripod15_gait.hpp"
#include "tripod15_rt_gait.hpp"

namespace test_gait_variational {

namespace {

using namespace tripodyn;
using namespace tripodyn::gait;
using T15 = models::tripod15;
using T15rt = models::tripod15_rt;

/// A section state near the gait's orbit: `steps` steps of the gait from rest.
template <class M>
SectionCoordinates near_orbit(const StepParameters& p, const typename M::Params& params, int steps) {
  SectionCoordinates s = rest_section<M>(params);
  for (int k = 0; k < steps; ++k) {
    const GaitStep st = gait_step<M>(s, p, params);
    REQUIRE(st.ok);
    s = st.next;
  }
  return s;
}

/// DP by central differences of gait_step, the step 1e-4 max(1, |s_i|).
template <class M>
Eigen::Matrix<double, 15, 15> differenced_dp(const SectionCoordinates& s, const StepParameters& p,
                                             const typename M::Params& params) {
  Eigen::Matrix<double, 15, 15> J;
  for (int i = 0; i < 15; ++i) {
    const double h = 1e-4 * std::max(1.0, std::abs(s(i)));
    SectionCoordinates sp = s, sm = s;
    sp(i) += h;
    sm(i) -= h;
    const GaitStep a = gait_step<M>(sp, p, params), b = gait_step<M>(sm, p, params);
    REQUIRE(a.ok);
    REQUIRE(b.ok);
    J.col(i) = (a.next - b.next) / (sp(i) - sm(i));
  }
  return J;
}

template <class M>
void check_dp(const SectionCoordinates& s, const StepParameters& p, const typename M::Params& params,
              ControllerTangent expected) {
  const GaitStepJacobian v = gait_step_jacobian<M>(s, p, params);
  INFO(v.reason);
  REQUIRE(v.ok);
  CHECK(v.controller == expected);
  const GaitStep st = gait_step<M>(s, p, params);
  REQUIRE(st.ok);
  CHECK((v.step.next - st.next).norm() == 0.0);  // the same run
  const Eigen::Matrix<double, 15, 15> fd = differenced_dp<M>(s, p, params);
  const double scale = fd.cwiseAbs().maxCoeff();
  INFO("variational\n" << v.jacobian << "\ndifferences\n" << fd);
  for (int i = 0; i < 15; ++i) {
    INFO("column " << i);
    CHECK((v.jacobian.col(i) - fd.col(i)).cwiseAbs().maxCoeff() <= 2e-5 * scale);
  }
  CHECK(scale > 1.0);  // not a trivially small DP
}

/// The time foot C lifts off in the step from s: the hybrid simulator's run of gait_step.
template <class M>
double lift_off_time_of(const SectionCoordinates& s, const StepParameters& p) {
  Data<M> d;
  Vector<M> q, qd;
  REQUIRE(section_lift<M>(s, q, qd, d));
  StepController<M> control(p, typename M::Params{});
  control.settle_from(q);
  HybridOptions<M> opt = step_options<M>(typename M::Params{});
  set_switch_times(opt, p);
  auto every_sample = [](double, const Vector<M>&, const Vector<M>&, Mode<M>) { return true; };
  const auto r = tripodyn::detail::simulate_hybrid_run(d, q, qd, Mode<M>::all(), control, 0.0, step_end_time(p),
                                                       every_sample, opt);
  REQUIRE(r.events.size() >= 1);
  REQUIRE(r.events[0].kind == EventKind::lift_off);
  REQUIRE(r.events[0].foot == 2);
  return r.events[0].t;
}

/// A three-leg stance state with the feet on the ground, the legs moving so that they stay there.
template <class M>
void stance_state(Vector<M>& q, Vector<M>& qd) {
  Data<M> d;
  SectionCoordinates s = rest_section<M>();
  s.head<9>() += Eigen::Matrix<double, 9, 1>::LinSpaced(-0.03, 0.04);
  s.tail<6>() << 0.05, -0.03, 0.02, 0.1, -0.2, 0.15;
  REQUIRE(section_lift<M>(s, q, qd, d));
}

}  // namespace

TEST_CASE("variational: the constrained dynamics' linearisation is its central differences", "[gait][variational]") {
  Vector<T15> q, qd;
  stance_state<T15>(q, qd);
  const Vector<T15> tau = Vector<T15>::LinSpaced(-2.0, 3.0);
  for (const Mode<T15> S : {Mode<T15>::all(), Mode<T15>::of({0, 1})}) {
    Data<T15> d, w;
    REQUIRE(constrained_dynamics(d, q, qd, tau, S).ok());
    ConstrainedLinearization<T15> L;
    linearize_constrained_dynamics(d, w, q, qd, S, L);
    const Matrix<T15> I = Matrix<T15>::Identity(), O = Matrix<T15>::Zero();
    Matrix<T15> dqdd_dq, dqdd_dqd, dqdd_dtau;
    ForceDirections<T15, 15> dlambda_dq, dlambda_dqd, dlambda_dtau;
    constrained_tangent<T15, 15>(d, L, I, O, O, dqdd_dq, dlambda_dq);
    constrained_tangent<T15, 15>(d, L, O, I, O, dqdd_dqd, dlambda_dqd);
    constrained_tangent<T15, 15>(d, L, O, O, I, dqdd_dtau, dlambda_dtau);
    const auto at = [&](const Vector<T15>& a, const Vector<T15>& b, const Vector<T15>& u) {
      Data<T15> e;
      REQUIRE(constrained_dynamics(e, a, b, u, S).ok());
      return std::pair<Vector<T15>, StackedVector<T15>>(e.qdd, e.lambda);
    };
    for (int i = 0; i < 15; ++i) {
      const double h = 1e-6;
      const Vector<T15> e = Vector<T15>::Unit(i);
      const auto [aq, lq] = at(q + h * e, qd, tau);
      const auto [bq, mq] = at(q - h * e, qd, tau);
      CHECK((dqdd_dq.col(i) - (aq - bq) / (2 * h)).norm() <= 1e-6 * (1 + dqdd_dq.col(i).norm()));
      CHECK((dlambda_dq.col(i) - (lq - mq) / (2 * h)).norm() <= 1e-6 * (1 + dlambda_dq.col(i).norm()));
      const auto [av, lv] = at(q, qd + h * e, tau);
      const auto [bv, mv] = at(q, qd - h * e, tau);
      CHECK((dqdd_dqd.col(i) - (av - bv) / (2 * h)).norm() <= 1e-6 * (1 + dqdd_dqd.col(i).norm()));
      CHECK((dlambda_dqd.col(i) - (lv - mv) / (2 * h)).norm() <= 1e-6 * (1 + dlambda_dqd.col(i).norm()));
      const auto [at_, lt] = at(q, qd, tau + e);  // affine in τ: a unit step is exact
      const auto [a0, l0] = at(q, qd, tau);
      CHECK((dqdd_dtau.col(i) - (at_ - a0)).norm() <= 1e-9 * (1 + dqdd_dtau.col(i).norm()));
      CHECK((dlambda_dtau.col(i) - (lt - l0)).norm() <= 1e-9 * (1 + dlambda_dtau.col(i).norm()));
    }
  }
}

TEST_CASE("variational: the impact map's linearisation is its central differences", "[gait][variational]") {
  Vector<T15> q, qd;
  stance_state<T15>(q, qd);
  qd += Vector<T15>::LinSpaced(-0.4, 0.3);  // feet moving into the ground and sideways
  for (const double e : {0.0, 0.5}) {
    Data<T15> d, w;
    const ImpactLinearization<T15> L = linearize_impact_map(d, w, q, qd, Mode<T15>::all(), e);
    REQUIRE(L.ok);
    const auto plus = [&](const Vector<T15>& a, const Vector<T15>& b) {
      Data<T15> f;
      REQUIRE(impact_map(f, a, b, Mode<T15>::all(), e).ok());
      return Vector<T15>(f.qd_plus);
    };
    for (int i = 0; i < 15; ++i) {
      const double h = 1e-6;
      const Vector<T15> u = Vector<T15>::Unit(i);
      const Vector<T15> dq = (plus(q + h * u, qd) - plus(q - h * u, qd)) / (2 * h);
      const Vector<T15> dv = (plus(q, qd + h * u) - plus(q, qd - h * u)) / (2 * h);
      CHECK((L.dqdp_dq.col(i) - dq).norm() <= 1e-6 * (1 + dq.norm()));
      CHECK((L.dqdp_dqdm.col(i) - dv).norm() <= 1e-6 * (1 + dv.norm()));
    }
  }
}

TEST_CASE("variational: DP of tripod15's gait step is the map's central differences", "[gait][variational]") {
  const StepParameters p = gait_parameters();
  check_dp<T15>(near_orbit<T15>(p, {}, 4), p, {}, ControllerTangent::analytic);
}

TEST_CASE("variational: DP of the prototype's gait step is the map's central differences", "[gait][variational]") {
  T15rt::Params proto;
  proto.M = 3.0;
  proto.d1 = 0.04;
  proto.d2 = proto.d3 = 0.2;
  const StepParameters p = gait_parameters();
  check_dp<T15rt>(near_orbit<T15rt>(p, proto, 4), p, proto, ControllerTangent::analytic);
}

// Every step above lifts off at the pull's switch, where λ_n,C jumps through 0 at a fixed time (no
// saltation). With the push ramped into the pull, λ_n,C falls through 0 in the flow: the lift-off's time
// moves with the state, and DP takes the saltation Φ⁺ = Φ⁻ − (f⁺ − f⁻) ∇g Φ⁻ / ġ.
TEST_CASE("variational: DP through a lift-off the state triggers is the map's central differences",
          "[gait][variational]") {
  StepParameters p = gait_parameters();
  p.pull_ramp = 0.04;
  const SectionCoordinates s = near_orbit<T15>(p, {}, 4);
  const double t_switch = p.kick_start + p.push_time, t_lift = lift_off_time_of<T15>(s, p);
  INFO("the pull's switch at " << t_switch << " s, the lift-off at " << t_lift << " s");
  CHECK(t_lift > t_switch + 1e-3);  // in the flow, not at the switch
  CHECK(std::abs(lift_off_time_of<T15>(s, gait_parameters()) - t_switch) < 1e-9);  // unramped: at the switch
  check_dp<T15>(s, p, {}, ControllerTangent::analytic);
}

TEST_CASE("variational: DP of the friction gait's step (the controller differenced) is the map's differences",
          "[gait][variational]") {
  const StepParameters p = friction_gait_parameters();
  check_dp<T15>(near_orbit<T15>(p, {}, 6), p, {}, ControllerTangent::differences);
}

TEST_CASE("variational: the controller's analytic tangent is its central differences", "[gait][variational]") {
  Vector<T15> q, qd;
  stance_state<T15>(q, qd);
  qd(pitch) = 0.02;  // Φ″ φ̇²: the controller's Φ″ (a difference at 1e-4) is noisy at 1e-8, times φ̇²
  const Vector<T15> q0 = q + Vector<T15>::LinSpaced(0.01, -0.02);
  SectionTangent<T15> dq, dqd, mem;
  for (int j = 0; j < 15; ++j)
    for (int i = 0; i < 15; ++i) {
      dq(i, j) = std::sin(1.0 + i + 2.0 * j);
      dqd(i, j) = std::cos(2.0 + 3.0 * i + j);
      mem(i, j) = std::sin(3.0 + 2.0 * i * j);
    }
  const double h = 1e-5;
  StepController<T15> control(gait_parameters());
  control.settle_from(q0);
  for (const double t : {0.1, 0.35}) {  // the hold (gains and reference blending), the kick
    INFO("t = " << t);
    const SectionTangent<T15> T = stance_tangent(control, t, q, dq, dqd, mem);
    for (int j = 0; j < 15; ++j) {
      StepController<T15> c(gait_parameters());
      c.settle_from(q0 + h * mem.col(j));
      const Vector<T15> a = c(t, q + h * dq.col(j), qd + h * dqd.col(j), Mode<T15>::all());
      c.settle_from(q0 - h * mem.col(j));
      const Vector<T15> b = c(t, q - h * dq.col(j), qd - h * dqd.col(j), Mode<T15>::all());
      CHECK((T.col(j) - (a - b) / (2 * h)).norm() <= 1e-5 * (1 + T.col(j).norm()));
    }
  }
  const Mode<T15> swing = Mode<T15>::of({0, 1});
  control(0.35, q, qd, Mode<T15>::all());  // the three-leg stance's reference, held in the swing
  const Vector<T15> held = control.swing_hold_reference();
  Data<T15> d, w;
  REQUIRE(constrained_dynamics(d, q, qd, control(0.4, q, qd, swing), swing).ok());
  ConstrainedLinearization<T15> L;
  linearize_constrained_dynamics(d, w, q, qd, swing, L);
  const SectionTangent<T15> T = swing_tangent(control, d, q, qd, L, dq, dqd, mem);
  for (int j = 0; j < 15; ++j) {
    StepController<T15> c(gait_parameters());
    c.set_swing_hold_reference(held + h * mem.col(j));
    const Vector<T15> a = c(0.4, q + h * dq.col(j), qd + h * dqd.col(j), swing);
    c.set_swing_hold_reference(held - h * mem.col(j));
    const Vector<T15> b = c(0.4, q - h * dq.col(j), qd - h * dqd.col(j), swing);
    INFO("column " << j << "\n" << T.col(j).transpose() << "\n" << ((a - b) / (2 * h)).transpose());
    CHECK((T.col(j) - (a - b) / (2 * h)).norm() <= 1e-4 * (1 + T.col(j).norm()));
  }
}

}  // namespace test_gait_variational
