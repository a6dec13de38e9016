#pragma once
/// @file gait/walk.hpp
/// A walk: kick-and-swing steps one after the other in the hybrid simulator
/// (docs/gait.md), in the robot's own coordinates and world frame.
///
/// Step k is the gait's step (gait/gait_return_map.hpp) seen through the
/// relabelling applied k times (gait/leg_relabelling.hpp): the step is
/// simulated in the chart its controller sees, the state relabelled and in
/// the step's canonical frame (the frame of the step's start, platform over
/// the origin with yaw 0), so it kicks with the leg it calls C, which is
/// the robot's C, A, B, C, .. in turn. There the controller is the gait's
/// own and gives the flow the dynamics it solved (hybrid/flow.hpp), as in
/// the return map. Every sample and event is brought back to the robot's
/// coordinates and world frame: the world frame is never reset, and the
/// platform's path is its real motion. A step runs from its start
/// (three-leg stance, the controller's clock at 0) to the touchdown of its
/// kick foot; the state just after that impact, in the robot's
/// coordinates, starts the next step.
///
/// At every output time (each step's start and every dt after it) the
/// sample holds t, the mode, q, q̇, the controller's τ there and the
/// constrained dynamics' q̈ and λ there (so D q̈ + C q̇ + g = τ + J_Sᵀ λ and
/// J_S q̈ + J̇_S q̇ = 0 hold for it); every event of the simulator is passed
/// on with the step it belongs to.

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "tripodyn/constrained_dynamics.hpp"
#include "tripodyn/data.hpp"
#include "tripodyn/gait/gait_return_map.hpp"
#include "tripodyn/gait/step_feedback.hpp"
#include "tripodyn/hybrid/simulate_hybrid.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn::gait {

template <analysis::TripodModel M>
struct WalkOptions {
  double dt = 5e-3;  ///< output interval within a step, s
  double friction = std::numeric_limits<double>::infinity();  ///< μ (infinity: no slip check)
  double min_height = -1.0;  ///< the platform below this is a fall, m (< 0: the gait's, half the stance height)
  StepParameters params = gait_parameters();  ///< every step's, or the feedback's nominal ones
  /// A gait of a cycle of steps (gait/travelling_gait.hpp): step k's parameters are step_cycle[k % size]
  /// (empty: params for every step).
  std::vector<StepParameters> step_cycle{};
  typename M::Params model{};  ///< the model's runtime parameters
  /// A step-to-step correction of the step's parameters from its section state (nullptr: open loop).
  const StepFeedback* feedback = nullptr;
};

/// One output sample, in the robot's coordinates.
template <analysis::TripodModel M>
struct WalkSample {
  int step = 0;
  double t = 0.0;
  Mode<M> mode{};
  Vector<M> q = Vector<M>::Zero(), qd = Vector<M>::Zero(), qdd = Vector<M>::Zero(), tau = Vector<M>::Zero();
  std::array<Vector3, M::n_contacts> force{};  ///< λ per contact, world axes (zero for a free foot), N
};

/// The start of one step: where it starts and what it is given.
template <analysis::TripodModel M>
struct WalkStepStart {
  int step = 0;
  double t = 0.0;
  int kick_foot = 2;                 ///< the robot's foot that kicks in this step
  SectionCoordinates section{};      ///< the state as the return map sees it (relabelled, canonical frame)
  StepParameters params{};           ///< the step's parameters (the feedback's, if any)
};

/// How a walk ended.
template <analysis::TripodModel M>
struct WalkResult : Outcome {
  std::string reason = "walked every step";
  int steps_walked = 0;  ///< steps that ended with the kick foot's touchdown on three feet
  double t = 0.0;        ///< time of (q, qd): after the last step, or where the run stopped
  Vector<M> q = Vector<M>::Zero(), qd = Vector<M>::Zero();
  bool not_a_step = false;  ///< a step was not lift-off then touchdown of its kick foot (status ok then)
  bool walked() const noexcept { return ok() && !not_a_step; }
};

namespace detail {

/// Relabelling k times: the robot's foot that relabelled foot j is.
inline constexpr int robot_foot(int j, int turns) { return (j + turns) % 3; }

/// A fixed rigid motion of the world about z: (x, y) ↦ Rz(−ψ0)((x, y) − o), ψ ↦ ψ − ψ0.
template <analysis::TripodModel M>
void move_world(Vector<M>& q, Vector<M>& qd, const Eigen::Vector2d& origin, double yaw) {
  const Eigen::Rotation2Dd turn(-yaw);
  q.template head<2>() = turn * (Eigen::Vector2d(q.template head<2>()) - origin);
  q(3) -= yaw;  // Z-Y-X: a turn of the world about z changes the yaw alone
  qd.template head<2>() = turn * Eigen::Vector2d(qd.template head<2>());
}

/// The inverse of move_world.
template <analysis::TripodModel M>
void unmove_world(Vector<M>& q, Vector<M>& qd, const Eigen::Vector2d& origin, double yaw) {
  const Eigen::Rotation2Dd turn(yaw);
  q.template head<2>() = turn * Eigen::Vector2d(q.template head<2>()) + origin;
  q(3) += yaw;
  qd.template head<2>() = turn * Eigen::Vector2d(qd.template head<2>());
}

/// Step k's chart: the robot's state relabelled k mod 3 times and moved into the step's canonical frame
/// (the platform over the origin with yaw 0 at the step's start), and back. The step is simulated in this
/// chart, where its controller is the gait's own (and gives the flow its dynamics, hybrid/flow.hpp), and
/// what the simulator reports is brought back to the robot's coordinates and world frame.
template <analysis::TripodModel M>
struct StepFrame {
  int turns = 0;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  double yaw = 0.0;

  /// Step k's chart (turns = k mod 3) at its start: the robot's state (q, q̇), which becomes the step's.
  static StepFrame enter(int turns, Vector<M>& q, Vector<M>& qd) {
    for (int i = 0; i < turns; ++i) relabel<M>(q, qd);
    const StepFrame frame{turns, q.template head<2>(), q(3)};
    move_world<M>(q, qd, frame.origin, frame.yaw);
    return frame;
  }
  /// Back to the robot's: relabelled 3 − turns more times (three are the identity); the yaw taken on the
  /// branch nearest `yaw_near` (the relabelling's Euler angles are in (−π, π], the robot's path is not).
  void to_robot(Vector<M>& q, Vector<M>& qd, double yaw_near) const {
    unmove_world<M>(q, qd, origin, yaw);
    for (int i = 0; i < (3 - turns) % 3; ++i) relabel<M>(q, qd);
    q(3) = yaw_near + std::remainder(q(3) - yaw_near, 2 * std::numbers::pi);
  }
  Mode<M> to_robot(Mode<M> mode) const {
    Mode<M> m;
    for (int j = 0; j < 3; ++j)
      if (mode.contains(j)) m.insert(robot_foot(j, turns));
    return m;
  }
  /// The step's joint torques on the robot's legs (the platform's entries are 0).
  Vector<M> to_robot_torques(const Vector<M>& tau_s) const {
    Vector<M> tau = tau_s;
    for (int j = 0; j < 3; ++j)
      tau.template segment<3>(analysis::first_coordinate<M>(robot_foot(j, turns))) =
          tau_s.template segment<3>(analysis::first_coordinate<M>(j));
    return tau;
  }
  /// A vector of world axes in the step's frame, in the robot's world frame.
  Vector3 to_robot_axes(const Vector3& v) const {
    const Eigen::Rotation2Dd turn(yaw);
    const Eigen::Vector2d xy = turn * Eigen::Vector2d(v.x(), v.y());
    return {xy.x(), xy.y(), v.z()};
  }
  /// An event of the step's run as the robot's: feet, modes, state and impulses.
  void to_robot(HybridEvent<M>& e, double yaw_near) const {
    const bool on_a_foot = e.kind == EventKind::touchdown || e.kind == EventKind::lift_off || e.kind == EventKind::slip;
    if (on_a_foot && e.foot >= 0) e.foot = robot_foot(e.foot, turns);
    e.before = to_robot(e.before);
    e.after = to_robot(e.after);
    e.impulse_set = to_robot(e.impulse_set);
    Vector<M> q = e.q, qd = e.qd_before;
    to_robot(q, qd, yaw_near);
    Vector<M> q_after = e.q, qd_after = e.qd_after;
    to_robot(q_after, qd_after, yaw_near);
    e.q = q;
    e.qd_before = qd;
    e.qd_after = qd_after;
    const auto impulse = e.impulse;
    for (int j = 0; j < 3; ++j)
      e.impulse[static_cast<std::size_t>(robot_foot(j, turns))] = to_robot_axes(impulse[static_cast<std::size_t>(j)]);
  }
};

/// The step's controller on the walk's clock (its own starts at t_start), both of its calls passed on.
template <analysis::TripodModel M>
class ClockedStepController {
 public:
  ClockedStepController(StepController<M>& inner, double t_start) : inner_(inner), t_start_(t_start) {}
  Vector<M> operator()(double t, const Vector<M>& q, const Vector<M>& qd, Mode<M> mode) {
    swung_ = swung_ || mode.size() == 2;
    return inner_(t - t_start_, q, qd, mode);
  }
  ConstrainedDynamicsResult torques_and_dynamics(Data<M>& data, double t, const Vector<M>& q, const Vector<M>& qd,
                                                 Mode<M> mode, const ConstraintOptions& opt, Vector<M>& tau) {
    swung_ = swung_ || mode.size() == 2;
    return inner_.torques_and_dynamics(data, t - t_start_, q, qd, mode, opt, tau);
  }
  /// Whether it was called in two-leg stance: the kick foot has lifted off (the simulator reports the
  /// samples before an event before it resets, so a three-leg sample after this is after the touchdown).
  bool swung() const noexcept { return swung_; }

