#pragma once
/// @file three_leg_stance.hpp
/// Joint torques of a tripod in three-leg stance while the back leg moves
/// the platform (thesis §3.1.2, §3.2.2–3.2.3, eq. 3.5, 3.9, 3.43–3.46,
/// 3.74–3.87), two ways, on a tripod15-family model (tripod15,
/// tripod15_rt: q[0..2] platform centre in the world, q[3..5] Z-Y-X Euler
/// angles, legs A, B, C on q[6..8], q[9..11], q[12..14], placed at 2π/3,
/// −2π/3 and 0; contacts foot_A, foot_B, foot_C).
///
/// Motion. Leg C follows eq. 3.43–3.46 (back_leg_motion.hpp); its foot,
/// and the feet A and B, stay put on level ground, the platform stays level
/// at the height z0 and slides along its x axis by −ρ(t). World frame:
/// origin on the ground below the platform centre at t = 0, axes those of
/// the platform. Feet A and B stand on the line at distance h_c from foot
/// C (the height of the support triangle at C), at y = ±w/2 (A at +y); by
/// default both are where legs A and B reach in the initial posture
/// (0, θ2₀, θ3₀), an equilateral triangle. Their angles come from the
/// closed-form leg IK (leg_ik.hpp). Velocities and accelerations of all
/// legs follow from the pinned feet: with J_i = [J_i,b  J_i,l] (base, leg
/// columns of foot i's generated Jacobian),
///
///     q̇_l,i = −J_i,l⁻¹ J_i,b q̇_b,    q̈_l,i = −J_i,l⁻¹ (J_i,b q̈_b + J̇_i q̇).
///
/// 1. The thesis' method (massless legs, quasi-static). The CoP is the
///    platform centre's projection; the normal forces are the barycentric
///    split of M g (eq. 3.9, 3.74–3.75, support_triangle.hpp); every foot
///    also carries a third of an extra horizontal ground force f_p along
///    the platform's x axis (eq. 3.79–3.80; the thesis' extra 1 N of its
///    Fig. 4.7). With λ_i = (f_p/3, 0, n_i) the force of the ground on foot
///    i, the motors hold
///
///        τ = −J_S,lᵀ λ    (eq. 3.5 per leg, J from the generated model),
///
///    the torque a motor applies, in the model's joint convention
///    (D q̈ + h = τ + J_Sᵀ λ). The thesis' eq. 3.85–3.87 write
///    τ = J_lᵀ n with the upward normal force: the same magnitude, the
///    opposite sign.
/// 2. The physically complete model: the generated inverse dynamics of the
///    whole robot (masses of the legs, inertia) with all three feet pinned.
///    With Q the generalized force of an external force −f_p x̂ on the
///    platform centre (so that the ground must supply f_p, as in 1.),
///
///        J_S,bᵀ λ = τ_ID,b − Q_b   (6 equations: the platform's Newton–Euler),
///        τ = τ_ID,l − J_S,lᵀ λ,
///
///    with τ_ID = D q̈ + C q̇ + g (dynamic) or g (static). On level ground the
///    three normal forces are fixed by the 6 equations (vertical force, two
///    tilting moments: the CoP is the zero-moment point of the whole
///    robot); the tangential forces only up to three internal forces
///    between the feet, which the motors choose: we take the smallest
///    (minimum-norm λ, the least friction). The runtime's constrained
///    dynamics (constrained_dynamics.hpp) with these torques and the feet
///    pinned returns the prescribed q̈ and the same λ (checked in tests and
///    by the CLI).
///
/// Errors are values: a foot out of reach (named, with its distance), a
/// CoP outside the support triangle (method, time, d_C, h_C), a platform
/// height the back leg cannot keep. A full-model dynamic CoP outside the
/// triangle is not an error but a finding (the motion would tip the robot)
/// and is flagged per sample.

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>

