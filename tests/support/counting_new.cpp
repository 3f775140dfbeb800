// Replaces the global operator new / delete with malloc / free that count each allocation, and
// checks, in every binary that links it, that the count sees an allocation (so that a test's
// "no allocation" cannot come from a counter that counts nothing).
#include "support/counting_new.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

// GCC 12 inlines the replaced operators under the sanitizers and then flags free() on memory
// from operator new; both sides here are malloc / free, so the pairing is consistent.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

long telos::test::allocation_count() { return g_allocations.load(std::memory_order_relaxed); }

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
// The nothrow forms too (std::stable_sort's temporary buffer uses them): otherwise they would
// come from the runtime's operator new and go back through the free() above.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept {
  return ::operator new(size, tag);
}
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

TEST(CountingNew, TheCounterSeesAnAllocation) {
  const long before = telos::test::allocation_count();
  int* volatile p = new int(3);  // volatile: the compiler may not elide this allocation
  const long after = telos::test::allocation_count();
  delete p;
  EXPECT_EQ(after - before, 1);
}
