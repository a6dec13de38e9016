// Feasibility of the kick-and-swing gait along its periodic orbit
// (tripodyn/gait/gait_feasibility.hpp), against computations made here:
// the ground's forces at orbit samples from the KKT system assembled by hand
// (D, C q̇ + g, J from the runtime's lower-level functions, J̇ q̇ by a central
// difference of J along q̇), the friction ratio from them; each sample's τ,
// q̈ and forces satisfying the equations of motion; the energy per
// step against the actuators' work ∫ τ·q̇ dt (periodic: the impact's loss);
// the weight from the masses; the joint-limit table against
// models/prototype.urdf read here; the advance per step in closed form;
// tripod15_rt at tripod15's numbers gives tripod15's gait; the prototype's.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "tripod15_gait.hpp"
#include "tripod15_rt_gait.hpp"
#include "tripodyn/tripodyn.hpp"

namespace test_gait_feasibility {

using namespace tripodyn::gait;

namespace {

using M = tripodyn::models::tripod15;
using R = tripodyn::models::tripod15_rt;

template <class Model>
struct Gait {
  GaitFixedPoint fixed_point;
  GaitOrbit<Model> orbit;
  GaitFeasibility<Model> feasibility;
};

template <class Model>
Gait<Model> gait_of(const typename Model::Params& params, double dt = 1e-3) {
  Gait<Model> g;
  g.fixed_point = find_gait_fixed_point<Model>(gait_parameters(), params);
  g.orbit = gait_orbit<Model>(SectionCoordinates(g.fixed_point.newton.x), gait_parameters(), params, dt);
  g.feasibility = gait_feasibility<Model>(g.orbit, params);
  return g;
}

const Gait<M>& tripod15_gait() {
  static const Gait<M> g = gait_of<M>({});
  return g;
}

/// The ground's forces on the stance feet of `mode` from [D −Jᵀ; J 0] [q̈; λ] = [τ − C q̇ − g; −J̇ q̇].
template <class Model>
std::array<Eigen::Vector3d, 3> kkt_forces(const tripodyn::Vector<Model>& q, const tripodyn::Vector<Model>& qd,
                                          const tripodyn::Vector<Model>& tau, tripodyn::Mode<Model> mode,
                                          const typename Model::Params& params) {
  tripodyn::Data<Model> d(params);
  const Eigen::MatrixXd D = tripodyn::mass_matrix(d, q);
  const Eigen::VectorXd h = tripodyn::nonlinear_effects(d, q, qd);
  std::vector<int> feet;
  for (int k = 0; k < 3; ++k)
    if (mode.contains(k)) feet.push_back(k);
  const int m = 3 * static_cast<int>(feet.size()), n = Model::nq;
  Eigen::MatrixXd J(m, n), Jdqd(m, 1);
  const double eps = 1e-6;
  for (std::size_t i = 0; i < feet.size(); ++i) {
    J.middleRows(3 * static_cast<int>(i), 3) = tripodyn::contact_jacobian(d, q, feet[i]);
    const tripodyn::Vector<Model> qp = q + eps * qd, qm = q - eps * qd;
    const Eigen::MatrixXd Jp = tripodyn::contact_jacobian(d, qp, feet[i]), Jm = tripodyn::contact_jacobian(d, qm, feet[i]);
    Jdqd.middleRows(3 * static_cast<int>(i), 3) = (Jp - Jm) / (2 * eps) * qd;
  }
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
  K.topLeftCorner(n, n) = D;
  K.topRightCorner(n, m) = -J.transpose();
  K.bottomLeftCorner(m, n) = J;
  Eigen::VectorXd rhs(n + m);
  rhs.head(n) = tau - h;
  rhs.tail(m) = -Jdqd;
  const Eigen::VectorXd x = K.fullPivLu().solve(rhs);
  std::array<Eigen::Vector3d, 3> f{};
  for (std::size_t i = 0; i < feet.size(); ++i) f[static_cast<std::size_t>(feet[i])] = x.segment<3>(n + 3 * static_cast<int>(i));
  return f;
}

/// ‖D q̈ + C q̇ + g − τ − Σ J_kᵀ F_k‖ of a sample: its τ, q̈ and forces are one solution of the equations of motion.
template <class Model>
double equations_of_motion_residual(const OrbitSample<Model>& s, const typename Model::Params& params) {
  tripodyn::Data<Model> d(params);
  Eigen::VectorXd r = tripodyn::mass_matrix(d, s.q) * s.qdd + tripodyn::nonlinear_effects(d, s.q, s.qd) - s.tau;
  for (int k = 0; k < 3; ++k)
    if (s.mode.contains(k)) r -= tripodyn::contact_jacobian(d, s.q, k).transpose() * s.force[static_cast<std::size_t>(k)];
  return r.norm();
}

}  // namespace

TEST_CASE("gait feasibility: the feet's forces and friction ratios of the orbit, by hand", "[gait][feasibility]") {
  const Gait<M>& g = tripod15_gait();
  REQUIRE(g.fixed_point.newton.converged);
  REQUIRE(g.orbit.ok);
  std::array<double, 3> min_n{1e300, 1e300, 1e300}, max_ratio{0, 0, 0};
  int checked = 0, two_leg = 0;
  for (const auto& s : g.orbit.samples) {
    if (s.at_mode_change) continue;
    CHECK(equations_of_motion_residual<M>(s, {}) <= 1e-8 * (1.0 + s.tau.norm()));
    const auto f = kkt_forces<M>(s.q, s.qd, s.tau, s.mode, {});
    for (int k = 0; k < 3; ++k) {
      if (!s.mode.contains(k)) continue;
      const auto ku = static_cast<std::size_t>(k);
      CHECK((f[ku] - s.force[ku]).norm() <= 1e-5 * (1.0 + f[ku].norm()));
      min_n[ku] = std::min(min_n[ku], f[ku].z());
      if (f[ku].z() > 0) max_ratio[ku] = std::max(max_ratio[ku], std::hypot(f[ku].x(), f[ku].y()) / f[ku].z());
    }
    ++checked;
    two_leg += s.mode == tripodyn::Mode<M>::of({0, 1});
  }
  CHECK(checked > 400);
  CHECK(two_leg > 50);
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(g.feasibility.min_normal_force[k] == Approx(min_n[k]).epsilon(1e-6));
    CHECK(g.feasibility.max_friction_ratio[k] == Approx(max_ratio[k]).epsilon(1e-6));
    CHECK(min_n[k] > 1.0);  // every stance foot pushes throughout
  }
  CHECK(g.feasibility.min_normal_force_all == Approx(std::min({min_n[0], min_n[1], min_n[2]})).epsilon(1e-6));
  CHECK(g.feasibility.max_friction_ratio_all == Approx(std::max({max_ratio[0], max_ratio[1], max_ratio[2]})).epsilon(1e-6));
}

