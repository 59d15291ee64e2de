#!/usr/bin/env bash
# ThreadSanitizer over walker's std::thread pools: the Catch2 tests that run them,
# built in build/tsan-clang with -fsanitize=thread, header-only (WALKER_BUILD_INSTANCES=OFF: only
# what these tests call is compiled), then run with halt_on_error (any report fails).
#
# The pool: walker::detail::parallel_for (walker/detail/parallel_for.hpp), the one pool behind
# root_locus, root_locus_adaptive, imaginary_axis_crossings' refinements, stable_intervals, the
# locus *_batch functions, stability_map (plain, with a progress callback, cancelled by a
# throwing callback) and roots_batch / roots_sweep; and CVODE solves on separate threads (one
# SUNContext each). Only the test files that exercise them are compiled (WALKER_TEST_GLOB), and
# their test cases tagged [threads] are run:
#   test_parallel_for.cpp           the pool itself: random sizes, chunks and thread counts,
#                                   the lowest failing chunk, a cancelling progress callback
#   test_locus_threads_stress.cpp   every locus pool and the stability_map pool, 3-4 caller
#                                   threads at once, each on its own inner pool, a failing
#                                   point, a throwing progress callback (MSU tripod, 15 x 15)
#   test_poly_batch.cpp             roots_batch / roots_sweep chunks, an error in a worker
#   test_ode_integrator.cpp         concurrent CVODE solves
# The [threads] cases of test_locus.cpp and test_hexapod_map.cpp run the same pools on the
# 6-leg models (48 roots): ~5 min under TSan on 2 cores, so they are not built here (the stress
# file covers the same code on the tripod).
# No suppressions are needed (no tests/tsan.supp): Eigen and SUNDIALS keep no shared mutable
# state on these paths, and libgomp / OpenBLAS are not linked into the C++ tests.
# tests/cpp/alloc_counter.hpp does not replace malloc under TSan (TSan owns malloc).
#
# Usage: scripts/tsan.sh            (JOBS=2 by default; extra arguments go to walker_tests)
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS="${JOBS:-2}"
t0=$SECONDS
# shellcheck source=scripts/sanitizer_env.sh
source scripts/sanitizer_env.sh   # clang 14 by default (compile time); SAN_CXX=g++ for GCC's TSan
B=build/tsan-$SAN_KIND
cmake -S . -B "$B" -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_COMPILER="$SAN_CXX" \
      -DCMAKE_CXX_FLAGS="-O1 -fsanitize=thread -fno-omit-frame-pointer" \
      -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread \
      -DWALKER_BUILD_TESTS=ON -DWALKER_BUILD_BENCHMARKS=OFF -DWALKER_BUILD_PYTHON=OFF -DWALKER_BUILD_INSTANCES=OFF \
      -DWALKER_TEST_GLOB="test_parallel_for.cpp;test_locus_threads_stress.cpp;test_poly_batch.cpp;test_ode_integrator.cpp" \
      >/dev/null
cmake --build "$B" -j "$JOBS" --target walker_tests
t1=$SECONDS
# halt_on_error: the first report fails the run (exit code 66); second_deadlock_stack: both
# stacks of a lock-order inversion.
TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:exitcode=66${TSAN_OPTIONS:+:$TSAN_OPTIONS}" \
  "$B"/tests/cpp/walker_tests "[threads]" --warn NoTests "$@"
printf '[tsan: build %ds, run %ds]\n' $((t1 - t0)) $((SECONDS - t1))
