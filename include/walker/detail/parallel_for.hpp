// walker/detail/parallel_for.hpp — the one thread pool of walker's sweeps (batched roots,
// root loci and crossing refinements, stability maps).
//
// parallel_for(n, options, body) runs body(worker, begin, end) over [0, n) split into chunks of
// `chunk` consecutive indices. Chunks are handed out in increasing order to `threads` workers
// (std::thread, living for the one call; worker ids 0 .. threads-1, each id used by one thread
// at a time, so per-worker state such as a solver can be indexed by it). The chunking depends
// on n and `chunk` only, never on the thread count, so a body whose result per index does not
// depend on the worker gives bit-identical results for every thread count.
//
//   * Exceptions: a chunk that throws stops the handing out of further chunks; every chunk
//     already handed out finishes, and the exception of the lowest failing chunk is rethrown
//     in the caller (the same one for any thread count: all lower chunks have run).
//   * Progress and cancellation: with options.progress set, the calling thread does not work
//     but calls progress(done, n) about every `progress_interval` and once at the end; an
//     exception thrown by progress (a user's cancel, e.g. KeyboardInterrupt through the
//     bindings) stops the workers after their current chunk and is rethrown.
//   * Without progress, worker 0 is the calling thread (threads = 1: no thread is started).
#pragma once

#include <walker/error.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <exception>
#include <functional>
#include <limits>
#include <thread>
#include <vector>

namespace walker::detail {

/// Worker threads for `work` independent items: `threads` = 0 means all cores
/// (std::thread::hardware_concurrency(), at least 1); never more than `work` (at least 1).
/// A negative count is an InvalidArgument naming (where, name).
inline unsigned resolve_threads(long long threads, std::size_t work, const char* where,
                                const char* name = "threads") {
  if (threads < 0)
    fail<InvalidArgument>(arg_context(where, name), "must be >= 0 (0 = all cores), got ",
                          threads);
  unsigned long long t = static_cast<unsigned long long>(threads);
  if (t == 0) t = std::max(1u, std::thread::hardware_concurrency());
  t = std::min<unsigned long long>(t, std::max<std::size_t>(1, work));
  return static_cast<unsigned>(std::min<unsigned long long>(t, 1u << 16));
}

/// How parallel_for() splits and reports (see the header comment).
struct ParallelOptions {
  unsigned threads = 1;   ///< workers (resolve_threads()); 0 is taken as 1
  std::size_t chunk = 1;  ///< consecutive indices per chunk; 0 is taken as 1
  /// Called from the calling thread with (indices done, n); may throw to cancel.
  std::function<void(std::size_t, std::size_t)> progress;
  std::chrono::milliseconds progress_interval{50};
};

template <class Body>
void parallel_for(std::size_t n, const ParallelOptions& options, Body&& body) {
  if (n == 0) {
    if (options.progress) options.progress(0, 0);
    return;
  }
  const std::size_t chunk = std::max<std::size_t>(1, options.chunk);
  const std::size_t chunks = (n - 1) / chunk + 1;
  const unsigned threads = static_cast<unsigned>(
      std::min<std::size_t>(std::max(1u, options.threads), chunks));
  const bool reporter = static_cast<bool>(options.progress);

  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> stop{false};
  std::atomic<std::size_t> first_failed{std::numeric_limits<std::size_t>::max()};
  std::vector<std::exception_ptr> errors(chunks);
  auto work = [&](unsigned worker) {
    while (!stop.load(std::memory_order_relaxed)) {
      const std::size_t c = next.fetch_add(1);
      if (c >= chunks) return;
      const std::size_t b = c * chunk, e = std::min(n, b + chunk);
      try {
        body(worker, b, e);
      } catch (...) {
        errors[c] = std::current_exception();
        std::size_t cur = first_failed.load();
        while (c < cur && !first_failed.compare_exchange_weak(cur, c)) {
        }
        stop.store(true);
      }
      done.fetch_add(e - b, std::memory_order_relaxed);
    }
  };

  if (!reporter && threads == 1) {
    work(0u);
  } else {
    std::vector<std::thread> pool;
    const unsigned started = reporter ? threads : threads - 1;
    pool.reserve(started);
    // worker ids: 0 .. threads-1 in both modes (the calling thread is worker 0 without a
    // reporter)
    for (unsigned w = reporter ? 0u : 1u; w < threads; ++w) pool.emplace_back(work, w);
    std::exception_ptr cancelled;
    if (reporter) {
      try {
        while (done.load() < n && !stop.load()) {
          options.progress(done.load(), n);
          const auto t0 = std::chrono::steady_clock::now();
          while (done.load() < n && !stop.load() &&
                 std::chrono::steady_clock::now() - t0 < options.progress_interval)
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
      } catch (...) {
        cancelled = std::current_exception();
        stop.store(true);
      }
    } else {
      work(0u);
    }
    for (auto& t : pool) t.join();
    if (cancelled) std::rethrow_exception(cancelled);
  }
  const std::size_t f = first_failed.load();
  if (f < chunks) std::rethrow_exception(errors[f]);
  if (reporter) options.progress(n, n);
}

/// f(worker, i) for every i in [0, n) on `threads` workers, one index per chunk (independent
/// solves of uneven cost: root loci, crossing refinements, batches of families).
template <class F>
void parallel_for_each(std::size_t n, unsigned threads, F&& f) {
  ParallelOptions o;
  o.threads = threads;
  o.chunk = 1;
  parallel_for(n, o, [&f](unsigned w, std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) f(w, i);
  });
}

}  // namespace walker::detail
