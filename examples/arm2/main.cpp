// The README's tour as a program: a model of your own, generated at build
// time by tripodyn_add_model() into the build folder, used directly and
// through the runtime's forward dynamics.

#include <cstdio>

#include "arm2.hpp"
#include "tripodyn/forward_dynamics.hpp"

int main() {
  using M = tripodyn::models::arm2;
  M::Params p;
  p.l1 = 0.55;  // a runtime parameter: no regeneration needed
  const M::Constants k = M::constants(p);  // once per parameter change, not per call
  const tripodyn::Vector<M> q(0.3, -0.6), qd(0.5, 0.1), qdd(0.0, 0.0);
  M::Trig t;
  M::trig(q.data(), t);
  tripodyn::Vector<M> tau;
  M::inverse_dynamics(t, q.data(), qd.data(), qdd.data(), k, tau.data());
  std::printf("tau to hold qdd = 0: [%.6f, %.6f]\n", tau[0], tau[1]);

  tripodyn::Data<M> data(p);  // the runtime's workspace: parameters, constants, D, its factorisation, ...
  const auto status = tripodyn::forward_dynamics<M>(data, q, qd, tau);
  std::printf("forward dynamics of that tau: qdd = [%.3e, %.3e] (%s)\n", data.qdd[0], data.qdd[1],
              status.ok() ? "ok" : "singular");
  return status.ok() ? 0 : 1;
}