#include "tripodyn/analysis/back_leg_motion.hpp"
#include "tripodyn/analysis/message_text.hpp"
#include "tripodyn/analysis/support_triangle.hpp"
#include "tripodyn/analysis/tripod_legs.hpp"
#include "tripodyn/contacts.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn::analysis {

/// What to compute.
struct ThreeLegStanceSetup {
  double theta2_0 = std::numbers::pi / 6.0;  ///< leg C hip pitch at t = 0
  double theta3_0 = std::numbers::pi / 3.0;  ///< leg C knee at t = 0
  double theta3_1 = std::numbers::pi / 6.0;  ///< leg C knee at t = duration
  double duration = 2.0;                     ///< s
  int steps = 10000;                         ///< samples at t_k = k duration / steps, k = 0..steps
  double hc = std::numeric_limits<double>::quiet_NaN();        ///< h_C, m; NaN: initial symmetric stance
  double ab_width = std::numeric_limits<double>::quiet_NaN();  ///< |y_A − y_B|, m; NaN: initial symmetric stance
  double push = 0.0;                      ///< f_p, N: extra horizontal ground force along platform x
  KneeBranch knee_ab = KneeBranch::up;    ///< knee branch of legs A and B
  bool back_leg_only = false;             ///< the thesis' own computation: leg C, thesis method only
  /// The thesis' method: eq. 3.9's barycentric split taken as it is when the
  /// platform centre leaves the triangle, a negative n (the foot pulls on the
  /// ground), as the thesis' script computes it; otherwise that is an error.
  /// The whole robot's static CoP must still be inside.
  bool allow_pull = false;
};

/// The analysis' own failures, not runtime statuses: a setting or a
/// geometry the thesis' motion cannot have (the runtime's Outcome,
/// types.hpp, is for the algorithms on Data<M>); message says it with the
/// numbers.
enum class StanceError : int {
  none = 0,
  bad_setup,           ///< a non-finite or out-of-range setting
  height_unreachable,  ///< leg C cannot reach the ground at the platform height
  foot_unreachable,    ///< leg A or B cannot reach its foot
  cop_outside,         ///< the CoP (thesis, or full model static) is outside the support triangle
  degenerate_triangle,
};

/// Forces and torques of one method at one time.
struct StanceForces {
  bool valid = false;                 ///< false: not computed (singular rates, or back_leg_only)
  Eigen::Matrix<double, 9, 1> lambda; ///< ground on feet A, B, C (x, y, z each), N
  Eigen::Matrix<double, 9, 1> tau;    ///< motor torques, legs A, B, C (hip yaw, hip pitch, knee), N m
  Eigen::Vector2d cop = Eigen::Vector2d::Zero();  ///< centre of pressure (world x, y)
  SupportForces support;              ///< barycentric weights of the CoP; depth[leg_C] = d_C
  double friction = 0.0;              ///< largest |λ_tangential| / λ_normal over the feet
  /// Platform equilibrium error |J_S,bᵀ λ − (τ_ID,b − Q_b)| (for the thesis'
  /// method τ_ID,b is the weight M g of the platform alone): 0 up to
  /// round-off for the full model; for the thesis' method the moment its
  /// eq. 3.79 leaves unbalanced when f_p != 0 (f_p z0 about the y axis).
  double residual = 0.0;
};

/// One sample of the motion.
template <TripodModel M>
struct StanceSample {
  BackLegState leg;                   ///< leg C by eq. 3.43–3.46
  Vector<M> q, qd, qdd;               ///< the whole robot
  bool regular = true;                ///< qd, qdd defined
  StanceForces thesis, full_static, full_dynamic;
};

template <TripodModel M>
struct ThreeLegStanceResult {
  StanceError error = StanceError::none;
  std::string message;  ///< what went wrong, with numbers
  double depth = 0.0;   ///< z0, platform height
  double hc = 0.0, ab_width = 0.0;
  std::array<Eigen::Vector3d, 3> feet{};  ///< world positions of feet A, B, C
  double platform_mass = 0.0, gravity = 0.0, total_mass = 0.0;
  std::vector<StanceSample<M>> samples;
  bool ok() const noexcept { return error == StanceError::none; }
};

