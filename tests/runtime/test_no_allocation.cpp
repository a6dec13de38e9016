// The hot paths allocate nothing: the global operator new is replaced by a
// counting one (this executable only), and every algorithm is run between
// two reads of the counter.
#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <new>

#include "allocation_counter.hpp"
#include "runtime_test_helpers.hpp"
#include "tripodyn/constrained_dynamics.hpp"
#include "tripodyn/energy.hpp"
#include "tripodyn/forward_dynamics.hpp"
#include "tripodyn/impact.hpp"
#include "tripodyn/simulate.hpp"

namespace test_no_allocation {

using namespace tripodyn;
using namespace tripodyn::testing;
using T12 = telescopic_tripod12;
using P2 = closed_form_pendulum2;

TEST_CASE("the counter sees allocations", "[noalloc]") {
  const long before = g_allocations;
  auto* v = new std::vector<int>(100);
  delete v;
  CHECK(g_allocations - before >= 2);
}

TEST_CASE("Data<M>, its compute steps and every algorithm allocate nothing", "[noalloc]") {
  StateSampler<T12> s(3);
  const Vector<T12> q = s.q(), qd = s.qd(), tau = s.qd(), q2 = s.q();
  ImpactOptions opt;
  opt.restitution = 0.3;
  const long before = g_allocations;
  Data<T12> data;  // construction included: the workspace lives in the object
  T12::Params p{};
  p.M *= 1.5;
  data.set_params(p);
  compute_trig(data, q);
  compute_mass_matrix(data, q);
  bool ok = factorize_mass_matrix(data, q).ok();
  compute_contact_jacobians(data, q);
  ok &= forward_dynamics<T12>(data, q, qd, tau).ok();
  ok &= constrained_dynamics<T12>(data, q, qd, tau, ContactSet<T12>::of({0, 2})).ok();
  ok &= constrained_dynamics<T12>(data, q, qd, tau, ContactSet<T12>::all()).ok();
  ok &= impact_map<T12>(data, q, qd, ContactSet<T12>::all(), 0.0).ok();
  ok &= resolve_impact<T12>(data, q, qd, ContactSet<T12>::all(), opt).ok();
  ok &= std::isfinite(mechanical_energy<T12>(data, q2, qd));
  ok &= resolve_impact<T12>(data, q2, qd, ContactSet<T12>::all(), opt).ok();  // a new q: everything recomputed
  const long after = g_allocations;
  CHECK(ok);
  CHECK(after - before == 0);
}

TEST_CASE("simulate allocates nothing, including singularity detection", "[noalloc]") {
  double sum = 0.0;
  const auto obs = [&](double, const Vector<P2>&, const Vector<P2>&, double E) { sum += E; };
  Data<P2> data;
  for (Integrator i : {Integrator::euler, Integrator::rk4, Integrator::dopri5}) {
    SimulationOptions o;
    o.integrator = i;
    const long before = g_allocations;
    const auto r1 = simulate<P2>(data, Vector<P2>(1.0, 0.5), Vector<P2>(0.0, 2.0), Vector<P2>::Zero(), 0.0, 1.0, obs, o);
    const auto r2 = simulate<P2>(data, Vector<P2>(1.0, 0.0), Vector<P2>::Zero(), Vector<P2>::Zero(), 0.0, 1.0, obs, o);
    const long after = g_allocations;
    CHECK(r1.ok());
    CHECK(r2.status == Status::singular_mass_matrix);
    CHECK(after - before == 0);
  }
  CHECK(sum != 0.0);
}

}  // namespace test_no_allocation
