// The README's tour as a program: a model of your own, generated at build
// time by tripodyn_add_model() into the build folder, used through the
// runtime's algorithms on one Data<M>, and directly (the emitted statics,
// the low level).

#include <cstdio>

#include "arm2.hpp"
#include "tripodyn/tripodyn.hpp"

int main() {
  using M = tripodyn::models::arm2;
  M::Params p;
  p.l1 = 0.55;  // a runtime parameter: no regeneration needed
  tripodyn::Data<M> data(p);  // parameters, their constants, the sines and cosines, D, its factorisation, ...
  const tripodyn::Vector<M> q(0.3, -0.6), qd(0.5, 0.1), qdd(0.0, 0.0);
  const tripodyn::Vector<M> tau = tripodyn::inverse_dynamics(data, q, qd, qdd);  // into data.tau
  std::printf("tau to hold qdd = 0: [%.6f, %.6f]\n", tau[0], tau[1]);

  const tripodyn::Outcome fd = tripodyn::forward_dynamics(data, q, qd, tau);  // into data.qdd, same q: same sines
  std::printf("forward dynamics of that tau: qdd = [%.3e, %.3e] (%s)\n", data.qdd[0], data.qdd[1], fd.what());
  const tripodyn::Matrix<M>& D = tripodyn::mass_matrix(data, q);  // into data.D
  std::printf("D = [%.6f %.6f; %.6f %.6f]\n", D(0, 0), D(0, 1), D(1, 0), D(1, 1));

  // The low level: the emitted statics, raw arrays, and sines and cosines
  // that the caller keeps in step with q.
  const M::Constants k = M::constants(p);  // once per parameter change, not per call
  M::Trig t;
  M::trig(q.data(), t);
  tripodyn::Vector<M> tau_raw;
  M::inverse_dynamics(t, q.data(), qd.data(), qdd.data(), k, tau_raw.data());
  std::printf("the same tau from M::inverse_dynamics: %s\n", tau_raw == tau ? "yes" : "no");
  return fd.ok() && tau_raw == tau ? 0 : 1;
}
