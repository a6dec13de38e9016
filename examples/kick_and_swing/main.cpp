// One kick-and-swing step of tripod15 (thesis §3.2) in the hybrid simulator:
// three-leg stance, the kick, lift-off of foot C, two-leg stance with the
// tilt passive and leg C on a virtual constraint of it, touchdown, impact,
// three-leg stance (tripodyn/gait/kick_and_swing_step.hpp). Prints the event
// log and the tilt.
#include <cstdio>

#include "tripod15_gait.hpp"
#include "tripodyn/tripodyn.hpp"

int main() {
  using M = tripodyn::models::tripod15;
  using Vec = tripodyn::Vector<M>;
  using Mode = tripodyn::Mode<M>;
  using tripodyn::gait::pitch;
  tripodyn::gait::StepController<M> control;
  tripodyn::Data<M> data;
  tripodyn::HybridOptions<M> opt;
  opt.dt = 0.01;
  opt.height_coordinate = 2;
  opt.min_height = 0.3;
  const auto print = [](double t, const Vec& q, const Vec&, Mode mode) {
    std::printf("t = %.3f s  tilt %+.4f rad  platform z %.4f m  feet %s\n", t, q(pitch), q(2), mode.to_string().c_str());
  };
  const auto r = tripodyn::simulate_hybrid(data, tripodyn::gait::posture<M>({}), Vec::Zero(), Mode::all(), control, 0.0, 0.6, print, opt);
  std::printf("\nevents:\n");
  for (const auto& e : r.events)
    std::printf("  %.9f s  %-9s %-7s %s -> %s  K %.4f -> %.4f J\n", e.t, tripodyn::to_string(e.kind),
                e.foot >= 0 ? M::contact_names[static_cast<std::size_t>(e.foot)] : "-", e.before.to_string().c_str(),
                e.after.to_string().c_str(), e.kinetic_energy_before, e.kinetic_energy_after);
  Vec q_end = r.q;
  std::printf("%s at t = %.3f s; foot C %.4f m from the A-B foot line (stood at %.4f, the constraint lands it at %.4f)\n",
              r.what(), r.t, control.foot_c_from_line(q_end), control.x_stand(), control.x_land());
  return r.ok() ? 0 : 3;
}
