#!/usr/bin/env bash
# valgrind memcheck over C++ test binaries: no leaks (definite or indirect), no invalid reads
# or writes, no uses of uninitialised values. The tests (tests/cpp as a standalone project) are
# built in build/valgrind-clang at -O1 -g1 (line tables: file:line in the reports, at a fraction
# of -g's compile time) against the installed C++ package (scripts/prefix.sh: the compiled
# instances of the wheel build, walker::compiled), so the test TUs compile only the tests:
#   test_poly_roots.cpp, test_poly_batch.cpp   Aberth roots, closed forms, the batch pools
#   test_linalg_qep.cpp                        the QEP: companion / QZ paths, eigenvectors
#   test_ode_smoke.cpp, test_ode_integrator.cpp CVODE (SUNContext, N_Vector, SUNMatrix,
#                                              events, errors thrown through CVODE callbacks)
#   test_hexapod_model.cpp, test_hexapod_physical.cpp,
#   test_hexapod_workspace.cpp                 the small-motion model, its roots, the physical
#                                              hexapod builder and the preallocated workspaces
# Excluded by Catch2 filter, each for a reason of valgrind's, not of the code:
#  * too slow under memcheck (~40x): "qep invariant: stiff-leg case ..." (tens of seconds even
#    in Release); the same QEP paths (scaling, balancing, QZ) run in the other QEP cases.
#  * valgrind owns malloc, so tests/cpp/alloc_counter.cpp's replacement never sees a call:
#    "qep: the eigenvalues-only companion path does not allocate ...", "batch:
#    RootSolver::solve performs no heap allocation ..." and "stability workspace: update and
#    evaluate perform no heap allocation ..." (they pass natively and under TSan they are
#    skipped the same way).
#  * valgrind has no 80-bit x87 arithmetic ("Internally, Valgrind represents all such long
#    double numbers in 64 bits", manual, Limitations), and these reference computations need
#    it: "roots: Wilkinson-20 ..." (the long double roots() of the same coefficients),
#    "roots: all coefficients scaled by 1e+200 ..." and "roots: coefficients spanning
#    1e-150..1e+150 ..." (backward errors in long double of 1e+-200-sized terms).
#
# Usage: scripts/valgrind.sh        (JOBS=2 by default; extra arguments go to walker_tests)
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS="${JOBS:-2}"
t0=$SECONDS
# clang 14 like the sanitizer stages (compile time, scripts/sanitizer_env.sh; no sanitizer here);
# -gdwarf-4: valgrind 3.19 (Debian 12) cannot read clang 14's default DWARF 5 line tables
# ("debuginfo reader: Possibly corrupted debuginfo file ... Giving up")
# shellcheck source=scripts/sanitizer_env.sh
source scripts/sanitizer_env.sh
B=build/valgrind  # tests/cpp as its own project
# shellcheck source=scripts/prefix.sh
source scripts/prefix.sh
prefix=$(walker_prefix)
GLOB="test_poly_roots.cpp;test_poly_batch.cpp;test_linalg_qep.cpp;test_ode_smoke.cpp;test_ode_integrator.cpp"
GLOB="$GLOB;test_hexapod_model.cpp;test_hexapod_physical.cpp;test_hexapod_workspace.cpp"
cmake -S tests/cpp -B "$B" -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O1 -g1 -gdwarf-4" \
      -DCMAKE_CXX_COMPILER="$SAN_CXX" -DCMAKE_PREFIX_PATH="$prefix" -DWALKER_TEST_GLOB="$GLOB" \
      >/dev/null
cmake --build "$B" -j "$JOBS" --target walker_tests
t1=$SECONDS
valgrind --tool=memcheck --leak-check=full --errors-for-leak-kinds=definite,indirect \
         --show-leak-kinds=definite,indirect --error-exitcode=1 --num-callers=30 \
         "$B"/walker_tests --warn NoTests \
         '~"qep invariant: stiff-leg case*"~"qep: the eigenvalues-only companion path does not allocate*"~"batch: RootSolver::solve performs no heap allocation*"~"stability workspace: update and evaluate perform no heap allocation*"~"roots: Wilkinson-20*"~"roots: all coefficients scaled by 1e+200*"~"roots: coefficients spanning 1e-150*"' \
         "$@"
printf '[valgrind: build %ds, run %ds]\n' $((t1 - t0)) $((SECONDS - t1))
