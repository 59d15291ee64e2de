#!/usr/bin/env bash
# make fuzz: coverage-guided fuzzing (atheris / libFuzzer) of the model-file loader and of the
# walker command line, FUZZ_SECONDS each (default 120), then the hypothesis property tests
# with their long "fuzz" profile. Layout, input formats and oracles: tests/fuzz/README.md.
#
# The committed corpus (tests/fuzz/corpus/{models,cli}) is read, never written: new inputs go
# to build/fuzz/{models,cli} (kept across runs, so fuzzing resumes where it stopped), findings
# to build/fuzz/artifacts/crash-* (or oom-*, timeout-*). Replay a finding with
#   .venv/bin/python tests/fuzz/fuzz_cli.py build/fuzz/artifacts/crash-...
# and commit it, minimised, as tests/fuzz/corpus/*/fix_* or bug_* (tests/python/test_fuzz_corpus.py
# replays every corpus file in CI).
set -uo pipefail
cd "$(dirname "$0")/.."
secs=${FUZZ_SECONDS:-120}
py=.venv/bin/python
export OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1}
export PATH="$PWD/.venv/bin:$PATH"   # libFuzzer's -merge/-fork/-minimize_crash re-run the script
work=build/fuzz
mkdir -p "$work/models" "$work/cli" "$work/artifacts"
status=0
for target in models cli; do
  printf '\n==== fuzz_%s: %s s ====\n' "$target" "$secs"
  if ! "$py" "tests/fuzz/fuzz_$target.py" "$work/$target" "tests/fuzz/corpus/$target" \
       -max_total_time="$secs" -timeout=30 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="$work/artifacts/" 2>&1 | grep -v '^INFO: Instrumenting'; then
    echo "fuzz_$target: FINDING (see the report above and $work/artifacts/)"
    status=1
  fi
done
printf '\n==== hypothesis properties, profile "fuzz" ====\n'
WALKER_HYPOTHESIS_PROFILE=fuzz "$py" -m pytest -q tests/python -k properties || status=1
exit $status
