// walker::detail::parallel_for, the one pool of the sweeps: invariants over random sizes,
// chunks and thread counts (every index exactly once, chunks in the documented split, results
// independent of the thread count), the lowest failing chunk's exception, cancellation by a
// throwing progress callback, and resolve_threads().
#include "catch.hpp"

#include <walker/detail/parallel_for.hpp>

#include <atomic>
#include <cstddef>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

using walker::detail::parallel_for;
using walker::detail::ParallelOptions;
using walker::detail::resolve_threads;

TEST_CASE("parallel_for invariant: every index once, chunk bounds by n and chunk only, worker "
          "ids below threads, for random n, chunk and threads 1-5",
          "[parallel][threads]") {
  std::mt19937 g(7);
  for (int trial = 0; trial < 60; ++trial) {
    const std::size_t n = std::uniform_int_distribution<std::size_t>(0, 500)(g);
    ParallelOptions o;
    o.chunk = std::uniform_int_distribution<std::size_t>(0, 40)(g);
    o.threads = std::uniform_int_distribution<unsigned>(1, 5)(g);
    const std::size_t chunk = o.chunk == 0 ? 1 : o.chunk;
    std::vector<std::atomic<int>> seen(n);
    std::atomic<bool> bad_bounds{false}, bad_worker{false};
    parallel_for(n, o, [&](unsigned w, std::size_t b, std::size_t e) {
      if (w >= o.threads) bad_worker = true;
      if (b % chunk != 0 || e != std::min(n, b + chunk)) bad_bounds = true;
      for (std::size_t i = b; i < e; ++i) seen[i].fetch_add(1);
    });
    for (std::size_t i = 0; i < n; ++i) REQUIRE(seen[i].load() == 1);
    CHECK_FALSE(bad_bounds.load());
    CHECK_FALSE(bad_worker.load());
  }
}

TEST_CASE("parallel_for invariant: a per-index computation gives bit-identical output for "
          "1 to 4 threads, with and without a progress callback",
          "[parallel][threads]") {
  const std::size_t n = 1000;
  auto run = [&](unsigned threads, bool progress) {
    std::vector<double> out(n);
    ParallelOptions o;
    o.threads = threads;
    o.chunk = 7;
    std::size_t last_done = 0, calls = 0;
    if (progress)
      o.progress = [&](std::size_t done, std::size_t total) {
        CHECK(total == n);
        CHECK(done >= last_done);
        last_done = done;
        ++calls;
      };
    parallel_for(n, o, [&](unsigned, std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) {
        double x = 1.0 + static_cast<double>(i);
        for (int k = 0; k < 50; ++k) x = x - (x * x - static_cast<double>(i + 2)) / (2 * x);
        out[i] = x;
      }
    });
    if (progress) {
      CHECK(calls >= 1);
      CHECK(last_done == n);  // the final call reports (n, n)
    }
    return out;
  };
  const std::vector<double> ref = run(1, false);
  for (unsigned t = 1; t <= 4; ++t)
    for (bool p : {false, true}) CHECK(run(t, p) == ref);
}

TEST_CASE("parallel_for: the exception of the lowest failing chunk is rethrown, for every "
          "thread count",
          "[parallel][threads]") {
  for (unsigned t = 1; t <= 4; ++t) {
    ParallelOptions o;
    o.threads = t;
    o.chunk = 3;
    std::string what;
    try {
      parallel_for(300, o, [&](unsigned, std::size_t b, std::size_t) {
        if (b == 90 || b == 150 || b == 297) throw std::runtime_error("chunk " + std::to_string(b));
      });
    } catch (const std::runtime_error& e) {
      what = e.what();
    }
    CHECK(what == "chunk 90");
  }
}

TEST_CASE("parallel_for: a progress callback that throws cancels the sweep and its exception "
          "reaches the caller",
          "[parallel][threads]") {
  for (unsigned t = 1; t <= 3; ++t) {
    ParallelOptions o;
    o.threads = t;
    o.chunk = 1;
    o.progress_interval = std::chrono::milliseconds(1);
    int calls = 0;
    o.progress = [&](std::size_t, std::size_t) {
      if (++calls == 2) throw std::out_of_range("cancelled");
    };
    std::atomic<std::size_t> ran{0};
    const std::size_t n = 100000;
    CHECK_THROWS_AS(parallel_for(n, o,
                                 [&](unsigned, std::size_t, std::size_t) {
                                   std::this_thread::sleep_for(std::chrono::microseconds(200));
                                   ran.fetch_add(1);
                                 }),
                    std::out_of_range);
    CHECK(ran.load() < n);  // stopped early, not run to the end
  }
}

TEST_CASE("resolve_threads: 0 means all cores, the count never exceeds the work, a negative "
          "count names the argument",
          "[parallel]") {
  CHECK(resolve_threads(0, 1000, "f") >= 1);
  CHECK(resolve_threads(8, 3, "f") == 3);
  CHECK(resolve_threads(2, 0, "f") == 1);
  CHECK(resolve_threads(1, 10, "f") == 1);
  CHECK_THROWS_WITH(resolve_threads(-1, 10, "roots_batch"),
                    Catch::Contains("roots_batch: argument 'threads': must be >= 0"));
}