TEST_CASE("gait feasibility: torques, motors, joint ranges, weight and the energy per step", "[gait][feasibility]") {
  const Gait<M>& g = tripod15_gait();
  const auto& f = g.feasibility;
  double tau_max = 0.0;
  for (const auto& s : g.orbit.samples) {
    CHECK(s.tau.head<6>().norm() == 0.0);  // the platform is passive
    tau_max = std::max(tau_max, s.tau.tail<9>().cwiseAbs().maxCoeff());
  }
  CHECK(f.max_joint_torque == tau_max);
  CHECK(f.max_joint_torque >= 20.0);  // the kick's 20 N m on leg C's hip pitch rides on the hold's torque
  CHECK(f.motor_limit_ratio == Approx(tau_max / 0.6734565).epsilon(1e-12));  // Table 3.10, 12 V working torque
  CHECK(f.weight == Approx((1.0 + 3 * (0.1 + 0.5 + 0.5)) * 9.81).epsilon(1e-12));  // M + 3 (m1 + m2 + m3), g
  CHECK(f.joint_limit_margin > 0.5);  // the gait stays well inside prototype.urdf's ranges
  // periodic: the mechanical energy repeats, so the actuators' net work over the step is the impact's loss
  const Gait<M> fine = gait_of<M>({}, 1e-4);
  CHECK(fine.feasibility.actuator_net_work == Approx(f.energy_per_step).epsilon(2e-3));
  CHECK(f.energy_per_step == Approx(g.orbit.events[1].kinetic_energy_before - g.orbit.events[1].kinetic_energy_after));
  CHECK(f.actuator_positive_work > f.energy_per_step);
  // the gait steps in place: no finite cost of transport
  CHECK(f.in_place);
  CHECK(f.step_length < 1e-5);
  CHECK(std::isinf(f.cost_of_transport));
  CHECK(std::abs(f.heading_change) < 1e-3);
}

