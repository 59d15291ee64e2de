// The malloc replacement behind tests/cpp/alloc_counter.hpp (counts only while armed).
#include "alloc_counter.hpp"

#include <atomic>
#include <cstddef>

namespace {
std::atomic<bool> g_armed{false};
std::atomic<long> g_count{0};
}  // namespace

namespace walker_test::detail {
void arm_allocation_counter(bool on) {
  if (on) g_count = 0;
  g_armed = on;
}
long allocation_count() { return g_count.load(); }
}  // namespace walker_test::detail

#if WALKER_TEST_COUNT_ALLOCS
extern "C" void* __libc_malloc(std::size_t);
extern "C" void* malloc(std::size_t n) noexcept {
  if (g_armed.load(std::memory_order_relaxed)) g_count.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
#endif
