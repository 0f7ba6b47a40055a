#pragma once
// Counts C++ heap allocations, for the tests and the benchmark that prove a
// real-time path never touches the heap. Including this header REPLACES the global
// operator new and delete of the whole program: include it in exactly one .cc of a
// test binary (or of handjog-bench), never from library code. MuJoCo, Mesa and
// other C code allocate with malloc and are not seen.
//
//   const long before = handjog::AllocationCount();
//   ... the path under test ...
//   EXPECT_EQ(handjog::AllocationCount() - before, 0);
//
// CountAllocations(false) pauses counting (e.g. around set-up on another thread).

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace handjog {
namespace allocation_counter_detail {
inline std::atomic<long> count{0};
inline std::atomic<bool> enabled{true};

inline void* Allocate(std::size_t n) noexcept {
  if (enabled.load(std::memory_order_relaxed)) count.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
}  // namespace allocation_counter_detail

// Allocations counted so far (from any thread).
inline long AllocationCount() {
  return allocation_counter_detail::count.load(std::memory_order_relaxed);
}
inline void CountAllocations(bool on) {
  allocation_counter_detail::enabled.store(on, std::memory_order_relaxed);
}

}  // namespace handjog

void* operator new(std::size_t n) {
  if (void* p = handjog::allocation_counter_detail::Allocate(n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  if (void* p = handjog::allocation_counter_detail::Allocate(n)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  return handjog::allocation_counter_detail::Allocate(n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  return handjog::allocation_counter_detail::Allocate(n);
}
// not inlined, so GCC does not see free() meet new and warn about a mismatch
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
