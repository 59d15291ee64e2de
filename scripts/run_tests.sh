#!/usr/bin/env bash
# Every test of walker, in stages (all by default, or the ones named):
#   cpp       Release build of the Catch2 tests, run by ctest
#   example   walker's C++ package installed into build/prefix (scripts/prefix.sh: the build
#             tree of the wheel, or a library-only build); examples/controller built and run
#             against it with find_package(walker), precompiled (walker::compiled; header-only
#             walker::walker too with EXAMPLE_HEADER_ONLY=1), and examples/core_consumer
#             (find_package(walker COMPONENTS core), no SUNDIALS anywhere), both styles; the
#             README's C++ quick start with the README's command line (scripts/readme_cpp.sh)
#   sanitize  the Catch2 tests built with AddressSanitizer, the compiled instances they link with
#             AddressSanitizer + UndefinedBehaviorSanitizer; the long randomised tests draw fewer
#             inputs there (tests/cpp/instrumented.hpp) (in the
#             default run this is the C++ test run: the Release build (`cpp`) is left to
#             `make test-cpp`, so CI compiles the C++ tests once and stays under 25 minutes;
#             the Release code path is what the python and pip stages test)
#   sundials7 the CVODE-layer Catch2 tests (test_ode*) compiled header-only, linked and run against
#             SUNDIALS 7.9 (the static libraries, headers and CMake package inside the PyPI wheel
#             sundials4py)
#   python    pytest (incl. 10^4 hypothesis cases, the fuzz corpus replay, thread stress, the
#             report in headless Chromium): on a fresh clone against set-up's wheel, installed
#             by an unprivileged user into a fresh venv (scripts/python_nonroot.sh: for make test
#             the wheel carries Eigen and SUNDIALS from registries, and links nothing but the
#             C/C++ runtime); in a developer's tree on the package installed in .venv
#   pysan     pytest on walker._core built with ASan + UBSan (scripts/sanitize_python.sh; the
#             sanitize stage's build tree): the error/edge/fuzz-corpus/property tests
#             (PYSAN_TESTS; `make test-sanitize` runs all of tests/python)
#   tsan      ThreadSanitizer over the thread pools (scripts/tsan.sh)
#   valgrind  memcheck over the C++ tests of poly, the QEP, ode and the hexapod model, built
#             against the installed package (scripts/valgrind.sh)
#   static    cppcheck on include/ and src/, clang-tidy on every header and every binding file
#             (scripts/static_analysis.sh)
#   docs      the documentation site (scripts/docs.sh: Doxygen XML of the headers, the report on
#             small grids, sphinx-build -W into build/docs/html)
#   pip       `pip install .` from a clean copy into a fresh venv (build isolation,
#             pybind11 and scikit-build-core from PyPI); import walker.poly works. When
#             setup.sh built that wheel for the current sources (a fresh clone), the stage
#             installs it instead of compiling the extension a second time.
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS="${JOBS:-2}"
stages=("$@")
# The default run is every stage but `cpp` (the Release C++ build, `make test-cpp`): CI compiles
# the C++ tests once, under ASan + UBSan. The sanitizer and valgrind builds use clang 14, which
# compiles them in about half GCC's time (scripts/sanitizer_env.sh); that is what fits all of
# them in CI's 25 minutes.
# A "+" runs stages side by side (a+b): tsan and sundials7, valgrind and example are mostly
# one-core work (single-TU compiles, a serial valgrind run) that leaves the second core idle;
# side by side they take 150 s where they took 300 s one after the other. Their output is
# printed stage by stage when both are done.
[ ${#stages[@]} -gt 0 ] || stages=(static sanitize pysan tsan+sundials7+docs valgrind+example python pip)

t_all=$SECONDS
section() { printf '\n==== %s ====\n' "$*"; }

run_stage() {
  local stage=$1 t0=$SECONDS
  case "$stage" in
  cpp)
    section "C++ tests (Release)"
    # Benchmarks are built by `make bench` (scripts/run_benchmarks.sh), not here: at -O3 with
    # -march=native they add ~3 CPU-minutes, and CI must stay under 25 minutes on 2 cores.
    cmake -S . -B build/cpp -G Ninja -DCMAKE_BUILD_TYPE=Release -DWALKER_BUILD_TESTS=ON \
          -DWALKER_BUILD_BENCHMARKS=OFF -DCMAKE_COMPILE_WARNING_AS_ERROR=ON >/dev/null
    cmake --build build/cpp -j "$JOBS"
    ctest --test-dir build/cpp -j "$JOBS" --output-on-failure
    ;;
  example)
    section "installed package: the examples against find_package(walker), header-only and precompiled"
    # the C++ package of these sources (scripts/prefix.sh: the one the wheel build compiled, or
    # a library-only build at -O1)
    # shellcheck source=scripts/prefix.sh
    source scripts/prefix.sh
    prefix=$(walker_prefix)
    rm -rf build/example build/core_consumer
    # warnings are errors; no build type: -O2 with assertions, which Eigen's
    # EIGEN_RUNTIME_NO_MALLOC check needs (examples/controller/CMakeLists.txt). Each program
    # exits non-zero if its online loop allocated or disagrees with the allocating path.
    cmake -S examples/controller -B build/example -G Ninja -DCMAKE_PREFIX_PATH="$prefix" \
          -DCMAKE_COMPILE_WARNING_AS_ERROR=ON >/dev/null
    # CI builds the precompiled controller only (the header-only one compiles every analysis it
    # calls: +3 min on 2 cores; EXAMPLE_HEADER_ONLY=1 builds and runs it too). The header-only
    # style is built and run below (core_header_only) and by the sundials7 and tsan stages
    # (WALKER_BUILD_INSTANCES=OFF).
    cmake --build build/example -j "$JOBS" --target controller_compiled
    echo "-- controller_compiled (walker::compiled)"
    ./build/example/controller_compiled
    if [ "${EXAMPLE_HEADER_ONLY:-0}" = 1 ]; then
      cmake --build build/example -j "$JOBS" --target controller
      echo "-- controller (header-only: walker::walker)"
      ./build/example/controller
    fi
    # the analyses without SUNDIALS: find_package(walker COMPONENTS core) with SUNDIALS
    # unfindable and its headers shadowed by #error stand-ins
    cmake -S examples/core_consumer -B build/core_consumer -G Ninja -DCMAKE_PREFIX_PATH="$prefix" \
          -DCMAKE_DISABLE_FIND_PACKAGE_SUNDIALS=ON -DCMAKE_COMPILE_WARNING_AS_ERROR=ON >/dev/null
    cmake --build build/core_consumer -j "$JOBS"
    if grep -qE 'libsundials|-lsundials' build/core_consumer/build.ninja; then
      echo "examples/core_consumer links or includes SUNDIALS" >&2; exit 1
    fi
    echo "-- core_header_only (walker::core)"
    ./build/core_consumer/core_header_only
    echo "-- core_compiled (walker::core_compiled)"
    ./build/core_consumer/core_compiled
    echo "-- the README's C++ quick start, with the README's command line (scripts/readme_cpp.sh)"
    bash scripts/readme_cpp.sh
    ;;
  sanitize)
    section "C++ tests under AddressSanitizer + UndefinedBehaviorSanitizer"
    # -O1 without -g: full sanitizer coverage at a fraction of the -O2 -g compile time; clang 14
    # by default (about half GCC's compile time here). The same build tree holds the sanitized
    # walker._core of the pysan stage, built here too (scripts/sanitizer_env.sh).
    # shellcheck source=scripts/sanitizer_env.sh
    source scripts/sanitizer_env.sh
    b=$(san_configure_asan .venv/bin/python)
    echo "sanitizer build: $SAN_CXX in $b"
    cmake --build "$b" -j "$JOBS"
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      ctest --test-dir "$b" -j "$JOBS" --output-on-failure
    ;;
  sundials7)
    section "C++ tests against SUNDIALS 7.9 (CVODES from the sundials4py wheel)"
    s7=build/sundials7
    if [ ! -f "$s7/prefix/lib64/cmake/sundials/SUNDIALSConfig.cmake" ]; then
      rm -rf "$s7" && mkdir -p "$s7/wheel"
      .venv/bin/python -m pip --disable-pip-version-check -q download --no-deps \
        --only-binary=:all: --python-version 3.12 --platform manylinux_2_28_x86_64 \
        -d "$s7/wheel" "sundials4py==7.9.0"
      .venv/bin/python -c "import sys, zipfile, glob; zipfile.ZipFile(glob.glob(sys.argv[1] + '/*.whl')[0]).extractall(sys.argv[2])" \
        "$s7/wheel" "$s7/prefix"
    fi
    cmake -S . -B "$s7/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DWALKER_BUILD_TESTS=ON \
          -DSUNDIALS_DIR="$PWD/$s7/prefix/lib64/cmake/sundials" -DWALKER_SUNDIALS_SOLVER=cvodes \
          -DWALKER_TEST_SUNDIALS4PY_SHIM=ON -DWALKER_TEST_GLOB="test_ode*.cpp" -DWALKER_BUILD_INSTANCES=OFF \
          -DCMAKE_COMPILE_WARNING_AS_ERROR=ON >/dev/null
    grep -q '"7\.' "$s7/prefix/include/sundials/sundials_config.h"
    cmake --build "$s7/build" -j "$JOBS"
    ctest --test-dir "$s7/build" -j "$JOBS" --output-on-failure
    ;;
  python)
    section "Python tests (pytest)"
    # two worker processes (pytest-xdist; JOBS): most tests run on one core, so two processes
    # halve the stage on CI's two cores
    # shellcheck source=scripts/src_hash.sh
    source scripts/src_hash.sh
    wh=build/wheelhouse
    if [ "$(id -u)" = 0 ] && [ -f "$wh/.walker-src" ] && [ "$(cat "$wh/.walker-src")" = "$(walker_src_hash)" ] &&
       compgen -G "$wh/walker_dynamics-*.whl" >/dev/null; then
      # set-up's wheel of these sources (a fresh clone): installed by an unprivileged user into a
      # fresh venv with its dependencies from PyPI, its linkage checked, the tests run as that user
      echo "the wheel set-up built ($(cat "$wh/.walker-deps" 2>/dev/null || echo system) Eigen and SUNDIALS), as an unprivileged user"
      rm -f build/logs/python-nonroot.ok
      bash scripts/python_nonroot.sh "$(ls "$wh"/walker_dynamics-*.whl)"
      mkdir -p build/logs && walker_src_hash > build/logs/python-nonroot.ok
    else
      .venv/bin/python -m pytest -q -n "$JOBS" tests/python
    fi
    ;;
  pip)
    section "pip install . from a clean copy into a fresh venv"
    tmp=$(mktemp -d /tmp/walker-pip.XXXXXX)
    base_py=$(.venv/bin/python -c "import sys; print(sys._base_executable)")
    "$base_py" -m venv "$tmp/venv"
    # shellcheck source=scripts/src_hash.sh
    source scripts/src_hash.sh
    wh=build/wheelhouse
    if [ -f build/logs/python-nonroot.ok ] && [ "$(cat build/logs/python-nonroot.ok)" = "$(walker_src_hash)" ]; then
      # the python stage of this run installed set-up's wheel into a fresh venv (as an
      # unprivileged user, with its dependencies from PyPI) and ran every test against it
      echo "set-up's wheel of these sources: installed into a fresh venv and tested by the python stage (scripts/python_nonroot.sh)"
      tested=1
    elif [ -f "$wh/.walker-src" ] && [ "$(cat "$wh/.walker-src")" = "$(walker_src_hash)" ] &&
       compgen -G "$wh/walker_dynamics-*.whl" >/dev/null; then
      # setup.sh built this wheel for the current sources exactly as `pip install .` does
      # (`pip wheel` of a clean copy, build isolation): install that one, do not compile twice
      echo "installing $(basename "$wh"/walker_dynamics-*.whl), built by setup.sh from a clean copy with build isolation"
      "$tmp/venv/bin/python" -m pip --disable-pip-version-check -q install "$wh"/walker_dynamics-*.whl
    else
      git ls-files -z | xargs -0 -I{} cp --parents {} "$tmp"/ 2>/dev/null || true
      # include uncommitted new files of a developer's tree as well
      git ls-files -z -o --exclude-standard | xargs -0 -r -I{} cp --parents {} "$tmp"/ 2>/dev/null || true
      "$tmp/venv/bin/python" -m pip --disable-pip-version-check -q install "$tmp"
    fi
    [ "${tested:-0}" = 1 ] || (cd "$tmp" && "$tmp/venv/bin/python" -c "
import walker, walker.poly, walker.ode
r = walker.poly.roots([1.0, -3.0, 2.0])
assert sorted(r.real.round(12)) == [1.0, 2.0], r
print('fresh venv: walker', walker.__version__, 'imports; roots(z^2-3z+2) =', sorted(r.real))
")
    rm -rf "$tmp"
    ;;
  pysan)
    section "Python tests against the ASan + UBSan extension"
    # shellcheck disable=SC2086
    bash scripts/sanitize_python.sh ${PYSAN_TESTS:-tests/python/test_errors.py tests/python/test_edge_cases.py \
      tests/python/test_fuzz_corpus.py tests/python/test_properties_poly.py tests/python/test_properties_linalg_ode.py \
      tests/python/test_properties_hexapod.py tests/python/test_properties_biped.py tests/python/test_properties_locus.py}
    ;;
  tsan)
    section "ThreadSanitizer: the thread pools"
    bash scripts/tsan.sh
    ;;
  valgrind)
    section "valgrind memcheck: one C++ test binary"
    bash scripts/valgrind.sh
    ;;
  docs)
    section "documentation site: Doxygen + Sphinx, warnings as errors"
    bash scripts/docs.sh
    ;;
  static)
    section "static analysis: cppcheck + clang-tidy"
    # every header (one TU per domain) and every binding file (one unity TU)
    bash scripts/static_analysis.sh
    ;;
  *) echo "unknown stage: $stage" >&2; exit 2 ;;
  esac
  printf '[%s: %ds]\n' "$stage" $((SECONDS - t0))
}

