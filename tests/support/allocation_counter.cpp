// The replaced global operator new behind allocation_counter.hpp.
#include "tests/support/allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__)
#define PEDILAB_COUNT_ALLOCATIONS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PEDILAB_COUNT_ALLOCATIONS 0
#endif
#endif
#ifndef PEDILAB_COUNT_ALLOCATIONS
#define PEDILAB_COUNT_ALLOCATIONS 1
#endif

namespace {
std::atomic<long> g_allocations{0};
}

#if PEDILAB_COUNT_ALLOCATIONS
// The replaced operator new pairs with these deletes; GCC cannot see that across the replacement.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace pedilab::test {

bool allocations_counted() { return PEDILAB_COUNT_ALLOCATIONS != 0; }
long allocations() { return g_allocations.load(); }

}  // namespace pedilab::test