 private:
  StepController<M>& inner_;
  double t_start_;
  bool swung_ = false;
};

}  // namespace detail

/// The robot's start state's velocities with δ added to the platform's rates (q̇ 0..5) and the legs' rates
/// solved so that the three feet stay at rest (J_legs q̇_legs = −J_platform q̇_platform).
template <analysis::TripodModel M>
Vector<M> perturbed_velocity(Data<M>& data, const Vector<M>& q, const Vector<M>& qd, const Eigen::Matrix<double, 6, 1>& delta) {
  Eigen::Matrix<double, 9, M::nq> J;
  for (int k = 0; k < 3; ++k) J.template middleRows<3>(3 * k) = contact_jacobian(data, q, k);
  Vector<M> out = qd;
  out.template head<6>() += delta;
  const Eigen::Matrix<double, 9, 1> rhs = -J.template leftCols<6>() * out.template head<6>();
  out.template tail<9>() = J.template rightCols<9>().partialPivLu().solve(rhs);
  return out;
}

/// What a walk tells its caller. A class with virtual functions rather than three callables as template
/// parameters, so that walk<M> is one function per model, compiled once (gait_instantiation.hpp).
template <analysis::TripodModel M>
class WalkObserver {
 public:
  virtual ~WalkObserver() = default;
  /// At each step's start.
  virtual void on_step(const WalkStepStart<M>&) {}
  /// At each output time; false stops the walk (status ok, reason says so).
  virtual bool on_sample(const WalkSample<M>&) { return true; }
  /// For each event of step `step`.
  virtual void on_event(int /*step*/, const HybridEvent<M>&) {}
};

