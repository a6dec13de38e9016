// ns per call of the emitted functions and of the runtime algorithms built
// on them, beside Orocos KDL on the same robots (names "<model>/<quantity>/<impl>").

#include <benchmark/benchmark.h>

#include <random>

#include "kdl_peer.hpp"
#include "leg3.hpp"
#include "tripod12.hpp"
#include "tripod15.hpp"
#include "tripodyn/contacts.hpp"
#include "tripodyn/forward_dynamics.hpp"
#include "tripodyn/impact.hpp"

namespace {

using namespace tripodyn;

template <class M>
struct Inputs {
  Vector<M> q, qd, qdd, tau;
  explicit Inputs(unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-0.8, 0.8);
    for (int i = 0; i < M::nq; ++i) {
      q[i] = u(rng);
      qd[i] = u(rng);
      qdd[i] = u(rng);
      tau[i] = u(rng);
    }
    if constexpr (std::is_same_v<M, models::tripod12>) q[1] = 0.7;  // away from the foot-angle singularity
  }
};

// ---- emitted ------------------------------------------------------------
// Every emitted function gets the same loop: precomputed Trig (shared by all
// functions at one q, timed on its own as "trig"), output kept alive.
template <class M, class Out, class Call>
void emitted_loop(benchmark::State& st, Call call) {
  const Inputs<M> in(1);
  const typename M::Params p;
  typename M::Trig t;
  M::trig(in.q.data(), t);
  Out out;
  for (auto _ : st) {
    call(in, t, p, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
}
template <class M>
void mass_matrix(benchmark::State& st) {
  emitted_loop<M, Matrix<M>>(st, [](const Inputs<M>& in, const auto& t, const auto& p, double* D) {
    M::mass_matrix(t, in.q.data(), p, D);
  });
}
template <class M>
void coriolis_vector(benchmark::State& st) {
  emitted_loop<M, Vector<M>>(st, [](const Inputs<M>& in, const auto& t, const auto& p, double* out) {
    M::coriolis_vector(t, in.q.data(), in.qd.data(), p, out);
  });
}
template <class M>
void gravity(benchmark::State& st) {
  emitted_loop<M, Vector<M>>(st, [](const Inputs<M>& in, const auto& t, const auto& p, double* out) {
    M::gravity(t, in.q.data(), p, out);
  });
}
template <class M>
void inverse_dynamics(benchmark::State& st) {
  emitted_loop<M, Vector<M>>(st, [](const Inputs<M>& in, const auto& t, const auto& p, double* out) {
    M::inverse_dynamics(t, in.q.data(), in.qd.data(), in.qdd.data(), p, out);
  });
}
template <class M>
void forward_dynamics(benchmark::State& st) {
  const Inputs<M> in(1);
  const typename M::Params p;
  ForwardDynamicsData<M> data;
  for (auto _ : st) {
    tripodyn::forward_dynamics<M>(p, in.q, in.qd, in.tau, data);
    benchmark::DoNotOptimize(data.qdd.data());
    benchmark::ClobberMemory();
  }
}
template <class M>
void contact_jacobians(benchmark::State& st) {
  const Inputs<M> in(1);
  const typename M::Params p;
  Eigen::Matrix<double, 3, M::nq> J;
  for (auto _ : st) {
    typename M::Trig t;
    M::trig(in.q.data(), t);
    for (int k = 0; k < M::n_contacts; ++k) {
      M::contact_jacobian(k, t, in.q.data(), p, J.data());
      benchmark::DoNotOptimize(J.data());
    }
    benchmark::ClobberMemory();
  }
}
template <class M>
void impact_map(benchmark::State& st) {
  const Inputs<M> in(1);
  const typename M::Params p;
  ImpactData<M> data;
  const auto S = ContactSet<M>::all();
  for (auto _ : st) {
    tripodyn::impact_map<M>(p, in.q, in.qd, S, 0.0, data);
    benchmark::DoNotOptimize(data.qd_plus.data());
    benchmark::ClobberMemory();
  }
}

template <class M>
void trig(benchmark::State& st) {
  const Inputs<M> in(1);
  typename M::Trig t;
  for (auto _ : st) {
    M::trig(in.q.data(), t);
    benchmark::DoNotOptimize(t.s.data());
    benchmark::DoNotOptimize(t.c.data());
    benchmark::ClobberMemory();
  }
}

// ---- KDL ----------------------------------------------------------------
template <class M, class Peer>
Peer make_peer() {
  if constexpr (std::is_same_v<M, models::leg3>) {
    return Peer();
  } else if constexpr (std::is_same_v<M, models::tripod15>) {
    return kdl_peer::TreePeer::tripod15();
  } else {
    return kdl_peer::TreePeer::tripod12();
  }
}
// One loop for every KDL quantity, as for the emitted ones.
template <class M, class Peer, class Out, class Call>
void kdl_loop(benchmark::State& st, Call call) {
  const Inputs<M> in(1);
  Peer peer = make_peer<M, Peer>();
  Out out;
  for (auto _ : st) {
    call(peer, in, out.data());
    benchmark::DoNotOptimize(out.data());
  }
}
template <class M, class Peer>
void kdl_mass_matrix(benchmark::State& st) {
  kdl_loop<M, Peer, Matrix<M>>(st, [](Peer& k, const Inputs<M>& in, double* D) { k.mass_matrix(in.q.data(), D); });
}
template <class M, class Peer>
void kdl_coriolis_vector(benchmark::State& st) {
  kdl_loop<M, Peer, Vector<M>>(st, [](Peer& k, const Inputs<M>& in, double* out) {
    k.coriolis_vector(in.q.data(), in.qd.data(), out);
  });
}
template <class M, class Peer>
void kdl_gravity(benchmark::State& st) {
  kdl_loop<M, Peer, Vector<M>>(st, [](Peer& k, const Inputs<M>& in, double* out) { k.gravity(in.q.data(), out); });
}
template <class M, class Peer>
void kdl_inverse_dynamics(benchmark::State& st) {
  kdl_loop<M, Peer, Vector<M>>(st, [](Peer& k, const Inputs<M>& in, double* out) {
    k.inverse_dynamics(in.q.data(), in.qd.data(), in.qdd.data(), out);
  });
}
template <class M, class Peer>
void kdl_forward_dynamics(benchmark::State& st) {
  kdl_loop<M, Peer, Vector<M>>(st, [](Peer& k, const Inputs<M>& in, double* out) {
    k.forward_dynamics(in.q.data(), in.qd.data(), in.tau.data(), out);
  });
}

#define TRIPODYN_BENCH_MODEL(M, label, Peer)                                                          \
  BENCHMARK(trig<models::M>)->Name(label "/trig (sin, cos of q)/emitted");                             \
  BENCHMARK(mass_matrix<models::M>)->Name(label "/mass_matrix/emitted");                               \
  BENCHMARK(coriolis_vector<models::M>)->Name(label "/coriolis_vector/emitted");                       \
  BENCHMARK(gravity<models::M>)->Name(label "/gravity/emitted");                                       \
  BENCHMARK(inverse_dynamics<models::M>)->Name(label "/inverse_dynamics/emitted");                     \
  BENCHMARK(forward_dynamics<models::M>)->Name(label "/forward_dynamics/emitted");                     \
  BENCHMARK(contact_jacobians<models::M>)->Name(label "/contact_jacobians/emitted");                   \
  BENCHMARK(impact_map<models::M>)->Name(label "/impact_map_all_feet/emitted");                         \
  BENCHMARK(kdl_mass_matrix<models::M, Peer>)->Name(label "/mass_matrix/kdl");                         \
  BENCHMARK(kdl_coriolis_vector<models::M, Peer>)->Name(label "/coriolis_vector/kdl");                 \
  BENCHMARK(kdl_gravity<models::M, Peer>)->Name(label "/gravity/kdl");                                 \
  BENCHMARK(kdl_inverse_dynamics<models::M, Peer>)->Name(label "/inverse_dynamics/kdl");               \
  BENCHMARK(kdl_forward_dynamics<models::M, Peer>)->Name(label "/forward_dynamics/kdl");

TRIPODYN_BENCH_MODEL(leg3, "leg3", kdl_peer::Leg3Peer)
TRIPODYN_BENCH_MODEL(tripod15, "tripod15", kdl_peer::TreePeer)
TRIPODYN_BENCH_MODEL(tripod12, "tripod12", kdl_peer::TreePeer)

}  // namespace
