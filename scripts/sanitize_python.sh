#!/usr/bin/env bash
# The Python tests against an extension built with AddressSanitizer + UndefinedBehaviorSanitizer.
#   scripts/sanitize_python.sh [pytest args...]     (default: the whole of tests/python)
# Builds walker._core with -fsanitize=address,undefined (-O1) in build/py-sanitize, assembles the
# package from python/walker plus that extension in build/py-sanitize/pkg, and runs pytest with the
# sanitizer runtimes preloaded (CPython itself is not instrumented; LD_PRELOAD puts ASan first).
# Leak detection is off: CPython keeps its allocations at exit by design, so LeakSanitizer would
# report the interpreter, not walker (the C++ sanitize stage checks walker's own leaks).
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS="${JOBS:-2}"
B=build/py-sanitize
PY=.venv/bin/python
pybind11_dir=$("$PY" -m pybind11 --cmakedir)
cmake -S . -B "$B" -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O1" \
      -DWALKER_BUILD_PYTHON=ON -DWALKER_BUILD_TESTS=OFF -DWALKER_SANITIZE=ON \
      -DPython_EXECUTABLE="$PWD/$PY" -Dpybind11_DIR="$pybind11_dir" >/dev/null
cmake --build "$B" -j "$JOBS" --target _core
rm -rf "$B/pkg" && mkdir -p "$B/pkg"
cp -r python/walker "$B/pkg/"
find "$B/pkg" -name '__pycache__' -prune -exec rm -rf {} +
cp "$B"/src/bindings/_core*.so "$B/pkg/walker/"
asan=$(gcc -print-file-name=libasan.so)
ubsan=$(gcc -print-file-name=libubsan.so)
[ -f "$asan" ] && [ -f "$ubsan" ] || { echo "sanitizer runtimes not found ($asan, $ubsan)" >&2; exit 1; }
# The package under test must be the sanitized one, not .venv's: check before running.
LD_PRELOAD="$asan:$ubsan" ASAN_OPTIONS=detect_leaks=0 PYTHONPATH="$PWD/$B/pkg" "$PY" -c "
import walker._core as c, sys
assert '$B/pkg' in c.__file__, c.__file__
print('sanitized extension:', c.__file__)"
[ $# -gt 0 ] || set -- tests/python
LD_PRELOAD="$asan:$ubsan" \
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:strict_init_order=1:detect_stack_use_after_return=0 \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
PYTHONPATH="$PWD/$B/pkg" WALKER_SANITIZED=1 \
  "$PY" -m pytest -q -p no:cacheprovider "$@"
