#!/usr/bin/env bash
# The Python tests against an extension built with AddressSanitizer + UndefinedBehaviorSanitizer.
#   scripts/sanitize_python.sh [pytest args...]     (default: the whole of tests/python)
# Builds walker._core with -fsanitize=address,undefined (-O1; clang 14 by default) in the
# sanitize stage's tree build/sanitize-clang (scripts/sanitizer_env.sh: san_configure_asan),
# assembles the package from python/walker plus that extension in build/sanitize-clang/pkg, and
# runs pytest with the sanitizer runtimes preloaded (CPython itself is not instrumented;
# LD_PRELOAD puts ASan first).
# Leak detection is off: CPython keeps its allocations at exit by design, so LeakSanitizer would
# report the interpreter, not walker (the C++ sanitize stage checks walker's own leaks).
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS="${JOBS:-2}"
PY=.venv/bin/python
# shellcheck source=scripts/sanitizer_env.sh
source scripts/sanitizer_env.sh
B=$(san_configure_asan "$PY")   # the sanitize stage's build tree (a no-op build after it)
echo "sanitizer build: $SAN_CXX ($SAN_KIND) in $B, preloading $SAN_PRELOAD"
cmake --build "$B" -j "$JOBS" --target _core
rm -rf "$B/pkg" && mkdir -p "$B/pkg"
cp -r python/walker "$B/pkg/"
find "$B/pkg" -name '__pycache__' -prune -exec rm -rf {} +
cp "$B"/src/bindings/_core*.so "$B/pkg/walker/"
# The package under test must be the sanitized one, not .venv's: check before running.
LD_PRELOAD="$SAN_PRELOAD" ASAN_OPTIONS=detect_leaks=0 PYTHONPATH="$PWD/$B/pkg" "$PY" -c "
import walker._core as c, sys
assert '$B/pkg' in c.__file__, c.__file__
print('sanitized extension:', c.__file__)"
[ $# -gt 0 ] || set -- tests/python
LD_PRELOAD="$SAN_PRELOAD" \
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:strict_init_order=1:detect_stack_use_after_return=0 \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
PYTHONPATH="$PWD/$B/pkg" WALKER_SANITIZED=1 \
  "$PY" -m pytest -q -p no:cacheprovider -n "$JOBS" "$@"
