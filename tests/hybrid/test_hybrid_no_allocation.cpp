// A whole hybrid run allocates nothing: the global operator new of this
// executable counts, and a drop-and-land of tripod15 (flight, touchdown,
// impact, stance) and a bouncing ball run between two reads of the counter.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#include "ball.hpp"
#include "tripod15_scenes.hpp"

namespace {
std::atomic<long> g_allocations{0};
[[gnu::noinline]] void* counted_alloc(std::size_t n, std::size_t align = 0) noexcept {
  ++g_allocations;
  if (align <= alignof(std::max_align_t)) return std::malloc(n ? n : 1);
  return std::aligned_alloc(align, (n + align - 1) / align * align);
}
// Out of line, so that the compiler does not pair new with free.
[[gnu::noinline]] void counted_free(void* p) noexcept { std::free(p); }
void* checked(void* p) {
  if (!p) throw std::bad_alloc();
  return p;
}
}  // namespace

void* operator new(std::size_t n) { return checked(counted_alloc(n)); }
void* operator new[](std::size_t n) { return checked(counted_alloc(n)); }
void* operator new(std::size_t n, std::align_val_t a) { return checked(counted_alloc(n, static_cast<std::size_t>(a))); }
void* operator new[](std::size_t n, std::align_val_t a) {
  return checked(counted_alloc(n, static_cast<std::size_t>(a)));
}
void operator delete(void* p) noexcept { counted_free(p); }
void operator delete[](void* p) noexcept { counted_free(p); }
void operator delete(void* p, std::size_t) noexcept { counted_free(p); }
void operator delete[](void* p, std::size_t) noexcept { counted_free(p); }
void operator delete(void* p, std::align_val_t) noexcept { counted_free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { counted_free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { counted_free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { counted_free(p); }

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
