// The README's tour as a program: a model of your own, generated at build
// time by tripodyn_add_model() into the build folder, used through the
// runtime's algorithms on one Data<M>, and directly (the emitted statics,
// the low level). With a file name, it also writes the viewer page of the
// arm swinging down from that state for 2 s (one self-contained HTML file).

#include <cstdio>
#include <vector>

#include "arm2.hpp"
#include "tripodyn/tripodyn.hpp"
#include "tripodyn/viewer/model_page.hpp"

int main(int argc, char** argv) {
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

  if (argc > 1) {  // the viewer page: poses by the generated frame_transforms, per sample (tripodyn/viewer/model_page.hpp)
    std::vector<double> times;
    std::vector<tripodyn::Vector<M>> qs;
    tripodyn::SimulationOptions opt;
    opt.dt = 0.01;
    const auto keep = [&](double t, const tripodyn::Vector<M>& x, const tripodyn::Vector<M>&, double) {
      times.push_back(t);
      qs.push_back(x);
    };
    tripodyn::simulate<M>(data, q, qd, tripodyn::Vector<M>::Zero(), 0.0, 2.0, keep, opt);
    try {
      tripodyn::viewer::write_page<M>(argv[1], p, times, qs);
    } catch (const tripodyn::viewer::ViewerError& e) {  // no three.js, no such folder
      std::fprintf(stderr, "%s\n", e.what());
      return 1;
    }
    std::printf("wrote %s (%zu rows)\n", argv[1], times.size());
  }
  return fd.ok() && tau_raw == tau ? 0 : 1;
}
