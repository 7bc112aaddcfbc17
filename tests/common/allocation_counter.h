#pragma once
// Counts heap allocations while armed, for the no-allocation-per-tick tests: replaces the
// global operator new and delete, so include it in ONE source file of a test executable.
//
//   mexi::testing::CountAllocations counting;   // armed until destroyed or Stop()
//   tower.Tick(...);
//   EXPECT_EQ(counting.Stop(), 0);

#include <atomic>
#include <cstdlib>
#include <new>

// gcc cannot see that the replaced new and delete pair malloc with free
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace mexi::testing::detail {
inline std::atomic<bool> g_armed{false};
inline std::atomic<long> g_allocations{0};
}  // namespace mexi::testing::detail

void* operator new(std::size_t size) {
  namespace d = mexi::testing::detail;
  if (d::g_armed.load(std::memory_order_relaxed)) d::g_allocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
// the nothrow forms too: a library's nothrow new (libstdc++'s temporary buffers) must come from
// malloc when the replaced delete frees it
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  namespace d = mexi::testing::detail;
  if (d::g_armed.load(std::memory_order_relaxed)) d::g_allocations.fetch_add(1);
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace mexi::testing {

/// Counts the allocations between its construction and Stop() (or its end).
class CountAllocations {
 public:
  CountAllocations() {
    detail::g_allocations = 0;
    detail::g_armed = true;
  }
  ~CountAllocations() { detail::g_armed = false; }
  CountAllocations(const CountAllocations&) = delete;
  CountAllocations& operator=(const CountAllocations&) = delete;
  long Stop() {
    detail::g_armed = false;
    return detail::g_allocations.load();
  }
};

}  // namespace mexi::testing
