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
cmake --build build/cpp -j "$JOBS" --target bench_poly bench_qep bench_hexapod bench_biped bench_per_k
echo "load before C++ benchmark: $(cut -d' ' -f1-3 /proc/loadavg)"
./build/cpp/benchmarks/bench_poly --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_format=json --benchmark_out="$out/bench_poly.json" --benchmark_out_format=json \
  >/dev/null
echo "load before Python benchmark: $(cut -d' ' -f1-3 /proc/loadavg)"
.venv/bin/python benchmarks/bench_poly.py --cpp-json "$out/bench_poly.json" --out "$out/bench_poly.md" "$@"

# walker.hexapod / walker.linalg: bench_qep solves the Python script's own model and gains
# (WALKER_BENCH_MODEL), so the C++-vs-numpy ratio compares the same matrices.
.venv/bin/python benchmarks/bench_hexapod.py --write-model "$out/model24.bin"
echo "load before C++ benchmarks: $(cut -d' ' -f1-3 /proc/loadavg)"
for b in bench_qep bench_hexapod; do
  WALKER_BENCH_MODEL="$out/model24.bin" ./build/cpp/benchmarks/$b --benchmark_repetitions=5 \
    --benchmark_report_aggregates_only=true --benchmark_out="$out/$b.json" \
    --benchmark_out_format=json >/dev/null
done
echo "load before Python benchmark: $(cut -d' ' -f1-3 /proc/loadavg)"
.venv/bin/python benchmarks/bench_hexapod.py --cpp-json "$out/bench_qep.json" \
  --cpp-json "$out/bench_hexapod.json" --out "$out/bench_hexapod.md" "$@"

# the per-gain solve of a sweep and the two routes to a faster one (the block-arrow structure
# with warm-started Ehrlich-Aberth; a small-matrix Hessenberg-QR): bench_per_k.cpp's header
echo "load before C++ benchmark: $(cut -d' ' -f1-3 /proc/loadavg)"
./build/cpp/benchmarks/bench_per_k --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_out="$out/bench_per_k.json" --benchmark_out_format=json >/dev/null
.venv/bin/python benchmarks/bench_per_k.py --cpp-json "$out/bench_per_k.json" --out "$out/bench_per_k.md"

# the time domain: walker.hexapod.simulate against scipy.integrate.solve_ivp (BDF, RK45)
.venv/bin/python benchmarks/bench_simulate.py --out "$out/bench_simulate.md"

# the section-5 stability map: walker.hexapod.stability_map (60 x 60 x 4 gains, 1 and 2 threads)
# against the same computation in numpy/scipy (timed on a subsample, scaled per point)
echo "load before Python benchmark: $(cut -d' ' -f1-3 /proc/loadavg)"
.venv/bin/python benchmarks/bench_hexapod_map.py --out "$out/bench_hexapod_map.md"

# walker.locus: a 10^4-gain tracked root locus (1 and 2 threads) against a scipy
# eigvals loop + python-control's greedy sorting, and locus + all imaginary-axis crossings to
# 1e-10 against the dense grid + scipy bisection, on the six-leg MSU machine
echo "load before Python benchmark: $(cut -d' ' -f1-3 /proc/loadavg)"
.venv/bin/python benchmarks/bench_locus.py --out "$out/bench_locus.md"

# walker.biped: the reduced model (4.7) through the binding against solve_ivp DOP853 at equal
# achieved accuracy, and the periodic search against scipy root; the C++ times listed beside
echo "load before C++ benchmark: $(cut -d' ' -f1-3 /proc/loadavg)"
./build/cpp/benchmarks/bench_biped --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_out="$out/bench_biped.json" --benchmark_out_format=json >/dev/null
echo "load before Python benchmark: $(cut -d' ' -f1-3 /proc/loadavg)"
.venv/bin/python benchmarks/bench_biped.py --cpp-json "$out/bench_biped.json" --out "$out/bench_biped.md"