/// Walks `steps` steps from (q0, q̇0), three feet on the ground at rest, at time 0, telling `observer`.
template <analysis::TripodModel M>
WalkResult<M> walk(const Vector<M>& q0, const Vector<M>& qd0, int steps, const WalkOptions<M>& opt,
                   WalkObserver<M>& observer) {
  WalkResult<M> res;
  res.q = q0;
  res.qd = qd0;
  Data<M> data(opt.model), check(opt.model);
  WalkSample<M> sample;
  HybridOptions<M> ho = step_options<M>(opt.model);  // the gait's: the step ends at its touchdown (2 events)
  ho.dt = opt.dt;
  ho.friction = opt.friction;
  if (opt.min_height >= 0.0) ho.min_height = opt.min_height;
  for (int k = 0; k < steps; ++k) {
    // the step's frame: the start relabelled, the world moved so that the platform is over the origin with yaw 0
    Vector<M> qs = res.q, qds = res.qd;
    const auto frame = detail::StepFrame<M>::enter(k % 3, qs, qds);
    const StepParameters& nominal =
        opt.step_cycle.empty() ? opt.params : opt.step_cycle[static_cast<std::size_t>(k) % opt.step_cycle.size()];
    WalkStepStart<M> start{k, res.t, detail::robot_foot(2, frame.turns), section_chart<M>(qs, qds), nominal};
    if (opt.feedback) start.params = opt.feedback->parameters(start.section);
    observer.on_step(static_cast<const WalkStepStart<M>&>(start));
    StepController<M> inner(start.params, opt.model);
    inner.settle_from(qs);
    detail::ClockedStepController<M> control(inner, res.t);
    set_switch_times(ho, start.params, res.t);
    const double yaw_near = res.q(3);
    bool stopped_by_caller = false;
    const auto observe = [&](double t, const Vector<M>& q, const Vector<M>& qd, Mode<M> mode) {
      if (control.swung() && mode == Mode<M>::all()) return false;  // after the touchdown: the next step's
      sample.step = k;
      sample.t = t;
      sample.mode = frame.to_robot(mode);
      sample.q = q;
      sample.qd = qd;
      frame.to_robot(sample.q, sample.qd, yaw_near);
      sample.tau = frame.to_robot_torques(control(t, q, qd, mode));
      // q̈ and λ of the robot's own equations at the sample (not the step chart's, mapped)
      const ConstrainedDynamicsResult cd = constrained_dynamics(check, sample.q, sample.qd, sample.tau, sample.mode);
      sample.qdd = check.qdd;
      for (int c = 0; c < M::n_contacts; ++c) sample.force[static_cast<std::size_t>(c)] = cd.ok() ? check.force(c) : Vector3::Zero();
      if (!observer.on_sample(static_cast<const WalkSample<M>&>(sample))) return stopped_by_caller = true, false;
      return true;
    };
    auto r = tripodyn::detail::simulate_hybrid_run(data, qs, qds, Mode<M>::all(), control, res.t,
                                                   res.t + step_end_time(start.params), observe, ho);
    const bool is_step = is_one_step<M>(r.events);  // in the step's chart: its foot C, the robot's kick foot
    HybridEvent<M> landing;  // the step's touchdown, the robot's
    for (std::size_t i = 0; i < r.events.size(); ++i) {
      HybridEvent<M> robot_event = r.events[i];
      frame.to_robot(robot_event, yaw_near);
      observer.on_event(k, robot_event);
      if (i == 1) landing = robot_event;
    }
    if (stopped_by_caller) return res.reason = "stopped by the caller", res.t = r.t, res;
    if (!r.ok() && r.status != Status::event_budget_exhausted) {
      static_cast<Outcome&>(res) = r;
      res.reason = r.what();
      res.t = r.t;
      res.q = r.q;
      res.qd = r.qd;
      frame.to_robot(res.q, res.qd, yaw_near);
      return res;
    }
    if (!is_step) {
      res.not_a_step = true;
      res.reason = "a step was not the lift-off then the touchdown (on three feet) of its kick foot";
      res.t = r.t;
      return res;
    }
    res.t = landing.t;
    res.q = landing.q;
    res.qd = landing.qd_after;
    ++res.steps_walked;
  }
  return res;
}

/// walk with three callables: on_step(WalkStepStart) at each step's start, on_sample(WalkSample) at each
/// output time (false stops the walk), on_event(step, HybridEvent) for each event.
template <analysis::TripodModel M, class OnStep, class OnSample, class OnEvent>
WalkResult<M> walk(const Vector<M>& q0, const Vector<M>& qd0, int steps, const WalkOptions<M>& opt, OnStep&& on_step,
                   OnSample&& on_sample, OnEvent&& on_event) {
  struct Callables final : WalkObserver<M> {
    OnStep& step;
    OnSample& sample;
    OnEvent& event;
    Callables(OnStep& a, OnSample& b, OnEvent& c) : step(a), sample(b), event(c) {}
    void on_step(const WalkStepStart<M>& s) override { step(s); }
    bool on_sample(const WalkSample<M>& s) override { return sample(s); }
    void on_event(int k, const HybridEvent<M>& e) override { event(k, e); }
  } observer(on_step, on_sample, on_event);
  return walk<M>(q0, qd0, steps, opt, static_cast<WalkObserver<M>&>(observer));
}

}  // namespace tripodyn::gait