for item in "${stages[@]}"; do
  if [[ "$item" != *+* ]]; then
    run_stage "$item"
    continue
  fi
  # side by side: each stage in a subshell (set -e holds there), its output in build/logs
  IFS=+ read -r -a group <<< "$item"
  t0=$SECONDS
  mkdir -p build/logs
  # the stages that need the installed C++ package share one installation, made first
  if [[ "+$item+" == *+valgrind+* || "+$item+" == *+example+* ]]; then
    # shellcheck source=scripts/prefix.sh
    source scripts/prefix.sh
    walker_prefix >/dev/null
  fi
  pids=()
  for stage in "${group[@]}"; do
    ( set -euo pipefail; run_stage "$stage" ) > "build/logs/$stage.log" 2>&1 &
    pids+=($!)
  done
  failed=()
  for i in "${!group[@]}"; do
    wait "${pids[$i]}" || failed+=("${group[$i]}")
  done
  for stage in "${group[@]}"; do cat "build/logs/$stage.log"; done
  printf '[%s side by side: %ds]\n' "$item" $((SECONDS - t0))
  if [ ${#failed[@]} -gt 0 ]; then
    echo "stage(s) failed: ${failed[*]}" >&2
    exit 1
  fi
done
printf '\nall stages passed in %ds\n' $((SECONDS - t_all))