namespace detail {

inline std::string fmt_double(double x) { return to_text(General{x}); }  // printf's %.6g

/// λ of minimum norm with J_bᵀ λ = b (J_b: 9 x 6 base columns of J_S), and
/// the residual of that solve.
inline Eigen::Matrix<double, 9, 1> min_norm_forces(const Eigen::Matrix<double, 9, 6>& Jb,
                                                   const Eigen::Matrix<double, 6, 1>& b, double& residual) {
  const Eigen::Matrix<double, 6, 6> G = Jb.transpose() * Jb;
  const Eigen::Matrix<double, 9, 1> lambda = Jb * G.ldlt().solve(b);
  residual = (Jb.transpose() * lambda - b).norm();
  return lambda;
}

inline double friction_ratio(const Eigen::Matrix<double, 9, 1>& lambda) {
  double mu = 0.0;
  for (int i = 0; i < 3; ++i) {  // not fmax: its choice between 0 and -0 (a foot that pulls) is unspecified
    const double r = std::hypot(lambda(3 * i), lambda(3 * i + 1)) / lambda(3 * i + 2);
    if (r > mu) mu = r;
  }
  return mu;
}

}  // namespace detail

/// Total mass of M (sum over bodies) from its generated gravity vector:
/// g(q)_z of the platform height coordinate is (Σ m) g.
template <TripodModel M>
double tripod_total_mass(const typename M::Constants& k, double gravity) {
  Vector<M> q = Vector<M>::Zero(), gv;
  typename M::Trig t;
  M::trig(q.data(), t);
  M::gravity(t, q.data(), k, gv.data());
  return gv(2) / gravity;
}

namespace detail {

/// What is wrong with a setup (empty: nothing).
inline std::string setup_error(const ThreeLegStanceSetup& s) {
  if (!(std::isfinite(s.theta2_0) && std::isfinite(s.theta3_0) && std::isfinite(s.theta3_1)))
    return "the angles must be finite";
  if (!(s.duration > 0.0 && std::isfinite(s.duration))) return "the duration must be > 0";
  if (!(s.steps >= 1)) return "the number of steps must be >= 1";
  if (!std::isfinite(s.push)) return "the push f_p must be finite";
  if (!std::isnan(s.hc) && !(s.hc > 0.0 && std::isfinite(s.hc))) return "h_C must be > 0 (got " + fmt_double(s.hc) + ")";
  if (!std::isnan(s.ab_width) && !(s.ab_width > 0.0 && std::isfinite(s.ab_width)))
    return "the A-B width must be > 0 (got " + fmt_double(s.ab_width) + ")";
  return {};
}

/// One sample's computation: the posture from leg C's motion and the feet, the rates from the pinned feet, the
/// forces and torques of both methods (see the file comment). Errors are (kind, message) in `error`.
template <TripodModel M>
class StanceSampler {
 public:
  StanceSampler(const typename M::Params& p, const typename M::Constants& k, const ThreeLegStanceSetup& s,
                ThreeLegStanceResult<M>& res)
      : k_(k), s_(s), motion_(insect_leg<M>(p, leg_C), s.theta2_0, s.theta3_0, s.theta3_1, s.duration) {
    for (int i = 0; i < 3; ++i) legs_[static_cast<std::size_t>(i)] = insect_leg<M>(p, i);
    res.gravity = M::param::g(p);
    res.platform_mass = M::param::M(p);
    res.total_mass = tripod_total_mass<M>(k, res.gravity);
    weight_ = res.platform_mass * res.gravity;
    Q_(0) = -s.push;  // generalized force of −f_p x̂ on the platform centre
  }

