// tests/cpp/instrumented.hpp — whether this test binary runs under a sanitizer, and the sample
// counts of the long randomised tests there.
//
// The sanitizer builds (ASan + UBSan, TSan) run the code 10-30x slower than Release; they are
// there to find memory errors, data races and undefined behaviour, which the code paths show
// on a few inputs as well as on a thousand. So a randomised test that draws N inputs draws
// instrumented_count(N, n) of them in a sanitizer build (n given per test, at least 1) and all N
// elsewhere: the Release build (`make test-cpp`) and the valgrind build run the full counts.
#pragma once

namespace walker_test {

// (WALKER_TEST_INSTRUMENTED: the sanitizer counts in a plain build, to check their thresholds)
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__) || defined(WALKER_TEST_INSTRUMENTED)
inline constexpr bool kInstrumented = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
inline constexpr bool kInstrumented = true;
#else
inline constexpr bool kInstrumented = false;
#endif
#else
inline constexpr bool kInstrumented = false;
#endif

/// full in a plain build, instrumented (>= 1) in a sanitizer build.
constexpr int instrumented_count(int full, int instrumented) {
  return kInstrumented ? (instrumented < 1 ? 1 : instrumented) : full;
}

}  // namespace walker_test
