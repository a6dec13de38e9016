// Calls one emitted function (or runtime algorithm) `calls` times, for
// valgrind --tool=callgrind: instruction counts, unlike times, do not depend
// on what else the machine is doing. Driven by bench/instruction-counts.sh.
//   instruction_counts <model> <function> <calls>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>

#include "leg3.hpp"
#include "tripod12.hpp"
#include "tripod15.hpp"
#include "tripodyn/forward_dynamics.hpp"

namespace {

enum class Fn { trig, mass_matrix, coriolis_vector, gravity, inverse_dynamics, forward_dynamics };

// noinline wrapper: the callgrind toggle names it; the switch costs a few instructions
template <class M>
__attribute__((noinline)) void measured_call(Fn fn, const tripodyn::Vector<M>& q, const tripodyn::Vector<M>& qd,
                                             const typename M::Trig& t, const typename M::Params& p,
                                             tripodyn::ForwardDynamicsData<M>& fd, double* out) {
  switch (fn) {
    case Fn::trig: {
      typename M::Trig t2;
      M::trig(q.data(), t2);
      out[0] = t2.s[0];
      break;
    }
    case Fn::mass_matrix: M::mass_matrix(t, q.data(), p, out); break;
    case Fn::coriolis_vector: M::coriolis_vector(t, q.data(), qd.data(), p, out); break;
    case Fn::gravity: M::gravity(t, q.data(), p, out); break;
    case Fn::inverse_dynamics: M::inverse_dynamics(t, q.data(), qd.data(), qd.data(), p, out); break;
    case Fn::forward_dynamics: tripodyn::forward_dynamics<M>(p, q, qd, qd, fd); break;
  }
}

Fn parse_function(const char* fn) {
  const char* names[] = {"trig", "mass_matrix", "coriolis_vector", "gravity", "inverse_dynamics", "forward_dynamics"};
  for (int i = 0; i < 6; ++i)
    if (!std::strcmp(fn, names[i])) return static_cast<Fn>(i);
  std::fprintf(stderr, "unknown function %s\n", fn);
  std::exit(2);
}

template <class M>
int run(const char* name, long calls) {
  const Fn fn = parse_function(name);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  tripodyn::Vector<M> q, qd;
  for (int i = 0; i < M::nq; ++i) {
    q[i] = u(rng);
    qd[i] = u(rng);
  }
  if constexpr (std::is_same_v<M, tripodyn::models::tripod12>) q[1] = 0.7;
  typename M::Trig t;
  M::trig(q.data(), t);
  const typename M::Params p;
  tripodyn::ForwardDynamicsData<M> fd;
  static double out[M::nq * M::nq];
  for (long i = 0; i < calls; ++i) measured_call<M>(fn, q, qd, t, p, fd, out);
  return out[0] > 1e300 ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: instruction_counts <leg3|tripod15|tripod12> <function> <calls>\n");
    return 2;
  }
  const long calls = std::atol(argv[3]);
  if (!std::strcmp(argv[1], "leg3")) return run<tripodyn::models::leg3>(argv[2], calls);
  if (!std::strcmp(argv[1], "tripod15")) return run<tripodyn::models::tripod15>(argv[2], calls);
  if (!std::strcmp(argv[1], "tripod12")) return run<tripodyn::models::tripod12>(argv[2], calls);
  std::fprintf(stderr, "unknown model %s\n", argv[1]);
  return 2;
}
