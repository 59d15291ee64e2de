#!/usr/bin/env bash
# Compile time of walker's headers for a consumer translation unit (the cost a C++ controller
# pays per file). Prints a table; with --json FILE also writes it as JSON.
#
#   bash benchmarks/compile_time.sh [--build DIR] [--cxx g++] [--json FILE]
#
# Rows (g++ -std=c++17 -O2, one TU at a time, wall clock of the compile step):
#   * an empty TU that includes each umbrella header (walker/walker.hpp, walker/poly.hpp, ...);
#   * benchmarks/compile_time/three_calls.cpp (characteristic_roots + root_locus + ode once
#     each) header-only, and with -DWALKER_PRECOMPILED (extern templates). With --build DIR
#     (a CMake build tree of walker with WALKER_BUILD_INSTANCES=ON, default build/cpp) the
#     precompiled object is linked against DIR's libwalker_compiled.a and run, so the row is
#     a working program, not only an object.
set -euo pipefail
cd "$(dirname "$0")/.."
CXX=g++ BUILD=build/cpp JSON=""
while [ $# -gt 0 ]; do
  case "$1" in
    --build) BUILD="$2"; shift 2 ;;
    --cxx) CXX="$2"; shift 2 ;;
    --json) JSON="$2"; shift 2 ;;
    *) echo "usage: $0 [--build DIR] [--cxx CXX] [--json FILE]" >&2; exit 2 ;;
  esac
done
EIGEN_INC=$(pkg-config --cflags-only-I eigen3 2>/dev/null || echo -I/usr/include/eigen3)
FLAGS=(-std=c++17 -O2 -Iinclude $EIGEN_INC)
tmp=$(mktemp -d /tmp/walker-ctime.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
rows=()

timed() {  # timed LABEL CMD... -> seconds (wall) of CMD
  local label="$1" t0 t1 s
  shift
  t0=$(date +%s.%N)
  "$@"
  t1=$(date +%s.%N)
  s=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }')
  printf '%-58s %7s s\n' "$label" "$s"
  rows+=("$label=$s")
}

echo "compile time per translation unit ($($CXX --version | head -1), ${FLAGS[*]:0:2}; $(nproc) cores)"
for h in walker core poly linalg hexapod biped locus ode; do
  echo "#include <walker/$h.hpp>" > "$tmp/empty_$h.cpp"
  timed "empty TU: #include <walker/$h.hpp>" "$CXX" "${FLAGS[@]}" -c "$tmp/empty_$h.cpp" -o "$tmp/e.o"
done
probe=benchmarks/compile_time/three_calls.cpp
timed "three_calls.cpp, header-only" "$CXX" "${FLAGS[@]}" -c "$probe" -o "$tmp/h.o"
timed "three_calls.cpp, -DWALKER_PRECOMPILED" "$CXX" "${FLAGS[@]}" -DWALKER_PRECOMPILED -c "$probe" -o "$tmp/p.o"

libs=(-lsundials_cvode -lsundials_nvecserial -lsundials_sunmatrixdense -lsundials_sunlinsoldense -lpthread)
"$CXX" "$tmp/h.o" -o "$tmp/h" "${libs[@]}"
echo "header-only program:  $("$tmp/h")"
if [ -f "$BUILD/libwalker_compiled.a" ]; then
  "$CXX" "$tmp/p.o" -o "$tmp/p" "$BUILD/libwalker_compiled.a" "$BUILD/libwalker_core_compiled.a" "${libs[@]}"
  echo "precompiled program:  $("$tmp/p")  (linked against $BUILD/libwalker_compiled.a)"
else
  echo "precompiled program:  not linked ($BUILD/libwalker_compiled.a not found; --build DIR)"
fi

if [ -n "$JSON" ]; then
  {
    echo "{"
    echo "  \"compiler\": \"$($CXX --version | head -1)\","
    echo "  \"flags\": \"${FLAGS[*]:0:2}\","
    echo "  \"seconds\": {"
    n=${#rows[@]}
    for i in "${!rows[@]}"; do
      sep=","; [ "$i" -eq $((n - 1)) ] && sep=""
      echo "    \"${rows[$i]%%=*}\": ${rows[$i]#*=}$sep"
    done
    echo "  }"
    echo "}"
  } > "$JSON"
  echo "wrote $JSON"
fi
