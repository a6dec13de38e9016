// The periodic kick-and-swing gait (docs/gait.md; not a thesis figure: the
// gait the thesis' §3.2 and §5 argue for): one step of the orbit in the
// (tilt, tilt rate) plane with the section, the joint torques against
// Table 3.10's motor, the feet's normal forces and friction ratios, for
// tripod15 and for the prototype (models/prototype.urdf's masses and
// lengths on tripod15_rt). The numbers are `tripodyn gait`'s JSON.

#include <fmt/format.h>

#include <cmath>

#include "figures/figure_registry.hpp"
#include "gait_report.hpp"

namespace tripodyn::cli::figures {

// A named namespace (the figures compile as one unity unit).
namespace fig_gait {

FigureOutput gait_figure(const FigureContext& ctx, GaitRequest req, const std::string& prefix) {
  req.step = gait::gait_parameters();
  const GaitReport r = compute_gait_report(req);
  if (!r.found) throw std::runtime_error(fmt::format("no step from the last Newton iterate: {}", r.failure));
  if (!r.periodic) throw std::runtime_error(fmt::format("no fixed point: {}", r.newton_reason));
  FigureOutput o;
  o.files = write_gait_files(r, ctx.out_dir, prefix);
  o.numbers = gait_json(r);
  o.summary = fmt::format("period {:.4f} s, |mu|max {:.3f}, |tau|max {:.2f} N m ({:.1f} x motor), min lambda_n {:.2f} N, "
                          "friction ratio {:.2f}, {:.4f} J a step",
                          r.period, std::abs(r.multipliers.front()), r.max_joint_torque, r.motor_limit_ratio,
                          r.min_normal_force_all, r.max_friction_ratio_all, r.energy_per_step);
  return o;
}

FigureOutput tripod15_gait(const FigureContext& ctx) {
  FigureOutput o = gait_figure(ctx, GaitRequest{}, "gait_tripod15");
  o.motions = {{"tripod15", o.files.front()}};  // the CSV's q1..q15 are tripod15's coordinates (its own links)
  return o;
}

FigureOutput prototype_gait(const FigureContext& ctx) {
  GaitRequest req;
  req.runtime_model = true;
  req.params = prototype_params();
  req.robot = "the prototype (M = 3 kg, links 0.04/0.2/0.2 m)";
  return gait_figure(ctx, req, "gait_prototype");
}

}  // namespace fig_gait

TRIPODYN_FIGURE(fig_gait, {"gait", "periodic kick-and-swing gait of tripod15: orbit, torques vs motors, feet's forces", fig_gait::tripod15_gait});
TRIPODYN_FIGURE(fig_gait_p, {"gaitp", "the gait on the prototype (models/prototype.urdf: 3 kg, 0.2 m links)", fig_gait::prototype_gait});

}  // namespace tripodyn::cli::figures