  /// Contacts, platform height and the feet; false with `error` set if the setup cannot stand.
  bool place_feet(ThreeLegStanceResult<M>& res) {
    res.depth = motion_.depth();
    if (!(res.depth > 0.0))
      return fail(StanceError::bad_setup, "leg C's initial posture puts the foot " + fmt_double(-res.depth) +
                                              " m above the hip: the platform would stand below the ground");
    const BackLegState s0 = motion_.at(0.0);
    foot_C_ = Eigen::Vector3d(legs_[leg_C].mount_radius + s0.rho, 0.0, 0.0);
    // feet A, B of the initial symmetric stance, unless the setup places them
    const Eigen::Vector3d stance_A = legs_[leg_A].foot({0.0, s_.theta2_0, s_.theta3_0}) + Eigen::Vector3d(0, 0, res.depth);
    res.hc = std::isnan(s_.hc) ? foot_C_.x() - stance_A.x() : s_.hc;
    res.ab_width = std::isnan(s_.ab_width) ? 2.0 * std::abs(stance_A.y()) : s_.ab_width;
    res.feet = {Eigen::Vector3d(foot_C_.x() - res.hc, res.ab_width / 2, 0.0),
                Eigen::Vector3d(foot_C_.x() - res.hc, -res.ab_width / 2, 0.0), foot_C_};
    for (int i = 0; i < 3; ++i) feet_xy_[static_cast<std::size_t>(i)] = res.feet[static_cast<std::size_t>(i)].template head<2>();
    feet_ = res.feet;
    z0_ = res.depth;
    return true;
  }

  /// The sample at time t; false with `error` set if the stance fails there.
  bool sample(double t, StanceSample<M>& smp) {
    if (!posture(t, smp)) return false;
    typename M::Trig tr;
    M::trig(smp.q.data(), tr);
    for (int i = 0; i < 3; ++i)
      M::contact_jacobian(foot_contact<M>(i), tr, smp.q.data(), k_, J_[static_cast<std::size_t>(i)].data());
    pinned_rates(tr, smp);
    if (!thesis_forces(t, smp.thesis)) return false;
    if (s_.back_leg_only) return true;
    return whole_robot_forces(t, tr, smp);
  }

  StanceError error = StanceError::none;
  std::string message;

 private:
  bool fail(StanceError e, std::string msg) {
    error = e;
    message = std::move(msg);
    return false;
  }
  int first_leg() const { return s_.back_leg_only ? leg_C : leg_A; }
  int last_leg() const { return leg_C; }
  static std::size_t u(int i) { return static_cast<std::size_t>(i); }

  /// q: the platform level at z0, slid along x by −ρ(t); leg C by eq. 3.43–3.46; legs A, B by IK to their feet.
  bool posture(double t, StanceSample<M>& smp) {
    smp.leg = motion_.at(t);
    if (!smp.leg.reachable)
      return fail(StanceError::height_unreachable, "foot_C: at t = " + fmt_double(t) + " s (theta3 = " +
                                                       fmt_double(smp.leg.theta3) + ") the leg cannot reach down " +
                                                       fmt_double(z0_) + " m to the ground");
    base_ = Eigen::Vector3d(foot_C_.x() - legs_[leg_C].mount_radius - smp.leg.rho, 0.0, z0_);
    smp.q.setZero();
    smp.q.template head<3>() = base_;
    smp.q.template segment<3>(first_coordinate<M>(leg_C)) << 0.0, smp.leg.theta2, smp.leg.theta3;
    for (int i : {leg_A, leg_B}) {
      if (s_.back_leg_only) {  // legs A and B play no part: the initial posture
        smp.q.template segment<3>(first_coordinate<M>(i)) << 0.0, s_.theta2_0, s_.theta3_0;
        continue;
      }
      const LegIkResult ik = insect_leg_ik(legs_[u(i)], feet_[u(i)] - base_, s_.knee_ab);
      if (!ik.ok())
        return fail(StanceError::foot_unreachable, ik.describe(foot_name<M>(i)) + " at t = " + fmt_double(t) + " s");
      for (int j = 0; j < 3; ++j) smp.q(first_coordinate<M>(i) + j) = ik.q[u(j)];
    }
    return true;
  }

