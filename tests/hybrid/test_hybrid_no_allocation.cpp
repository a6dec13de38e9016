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
