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

/// The runtime's steps measured by name, beside the emitted functions of
/// bench::Emitted<M>::all ("trig" alone is one of them).
template <class M>
struct RuntimeSteps {
  using Step = void (*)(Workspace<M>&);
  struct Entry {
    const char* name;
    Step step;
  };
  static void trig(Workspace<M>& w) { M::trig(w.q.data(), w.trig_out); }
  static constexpr Entry all[] = {{"trig", trig},
                                  {"forward_dynamics", bench::runtime_forward_dynamics<M>},
                                  {"linearized_forward_dynamics", bench::runtime_linearized_forward_dynamics<M>},
                                  {"ltdl_factorization", bench::runtime_factorization<M>},
                                  {"ltdl_solve", bench::runtime_solve<M>}};
};

/// One measured call: a runtime step, or an emitted function with the sines
/// and cosines computed in the call (with_trig) or precomputed.
template <class M>
struct Call {
  typename RuntimeSteps<M>::Step step = nullptr;
  typename bench::Emitted<M>::Fn emitted = nullptr;
  bool with_trig = false;
};

// noinline: the callgrind toggle names it
template <class M>
__attribute__((noinline)) void measured_call(const Call<M>& call, Workspace<M>& w) {
  if (call.step) {
    call.step(w);
  } else if (call.with_trig) {
    M::trig(w.q.data(), w.trig_out);
    call.emitted(w, w.trig_out);
  } else {
    call.emitted(w, w.trig);
  }
}

/// The call named `name` ("<function>" or "<function>+trig"); false if none.
template <class M>
bool find_call(std::string name, Call<M>& call) {
  for (const auto& e : RuntimeSteps<M>::all)
    if (name == e.name) {
      call.step = e.step;
      return true;
    }
  call.with_trig = name.size() > 5 && name.substr(name.size() - 5) == "+trig";
  if (call.with_trig) name.resize(name.size() - 5);
  for (const auto& e : bench::Emitted<M>::all)
    if (name == e.name) {
      call.emitted = e.fn;
      return true;
    }
  return false;
}

template <class M>
int run(const std::string& name, long calls) {
  Call<M> call;
  if (!find_call(name, call)) {
    std::fprintf(stderr, "unknown function %s\n", name.c_str());
    return 2;
  }
  auto& w = bench::workspace<M>();
  for (long i = 0; i < calls; ++i) measured_call<M>(call, w);
  return w.out[0] > 1e300 ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && !std::strcmp(argv[1], "--list")) {
    for (const auto& e : RuntimeSteps<models::leg3>::all) std::printf("%s\n", e.name);
    for (const auto& e : bench::Emitted<models::leg3>::all) std::printf("%s\n%s+trig\n", e.name, e.name);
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
