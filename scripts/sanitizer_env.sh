# scripts/sanitizer_env.sh — sourced by the sanitizer stages (scripts/run_tests.sh sanitize,
# scripts/sanitize_python.sh, scripts/tsan.sh) and scripts/valgrind.sh: which compiler builds
# the instrumented code, and the runtime to preload into an uninstrumented python.
#
# clang 14 by default (Debian 12: clang-14, libclang-rt-14-dev for the sanitizer runtimes and
# libomp-14-dev for the OpenMP that Debian's SUNDIALSConfig.cmake asks for; setup.sh installs
# them). It compiles walker's Eigen-heavy TUs about twice as fast as GCC 12 does under
# -fsanitize=address,undefined (tests/cpp/test_hexapod_model.cpp at -O1: 80 s against 148 s,
# same machine, one after the other), and that is what makes room for all the sanitizer stages
# in CI's 25 minutes. The Release builds (the wheel, the example, make test-cpp) stay on the
# default compiler (GCC), the one users build with.
# SAN_CXX=g++ (or any compiler) overrides the choice; without a clang that has its ASan runtime
# the scripts fall back to g++ (libasan + libubsan).
#
# Sets: SAN_CXX (compiler), SAN_KIND (clang|gcc), SAN_PRELOAD (LD_PRELOAD value for the ASan +
# UBSan runtimes), SAN_MODULE_LDFLAGS (link flags of an instrumented Python extension).
if [ -z "${SAN_CXX:-}" ]; then
  for c in clang++-14 clang++; do
    if command -v "$c" >/dev/null 2>&1 &&
       [ -f "$("$c" -print-file-name=libclang_rt.asan-x86_64.so)" ]; then SAN_CXX=$c; break; fi
  done
  SAN_CXX="${SAN_CXX:-g++}"
fi
if "$SAN_CXX" --version 2>/dev/null | grep -qi clang; then
  SAN_KIND=clang
  # the clang ASan runtime carries UBSan's handlers too; a shared one (-shared-libsan) so that
  # the extension module and the preloaded runtime are the same
  SAN_PRELOAD="$("$SAN_CXX" -print-file-name=libclang_rt.asan-x86_64.so)"
  SAN_MODULE_LDFLAGS="-shared-libsan"
else
  SAN_KIND=gcc
  SAN_PRELOAD="$("$SAN_CXX" -print-file-name=libasan.so):$("$SAN_CXX" -print-file-name=libubsan.so)"
  SAN_MODULE_LDFLAGS=""
fi
for _rt in ${SAN_PRELOAD//:/ }; do
  [ -f "$_rt" ] || { echo "sanitizer runtime not found: $_rt ($SAN_CXX)" >&2; return 1 2>/dev/null || exit 1; }
done
unset _rt
export SAN_CXX SAN_KIND SAN_PRELOAD SAN_MODULE_LDFLAGS

# The one AddressSanitizer + UndefinedBehaviorSanitizer build (build/sanitize-$SAN_KIND, -O1, no
# -g): the Catch2 tests (the `sanitize` stage runs them) and walker._core (scripts/sanitize_python.sh
# runs the Python tests against it) in one CMake tree, so one `ninja -j JOBS` compiles the 8 test
# TUs and the 13 binding TUs together and keeps both cores busy to the end.
# Usage: san_configure_asan PYTHON  -> prints the build directory
san_configure_asan() {
  local py="$1" b="build/sanitize-$SAN_KIND" pybind11_dir
  pybind11_dir=$("$py" -m pybind11 --cmakedir)
  # CMAKE_UNITY_BUILD: the 13 binding TUs compile as 2 (batches of 8): each TU instantiates the
  # same hexapod/locus stack, so fewer TUs is less work (the Release wheel keeps one TU per file)
  # CMAKE_INTERPROCEDURAL_OPTIMIZATION=OFF: no LTO link of the instrumented module (pybind11
  # adds -flto otherwise: 46 s of link time on 2 cores). (The test TUs stay at -O1: at -O0 they
  # compile in a third of the time, but the linker then keeps their -O0 copies of the inline
  # Eigen and walker code that the compiled instances share, and the tests ran 10-20x slower.)
  cmake -S . -B "$b" -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS=-O1 -DCMAKE_UNITY_BUILD=ON \
        -DCMAKE_INTERPROCEDURAL_OPTIMIZATION=OFF \
        -DCMAKE_CXX_COMPILER="$SAN_CXX" -DCMAKE_MODULE_LINKER_FLAGS="$SAN_MODULE_LDFLAGS" \
        -DWALKER_BUILD_TESTS=ON -DWALKER_BUILD_PYTHON=ON -DWALKER_BUILD_BENCHMARKS=OFF \
        -DWALKER_SANITIZE=ON -DPython_EXECUTABLE="$PWD/$py" -Dpybind11_DIR="$pybind11_dir" >/dev/null
  echo "$b"
}
