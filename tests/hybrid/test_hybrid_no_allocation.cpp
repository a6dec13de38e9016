// A whole hybrid run allocates nothing: the global operator new of this
// executable counts, and a drop-and-land of tripod15 (flight, touchdown,
// impact, stance) and a bouncing ball run between two reads of the counter.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#include "allocation_counter.hpp"
#include "ball.hpp"
#include "tripod15_scenes.hpp"
#include "tripod15_gait.hpp"

namespace test_hybrid_no_allocation {

using namespace tripodyn;
using namespace tripodyn::testing;

TEST_CASE("the allocation counter sees allocations", "[hybrid][noalloc]") {
  const long before = g_allocations;
  auto* v = new std::vector<int>(100);
  delete v;
  CHECK(g_allocations - before >= 2);
}

TEST_CASE("simulate_hybrid allocates nothing", "[hybrid][noalloc]") {
  Data<T15> data;
  const Vector<T15> q0 = tripod15_posture(tripod15_foot_depth + 0.05);
  Data<testing::ball> ball_data;
  HybridOptions<testing::ball> bounce;
  bounce.restitution = 0.7;
  long samples = 0;
  const auto count = [&](double, const auto&, const auto&, auto) { ++samples; };
  const long before = g_allocations;
  const HybridResult<T15> r = simulate_hybrid(data, q0, Vector<T15>::Zero(), Mode<T15>{}, HoldPosture{}, 0.0, 0.3, count);
  const HybridResult<testing::ball> b = simulate_hybrid(ball_data, Vector<testing::ball>(0, 0, 0.2),
                                                        Vector<testing::ball>::Zero(), Mode<testing::ball>{},
                                                        ZeroTorque<testing::ball>{}, 0.0, 3.0, count, bounce);
  const long allocations = g_allocations - before;
  CHECK(allocations == 0);
  CHECK(r.ok());
  CHECK(r.events.size() >= 1);
  CHECK(b.status == Status::zeno_sequence);
  CHECK(samples > 300);
}

TEST_CASE("a step of the friction gait allocates nothing (its controller with the static torques and the "
          "distributed forces, and the simulator)", "[hybrid][noalloc]") {
  using gait::StepController;
  Data<T15> data;
  Vector<T15> q, qd;
  gait::SectionCoordinates s = gait::rest_section<T15>();
  REQUIRE(gait::section_lift<T15>(s, q, qd, data));
  StepController<T15> control(gait::friction_gait_parameters());
  control.settle_from(q);
  const HybridOptions<T15> opt = gait::step_options<T15>(typename T15::Params{});
  const long before = g_allocations;
  const HybridResult<T15> r = simulate_hybrid(data, q, qd, Mode<T15>::all(), control, 0.0, 0.6, NoHybridObserver{}, opt);
  const long allocations = g_allocations - before;
  CHECK(allocations == 0);
  REQUIRE(r.events.size() >= 2);  // the lift-off and the touchdown of foot C
  CHECK(r.events[0].kind == EventKind::lift_off);
  CHECK(r.events[1].kind == EventKind::touchdown);
}

TEST_CASE("DP of a gait step by the variational equations allocates nothing (the run, the tangent's integration, "
          "the saltations, the impact's derivative)", "[hybrid][noalloc]") {
  gait::SectionCoordinates s = gait::rest_section<T15>();
  for (int k = 0; k < 2; ++k) s = gait::gait_step<T15>(s).next;  // a start the step lifts off from and lands
  const long before = g_allocations;
  const gait::GaitStepJacobian j = gait::gait_step_jacobian<T15>(s);
  const long allocations = g_allocations - before;
  CHECK(allocations == 0);
  CHECK(j.ok);
  CHECK(j.rhs_evaluations > 100);
}

}  // namespace test_hybrid_no_allocation