  /// q̇_l,i = −J_i,l⁻¹ J_i,b q̇_b and q̈_l,i = −J_i,l⁻¹ (J_i,b q̈_b + J̇_i q̇); NaN where a leg is singular.
  void pinned_rates(const typename M::Trig& tr, StanceSample<M>& smp) const {
    smp.qd.setZero();
    smp.qdd.setZero();
    smp.regular = smp.leg.regular;
    std::array<Eigen::PartialPivLU<Eigen::Matrix3d>, 3> lu;
    for (int i = first_leg(); i <= last_leg(); ++i) {
      const Eigen::Matrix3d Jl = J_[u(i)].template middleCols<3>(first_coordinate<M>(i));
      const double scale = Jl.cwiseAbs().maxCoeff();
      if (!(std::abs(Jl.determinant()) > 1e-10 * scale * scale * scale)) smp.regular = false;
      lu[u(i)].compute(Jl);
    }
    if (!smp.regular) {
      smp.qd.setConstant(std::numeric_limits<double>::quiet_NaN());
      smp.qdd.setConstant(std::numeric_limits<double>::quiet_NaN());
      return;
    }
    smp.qd(0) = -smp.leg.rho_d;
    smp.qdd(0) = -smp.leg.rho_dd;
    for (int i = first_leg(); i <= last_leg(); ++i)
      smp.qd.template segment<3>(first_coordinate<M>(i)) = -lu[u(i)].solve(J_[u(i)].template leftCols<6>() * smp.qd.template head<6>());
    for (int i = first_leg(); i <= last_leg(); ++i) {
      Eigen::Vector3d jdqd;
      M::contact_jdot_qd(foot_contact<M>(i), tr, smp.q.data(), smp.qd.data(), k_, jdqd.data());
      smp.qdd.template segment<3>(first_coordinate<M>(i)) =
          -lu[u(i)].solve(J_[u(i)].template leftCols<6>() * smp.qdd.template head<6>() + jdqd);
    }
  }

  /// 1. The thesis' method: the barycentric split of M g at the platform centre, a third of f_p on each foot.
  bool thesis_forces(double t, StanceForces& th) {
    th.cop = base_.head<2>();
    th.support = normal_forces_from_cop(feet_xy_, th.cop, weight_);
    if (th.support.status == SupportStatus::degenerate)
      return fail(StanceError::degenerate_triangle, "the feet are collinear: no support triangle");
    if (th.support.status == SupportStatus::outside && !s_.allow_pull)
      return fail(
          StanceError::cop_outside,
          "thesis method: at t = " + fmt_double(t) + " s the centre of pressure is outside the support "
          "triangle: d_C = " + fmt_double(th.support.depth[leg_C]) + " m from foot C, h_C = " +
          fmt_double(th.support.height[leg_C]) + " m (normal force on " + foot_name<M>(th.support.worst) +
          " would be " + fmt_double(th.support.normal[u(th.support.worst)]) + " N)");
    th.lambda.setZero();
    th.tau.setConstant(std::numeric_limits<double>::quiet_NaN());
    for (int i = 0; i < 3; ++i) th.lambda.template segment<3>(3 * i) << s_.push / 3.0, 0.0, th.support.normal[u(i)];
    for (int i = first_leg(); i <= last_leg(); ++i)
      th.tau.template segment<3>(3 * i) =
          -J_[u(i)].template middleCols<3>(first_coordinate<M>(i)).transpose() * th.lambda.template segment<3>(3 * i);
    th.friction = friction_ratio(th.lambda);
    th.valid = true;
    return true;
  }

