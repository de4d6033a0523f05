#pragma once
/// Counts every heap allocation of a test program: replaces the global operator new and delete.
/// Include this header in exactly one source file of a test program; read the count with
/// mpcb::testing::allocations() before and after the code that must not allocate.

#include <atomic>
#include <cstdlib>
#include <new>

namespace mpcb::testing {
inline std::atomic<long> g_allocation_count{0};
inline long allocations() { return g_allocation_count.load(); }
}  // namespace mpcb::testing

// GCC 12 reports malloc/free pairs in replacement operators as mismatched; they are matched here.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  mpcb::testing::g_allocation_count.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop
