#pragma once
// Counts every allocation of the executable that includes this header: it
// replaces the global operator new and delete (all the forms a program may
// call), so include it in exactly one source file of a test executable.
// A test reads allocation_count() before and after the code that must not
// allocate.

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace tripodyn::testing {
inline std::atomic<long> g_allocations{0};
inline long allocation_count() { return g_allocations.load(); }
}  // namespace tripodyn::testing

namespace tripodyn::testing::allocation_detail {
// Out of line, so that the compiler does not pair new with free.
[[gnu::noinline]] inline void* counted_alloc(std::size_t n, std::size_t align = 0) noexcept {
  ++g_allocations;
  if (align <= alignof(std::max_align_t)) return std::malloc(n ? n : 1);
  return std::aligned_alloc(align, (n + align - 1) / align * align);
}
[[gnu::noinline]] inline void counted_free(void* p) noexcept { std::free(p); }
inline void* checked(void* p) {
  if (!p) throw std::bad_alloc();
  return p;
}
}  // namespace tripodyn::testing::allocation_detail

namespace counting = tripodyn::testing::allocation_detail;

void* operator new(std::size_t n) { return counting::checked(counting::counted_alloc(n)); }
void* operator new[](std::size_t n) { return counting::checked(counting::counted_alloc(n)); }
void* operator new(std::size_t n, std::align_val_t a) {
  return counting::checked(counting::counted_alloc(n, static_cast<std::size_t>(a)));
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return counting::checked(counting::counted_alloc(n, static_cast<std::size_t>(a)));
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return counting::counted_alloc(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return counting::counted_alloc(n); }
void operator delete(void* p) noexcept { counting::counted_free(p); }
void operator delete[](void* p) noexcept { counting::counted_free(p); }
void operator delete(void* p, std::size_t) noexcept { counting::counted_free(p); }
void operator delete[](void* p, std::size_t) noexcept { counting::counted_free(p); }
void operator delete(void* p, std::align_val_t) noexcept { counting::counted_free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { counting::counted_free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { counting::counted_free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { counting::counted_free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { counting::counted_free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { counting::counted_free(p); }
