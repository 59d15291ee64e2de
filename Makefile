# walker — the README's two commands:
#   make demo   set everything up, then run the main job (walker reproduce)
#   make test   set everything up, then run every test
# Both are idempotent; set-up takes seconds when everything is present.
SHELL := /bin/bash
JOBS ?= 2
VENV := .venv
PY := $(VENV)/bin/python
# Small dense problems: one BLAS thread is faster and immune to load (see benchmarks/README.md).
export OPENBLAS_NUM_THREADS ?= 1

# test-<stage> goes through the pattern rule below (make skips implicit rules for .PHONY targets)
.PHONY: setup demo test test-sanitize bench fuzz docs clean

setup:
	@bash scripts/setup.sh

# the demo installs only what it needs (scripts/setup.sh: WALKER_SETUP=demo)
demo: export WALKER_SETUP = demo
demo: setup
	$(VENV)/bin/walker reproduce --out build/report

# the wheel set-up builds for a fresh clone takes Eigen and SUNDIALS from registries, as on a
# machine without them (scripts/setup.sh); the python stage tests it as an unprivileged user
test: export WALKER_WHEEL_DEPS = registry
test: setup
	@bash scripts/run_tests.sh

# one stage of scripts/run_tests.sh: make test-cpp, test-example, test-tsan, test-valgrind,
# test-static, test-python, test-pip, ...
test-%: setup
	@bash scripts/run_tests.sh $*

# the C++ tests and the whole Python suite under ASan + UBSan (make test runs the Python tests'
# error/edge/fuzz-corpus/property selection, for CI time)
test-sanitize: setup
	@bash scripts/run_tests.sh sanitize
	@PYSAN_TESTS=tests/python bash scripts/run_tests.sh pysan

# the documentation site into build/docs/html (scripts/docs.sh; warnings are errors)
docs: setup
	@bash scripts/docs.sh

bench: setup
	@bash scripts/run_benchmarks.sh

# coverage-guided fuzzing of the model loader and the CLI (FUZZ_SECONDS each, default 120),
# then the hypothesis fuzz profile (tests/fuzz/README.md)
fuzz: setup
	@bash scripts/fuzz.sh

clean:
	rm -rf build
