#pragma once
/// @file gait_report.hpp
/// The periodic kick-and-swing gait (runtime tripodyn/gait/) as `tripodyn
/// gait` and `tripodyn reproduce` report it: the fixed point of the step's
/// return map, its Floquet multipliers, the feasibility numbers along the
/// orbit (gait/gait_feasibility.hpp), the JSON of the command, and the CSV
/// and PNGs of one step (gait_files.cpp).

#include <array>
#include <complex>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tripod15_gait.hpp"
#include "tripod15_rt_gait.hpp"

namespace tripodyn::cli {

/// What to compute: tripod15 (baked), or tripod15_rt at `params` (the prototype, a sweep).
struct GaitRequest {
  bool runtime_model = false;
  models::tripod15_rt::Params params{};
  gait::StepParameters step{};  ///< gait::gait_parameters() by default (set by the caller)
  double dt = 1e-3;             ///< output interval of the orbit's samples, s
  /// > 0: the travelling gait (gait/travelling_gait.hpp), a period-3 orbit advancing this much a step, m;
  /// `step` is then its base step (gait::travel_base_parameters() by default)
  double travel = 0.0;
  double travel_direction = 0.0;  ///< its direction in the first step's frame, rad
  /// how Newton's Jacobian and the multipliers' DP are computed (--jacobian)
  gait::GaitJacobian jacobian = gait::GaitJacobian::variational;
  std::string robot = "tripod15";  ///< how the summary and the plots name the robot
};

/// The prototype as models/prototype.urdf describes it: platform 3 kg, links 0.04/0.2/0.2 m (the legs' masses and
/// the platform's radius are tripod15's).
models::tripod15_rt::Params prototype_params();

/// One sample of the orbit, what the plots and the CSV show.
struct GaitSample {
  double t = 0.0;
  int mode = 0;                       ///< feet on the ground, bit k for foot k
  std::array<double, 15> q{}, qd{}, tau{};
  std::array<double, 3> normal_force{};   ///< N (NaN off the ground)
  std::array<double, 3> friction_ratio{}; ///< |λ_t| / λ_n (NaN off the ground)
};

struct GaitEvent {
  double t = 0.0;
  std::string kind;                   ///< "lift-off", "touchdown"
  std::vector<std::string> contacts;  ///< feet on the ground after it
};

struct GaitReport {
  static constexpr double inf = std::numeric_limits<double>::infinity();
  std::string robot;
  bool found = false;  ///< a step from the last iterate was simulated (else only `failure` is meaningful)
  std::string failure;
  bool periodic = false;  ///< Newton converged
  const char* newton_reason = "";
  int newton_steps = 0;
  double residual = inf, period = 0.0, step_length = 0.0, heading_change = 0.0;
  std::vector<std::complex<double>> multipliers;  ///< by decreasing modulus
  bool stable = false;
  std::array<double, 15> max_abs_torque{};
  double max_joint_torque = 0.0, motor_limit_ratio = 0.0;
  std::array<double, 3> min_normal_force{}, max_friction_ratio{};  ///< per foot
  double min_normal_force_all = 0.0, max_friction_ratio_all = 0.0;
  double joint_limit_margin = 0.0, velocity_limit_ratio = 0.0;
  double energy_per_step = 0.0, actuator_positive_work = 0.0, weight = 0.0;
  bool in_place = true;
  double cost_of_transport = inf;
  std::array<double, 15> section_q{}, section_qd{};
  double touchdown_pitch = 0.0, touchdown_pitch_rate_before = 0.0, touchdown_pitch_rate_after = 0.0;
  std::vector<GaitEvent> events;
  std::vector<GaitSample> samples;
  // the travelling gait (cycle_steps 3): period and multipliers are the three-step orbit's, the feasibility
  // numbers over its three steps (each in its own labelling: leg C kicks), the samples and events one after
  // the other
  int cycle_steps = 1;
  std::array<double, 2> cycle_translation{};           ///< the platform's move over the cycle, first step's frame, m
  double cycle_heading_change = 0.0;                   ///< rad
  std::vector<std::array<double, 2>> landing_offsets;  ///< each step's (step, step_side), m
  std::vector<double> step_periods;                    ///< s
  std::vector<std::size_t> step_first_sample;          ///< where each step's samples start in `samples`
};

/// Finds the gait and measures it (throws nothing: a failed search is found = false or periodic = false).
GaitReport compute_gait_report(const GaitRequest& req);

/// --travel and --travel-direction, read and checked (gait and walk): the advance a step in (0, 0.05] m,
/// the direction in [-4, 4] rad; a UsageError that names the option otherwise.
struct TravelArguments {
  double step_length = 0.0;
  double direction = 0.0;
};
TravelArguments parse_travel(const std::string& travel, const std::string& direction);

/// --jacobian, read and checked: "variational" (the variational equations, the default) or "differences"
/// (central differences of the return map); a UsageError that names the option otherwise.
gait::GaitJacobian parse_jacobian(const std::string& text);

/// The command's JSON: exactly periodic, residual, period_s, step_length_m, heading_change_rad,
/// floquet_multipliers, stable, max_abs_torque_Nm, motor_limit_ratio, min_normal_force_N, max_friction_ratio,
/// energy_per_step_J, cost_of_transport (null: the gait steps in place), section_state, events; and travel
/// ({cycle_steps, cycle_translation_m, cycle_heading_change_rad, landing_offsets_m, step_periods_s}) for the
/// travelling gait.
nlohmann::ordered_json gait_json(const GaitReport& r);

/// The readable summary.
std::string gait_summary(const GaitReport& r);

/// Writes DIR/PREFIX.csv (one row a sample: t, mode, q, q̇, τ, λ_n and friction ratio of each foot) and the
/// plots DIR/PREFIX_tilt.png (the orbit in the (tilt, tilt rate) plane with the section), PREFIX_torques.png
/// (|τ| of each joint against Table 3.10's motor) and PREFIX_feet.png (normal forces and friction ratios), all
/// or none (OutputSet). Returns the paths, CSV first.
std::vector<std::string> write_gait_files(const GaitReport& r, const std::string& dir, const std::string& prefix);

}  // namespace tripodyn::cli
