#!/usr/bin/env bash
# Benchmarks: the C++ google-benchmark programs, then the Python comparison script, which
# prints the ratio table against numpy (reading the C++ results from JSON). Run on a quiet
# machine; the script reports the load and the BLAS threading it measured under.
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS="${JOBS:-2}"
out=build/bench
mkdir -p "$out"
cmake -S . -B build/cpp -G Ninja -DCMAKE_BUILD_TYPE=Release -DWALKER_BUILD_TESTS=ON \
      -DWALKER_BUILD_BENCHMARKS=ON >/dev/null
cmake --build build/cpp -j "$JOBS" --target bench_poly
echo "load before C++ benchmark: $(cut -d' ' -f1-3 /proc/loadavg)"
./build/cpp/benchmarks/bench_poly --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_format=json --benchmark_out="$out/bench_poly.json" --benchmark_out_format=json \
  >/dev/null
echo "load before Python benchmark: $(cut -d' ' -f1-3 /proc/loadavg)"
.venv/bin/python benchmarks/bench_poly.py --cpp-json "$out/bench_poly.json" --out "$out/bench_poly.md" "$@"
