#pragma once
/// @file thesis_tilt_origin.hpp
/// Where the thesis' φ0 = 0 lies in semisimple's coordinates. The thesis
/// measures the tilt from the platform centre straight above the A-B foot
/// line (its eq. 3.105 has −M g l0 sin φ0); the model's φ0 = 0 has the
/// platform level. The platform centre is above the line at the
/// equilibrium tilt of the platform alone (knee masses 0), found from the
/// generated gravity row, so every semisimple tilt can also be given as
/// φ0 − thesis_tilt_origin().

#include "phase_report.hpp"
#include "semisimple.hpp"

namespace tripodyn::cli::figures {

inline double thesis_tilt_origin() {
  using M = tripodyn::models::semisimple;
  M::Params p{};
  p.mk = 0.0;
  Vector<M> q;
  q << 0.0, 0.0, M_PI / 6;
  const analysis::ReducedDynamics<M> rd(p, analysis::VirtualConstraint<M>::frozen(0, q));
  return analysis::find_equilibria(rd, -M_PI / 2, M_PI / 2).equilibria.at(0).s;
}

}  // namespace tripodyn::cli::figures