  /// 2. The whole robot, static and dynamic; and the platform moment the thesis' forces leave unbalanced.
  bool whole_robot_forces(double t, const typename M::Trig& tr, StanceSample<M>& smp) {
    Eigen::Matrix<double, 9, 6> Jb;
    Eigen::Matrix<double, 9, 9> Jl = Eigen::Matrix<double, 9, 9>::Zero();
    for (int i = 0; i < 3; ++i) {
      Jb.template middleRows<3>(3 * i) = J_[u(i)].template leftCols<6>();
      Jl.template block<3, 9>(3 * i, 0) = J_[u(i)].template rightCols<9>();
    }
    const auto full = [&](const Vector<M>& tau_id, StanceForces& f) {
      const Vector<M> need = tau_id - Q_;
      f.lambda = min_norm_forces(Jb, need.template head<6>(), f.residual);
      f.tau = need.template tail<9>() - Jl.transpose() * f.lambda;
      const double load = f.lambda(2) + f.lambda(5) + f.lambda(8);
      f.cop.setZero();
      for (int i = 0; i < 3; ++i) f.cop += f.lambda(3 * i + 2) / load * feet_xy_[u(i)];
      f.support = normal_forces_from_cop(feet_xy_, f.cop, load);
      f.friction = friction_ratio(f.lambda);
      f.valid = true;
    };
    Vector<M> gq;
    M::gravity(tr, smp.q.data(), k_, gq.data());
    full(gq, smp.full_static);
    // the thesis' model: only the platform's weight M g at its centre
    Eigen::Matrix<double, 6, 1> platform_only = -Q_.template head<6>();
    platform_only(2) += weight_;
    smp.thesis.residual = (Jb.transpose() * smp.thesis.lambda - platform_only).norm();
    if (smp.full_static.support.status == SupportStatus::outside)
      return fail(
          StanceError::cop_outside, "full model, static: at t = " + fmt_double(t) +
                                        " s the centre of pressure is outside the support triangle: d_C = " +
                                        fmt_double(smp.full_static.support.depth[leg_C]) + " m from foot C, h_C = " +
                                        fmt_double(smp.full_static.support.height[leg_C]) + " m");
    if (smp.regular) {
      Vector<M> tau_id;
      M::inverse_dynamics(tr, smp.q.data(), smp.qd.data(), smp.qdd.data(), k_, tau_id.data());
      full(tau_id, smp.full_dynamic);
    }
    return true;
  }

  const typename M::Constants& k_;
  const ThreeLegStanceSetup& s_;
  std::array<InsectLeg, 3> legs_;
  BackLegMotion motion_;
  std::array<ContactJacobian<M>, 3> J_;
  std::array<Eigen::Vector3d, 3> feet_{};
  std::array<Eigen::Vector2d, 3> feet_xy_{};
  Eigen::Vector3d foot_C_ = Eigen::Vector3d::Zero(), base_ = Eigen::Vector3d::Zero();
  Vector<M> Q_ = Vector<M>::Zero();
  double weight_ = 0.0, z0_ = 0.0;
};

}  // namespace detail

/// The three-leg-stance analysis (see the file comment). `p` are M's
/// parameters (masses and lengths are read from them), `k` = M::constants(p).
template <TripodModel M>
ThreeLegStanceResult<M> three_leg_stance(const typename M::Params& p, const typename M::Constants& k,
                                         const ThreeLegStanceSetup& s) {
  ThreeLegStanceResult<M> res;
  const auto fail = [&](StanceError e, std::string msg) {
    res.error = e;
    res.message = std::move(msg);
    res.samples.clear();
    return res;
  };
  if (const std::string e = detail::setup_error(s); !e.empty()) return fail(StanceError::bad_setup, e);
  detail::StanceSampler<M> sampler(p, k, s, res);
  if (!sampler.place_feet(res)) return fail(sampler.error, sampler.message);
  res.samples.reserve(static_cast<std::size_t>(s.steps) + 1);
  for (int n = 0; n <= s.steps; ++n) {
    StanceSample<M> smp;
    if (!sampler.sample(s.duration * n / s.steps, smp)) return fail(sampler.error, sampler.message);
    res.samples.push_back(std::move(smp));
  }
  return res;
}

}  // namespace tripodyn::analysis
