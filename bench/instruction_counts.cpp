// Calls one emitted function (or runtime algorithm) `calls` times, for
// valgrind --tool=callgrind: instruction counts and simulated cache misses,
// unlike times, do not depend on what else the machine is doing. Driven by
// bench/instruction-counts.sh.
//   instruction_counts <model> <function>[+trig] <calls>
//   instruction_counts --list
// "<function>+trig" computes the sines and cosines inside the measured call;
// plain "<function>" gets them precomputed.

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "bench_workspace.hpp"
#include "leg3.hpp"
#include "tripod12.hpp"
#include "tripod15.hpp"

namespace {

using namespace tripodyn;
using bench::Workspace;

// noinline: the callgrind toggle names it
template <class M>
__attribute__((noinline)) void measured_call(int fn, bool with_trig, Workspace<M>& w) {
  if (fn == -1) {  // trig alone
    M::trig(w.q.data(), w.trig_out);
  } else if (fn == -2) {
    bench::runtime_forward_dynamics<M>(w);
  } else if (fn == -4) {
    bench::runtime_linearized_forward_dynamics<M>(w);
  } else if (fn == -5) {
    bench::runtime_factorization<M>(w);
  } else if (fn == -6) {
    bench::runtime_solve<M>(w);
  } else if (with_trig) {
    M::trig(w.q.data(), w.trig_out);
    bench::Emitted<M>::all[fn].fn(w, w.trig_out);
  } else {
    bench::Emitted<M>::all[fn].fn(w, w.trig);
  }
}

template <class M>
int run(std::string name, long calls) {
  const bool with_trig = name.size() > 5 && name.substr(name.size() - 5) == "+trig";
  if (with_trig) name.resize(name.size() - 5);
  int fn = name == "trig"                          ? -1
           : name == "forward_dynamics"            ? -2
           : name == "linearized_forward_dynamics" ? -4
           : name == "ltdl_factorization"          ? -5
           : name == "ltdl_solve"                  ? -6
                                                   : -3;
  for (int i = 0; fn == -3 && i < static_cast<int>(std::size(bench::Emitted<M>::all)); ++i)
    if (name == bench::Emitted<M>::all[i].name) fn = i;
  if (fn == -3) {
    std::fprintf(stderr, "unknown function %s\n", name.c_str());
    return 2;
  }
  auto& w = bench::workspace<M>();
  for (long i = 0; i < calls; ++i) measured_call<M>(fn, with_trig, w);
  return w.out[0] > 1e300 ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && !std::strcmp(argv[1], "--list")) {
    std::printf("trig\n");
    for (const auto& e : bench::Emitted<models::leg3>::all) std::printf("%s\n%s+trig\n", e.name, e.name);
    std::printf("forward_dynamics\nlinearized_forward_dynamics\nltdl_factorization\nltdl_solve\n");
    return 0;
  }
  if (argc != 4) {
    std::fprintf(stderr, "usage: instruction_counts <leg3|tripod15|tripod12> <function>[+trig] <calls> | --list\n");
    return 2;
  }
  const long calls = std::atol(argv[3]);
  if (!std::strcmp(argv[1], "leg3")) return run<models::leg3>(argv[2], calls);
  if (!std::strcmp(argv[1], "tripod15")) return run<models::tripod15>(argv[2], calls);
  if (!std::strcmp(argv[1], "tripod12")) return run<models::tripod12>(argv[2], calls);
  std::fprintf(stderr, "unknown model %s\n", argv[1]);
  return 2;
}