TEST_CASE("gait feasibility: the advance per step in closed form", "[gait][feasibility]") {
  const Eigen::Vector2d t(0.03, 0.01);
  CHECK(advance_per_step(t, 2 * M_PI / 3) == Approx(0.0).margin(1e-15));  // three turns of 2π/3: back where it was
  CHECK(advance_per_step(t, 0.0) == Approx(t.norm()).epsilon(1e-15));       // no turn: 3 t over 3 steps
  // a turn ψ: |t (1 + e^{iψ} + e^{2iψ})| / 3 = |t| |sin(3ψ/2) / sin(ψ/2)| / 3
  const double psi = 2 * M_PI / 3 + 0.1;
  CHECK(advance_per_step(t, psi) == Approx(t.norm() * std::abs(std::sin(1.5 * psi) / std::sin(0.5 * psi)) / 3).epsilon(1e-12));
}

TEST_CASE("gait feasibility: the joint limits are those of models/prototype.urdf", "[gait][feasibility]") {
  std::ifstream in("models/prototype.urdf");
  REQUIRE(in);
  std::stringstream text;
  text << in.rdbuf();
  const std::string urdf = text.str();
  const std::regex joint(R"re(<joint name="([ABC])(_[a-z_]+)" type="revolute">[\s\S]*?<limit lower="([^"]+)" upper="([^"]+)" effort="([^"]+)" velocity="([^"]+)"/>)re");
  int n = 0;
  for (auto it = std::sregex_iterator(urdf.begin(), urdf.end(), joint); it != std::sregex_iterator(); ++it, ++n) {
    const auto& m = *it;
    const auto& lim = prototype_joint_limits[static_cast<std::size_t>(n % 3)];  // hip yaw, hip pitch, knee of A, B, C
    CHECK(m[1].str() == std::string(1, "ABC"[n / 3]));
    CHECK(m[2].str() == lim.joint);
    CHECK(std::stod(m[3].str()) == lim.lower);
    CHECK(std::stod(m[4].str()) == lim.upper);
    CHECK(std::stod(m[5].str()) == lim.effort);
    CHECK(std::stod(m[6].str()) == lim.velocity);
  }
  CHECK(n == 9);
}

TEST_CASE("gait feasibility: tripod15_rt at tripod15's numbers walks tripod15's gait; the prototype's", "[gait][feasibility]") {
  const Gait<R> same = gait_of<R>(R::Params{});
  const Gait<M>& g = tripod15_gait();
  REQUIRE(same.fixed_point.newton.converged);
  CHECK((same.fixed_point.newton.x - g.fixed_point.newton.x).norm() < 1e-8);
  CHECK(same.feasibility.max_joint_torque == Approx(g.feasibility.max_joint_torque).epsilon(1e-6));
  CHECK(same.feasibility.max_friction_ratio_all == Approx(g.feasibility.max_friction_ratio_all).epsilon(1e-6));
  CHECK(same.feasibility.energy_per_step == Approx(g.feasibility.energy_per_step).epsilon(1e-6));
  // the prototype (models/prototype.urdf): 3 kg platform, links 0.04/0.2/0.2 m; its stance is 0.3 m high
  R::Params proto;
  proto.M = 3.0;
  proto.d1 = 0.04;
  proto.d2 = proto.d3 = 0.2;
  CHECK(stance_height<R>(proto) == Approx(0.2 * 0.5 + 0.2 * 1.0).epsilon(1e-12));
  const Gait<R> p = gait_of<R>(proto);
  REQUIRE(p.fixed_point.newton.converged);
  REQUIRE(p.orbit.ok);
  for (int i = 0; i < p.fixed_point.multipliers.size(); ++i) CHECK(std::abs(p.fixed_point.multipliers(i)) < 1.0);
  CHECK(p.feasibility.weight == Approx((3.0 + 3 * 1.1) * 9.81).epsilon(1e-12));
  CHECK(p.feasibility.min_normal_force_all > 0.0);
  const auto f = kkt_forces<R>(p.orbit.samples[10].q, p.orbit.samples[10].qd, p.orbit.samples[10].tau,
                               p.orbit.samples[10].mode, proto);
  for (std::size_t k = 0; k < 3; ++k) CHECK((f[k] - p.orbit.samples[10].force[k]).norm() <= 1e-5 * (1.0 + f[k].norm()));
}

}  // namespace test_gait_feasibility
