// tests/cpp/alloc_counter.hpp — counting heap allocations, for the "does not allocate" tests.
// Eigen allocates through std::malloc (aligned_malloc) and operator new ends in malloc too, so
// malloc is the one place to count (alloc_counter.cpp replaces it). glibc only (its
// __libc_malloc is the real allocator); not under AddressSanitizer or ThreadSanitizer, which own malloc.
#pragma once

#include <cstdlib>

// A sanitizer owns malloc: GCC says so with __SANITIZE_ADDRESS__ / __SANITIZE_THREAD__, clang
// (14 defines neither macro) with __has_feature.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define WALKER_TEST_SANITIZER_MALLOC 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define WALKER_TEST_SANITIZER_MALLOC 1
#endif
#endif
#if defined(__GLIBC__) && !defined(WALKER_TEST_SANITIZER_MALLOC)
#define WALKER_TEST_COUNT_ALLOCS 1
#else
#define WALKER_TEST_COUNT_ALLOCS 0
#endif

namespace walker_test {

/// Whether count_allocations() counts (false: sanitizer or non-glibc build).
inline constexpr bool kCanCountAllocations = WALKER_TEST_COUNT_ALLOCS != 0;

namespace detail {
void arm_allocation_counter(bool on);  ///< on: reset the count and start counting
long allocation_count();
}  // namespace detail

/// The number of malloc calls made (by any thread) while f() runs.
template <class F>
long count_allocations(F&& f) {
  struct Armed {
    Armed() { detail::arm_allocation_counter(true); }
    ~Armed() { detail::arm_allocation_counter(false); }
  } armed;
  f();
  return detail::allocation_count();
}

}  // namespace walker_test
