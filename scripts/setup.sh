#!/usr/bin/env bash
# Idempotent set-up for walker on Debian 12 (as root, or with sudo):
#   1. the Debian packages the C++ build needs (installed only when missing),
#   2. a Python with venv support and headers,
#   3. .venv with the walker package and its test/plot extras (rebuilt only when the
#      sources changed since the last install).
# Takes seconds when everything is present.
set -euo pipefail
cd "$(dirname "$0")/.."

log() { printf '[setup %3ds] %s\n' "$SECONDS" "$*"; }

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "[setup] not root and no sudo: cannot install Debian packages" >&2; exit 1; fi
fi

DEB_PACKAGES=(build-essential cmake ninja-build pkg-config git
              libeigen3-dev libsundials-dev catch2 libbenchmark-dev
              chromium       # headless: the report test loads report.html (tests/python/test_report.py)
              valgrind clang-tidy cppcheck  # the hardening stages (scripts/run_tests.sh)
              # clang builds the sanitizer/valgrind stages (scripts/sanitizer_env.sh): its ASan/TSan
              # runtimes, and the OpenMP that Debian's SUNDIALSConfig.cmake requires of a compiler
              clang-14 libclang-rt-14-dev libomp-14-dev)

PYTHON="${PYTHON:-python3}"
python_ok() {
  command -v "$PYTHON" >/dev/null 2>&1 &&
  "$PYTHON" - <<'PY' 2>/dev/null
import os, sys, sysconfig, ensurepip, venv  # noqa: F401  (ensurepip: venv can bootstrap pip)
assert sys.version_info >= (3, 9)
assert os.path.exists(os.path.join(sysconfig.get_paths()["include"], "Python.h"))
PY
}
if ! python_ok; then
  # Debian's own python3 needs venv and headers; a pyenv/conda Python normally has both.
  DEB_PACKAGES+=(python3 python3-dev python3-venv python3-pip)
fi

missing=()
for p in "${DEB_PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  log "installing Debian packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
else
  log "Debian packages present"
fi
if ! python_ok; then PYTHON=/usr/bin/python3; fi

VENV=.venv
if [ ! -x "$VENV/bin/python" ]; then
  log "creating $VENV with $($PYTHON --version)"
  "$PYTHON" -m venv "$VENV"
fi
PIP=("$VENV/bin/python" -m pip --disable-pip-version-check -q)

# Tools the project installs from PyPI into .venv (build backend for the incremental
# developer build; test, plot and benchmark extras).
REQS="scikit-build-core>=0.10 pybind11>=2.12 numpy scipy pytest pytest-xdist pyyaml matplotlib threadpoolctl control pin distributed tqdm markdown pybind11-stubgen hypothesis atheris"
req_stamp="$VENV/.walker-reqs"
if [ ! -f "$req_stamp" ] || [ "$(cat "$req_stamp")" != "$REQS" ]; then
  log "installing Python packages into $VENV: $REQS"
  "${PIP[@]}" install --upgrade pip
  # shellcheck disable=SC2086
  # --no-compile: no byte-compilation of every installed module (CPU time in CI); Python
  # compiles what is imported, once
  "${PIP[@]}" install --no-compile $REQS
  echo "$REQS" > "$req_stamp"
else
  log "Python packages present"
fi

# The walker package itself: rebuilt when any tracked source changed. --no-build-isolation
# reuses the persistent build directory (build/py/...), so rebuilds are incremental.
# shellcheck source=scripts/src_hash.sh
source scripts/src_hash.sh
src_hash=$(walker_src_hash)
pkg_stamp="$VENV/.walker-src"
if [ ! -f "$pkg_stamp" ] || [ "$(cat "$pkg_stamp")" != "$src_hash" ] ||
   ! "$VENV/bin/python" -c "import walker._core" 2>/dev/null; then
  if ! "$VENV/bin/python" -c "import walker._core" 2>/dev/null &&
     [ -z "$(git status --porcelain -- include src python pyproject.toml CMakeLists.txt cmake 2>/dev/null)" ]; then
    # First install from a clean tree (a fresh clone, as in CI): build the wheel the way
    # `pip install .` does for a user — from a clean copy of the tracked files, with build
    # isolation (pybind11 and scikit-build-core from PyPI) — install it here, and keep it with
    # its source hash for the `pip` test stage (which then installs this same wheel into a
    # fresh venv instead of compiling the extension a second time).
    # The copy and its CMake build tree are kept (build/wheel/{src,tree}): the test stages
    # install the C++ package compiled there (`cmake --install ... --component walker_cxx`,
    # scripts/prefix.sh) instead of compiling the instances once more.
    # WALKER_WHEEL_DEPS=registry (make test sets it): the installed Eigen and SUNDIALS are made
    # invisible to CMake, so the wheel takes Eigen from cmeel-eigen and builds CVODE from the
    # registry's source archive, as on a machine without them (cmake/WalkerFallbackDependencies.cmake);
    # the python stage then tests this wheel as an unprivileged user (scripts/python_nonroot.sh).
    # Default (make demo): the installed packages, the fast path.
    deps="${WALKER_WHEEL_DEPS:-system}"
    define=()
    case "$deps" in
      system) ;;
      registry) define=(-C cmake.define.WALKER_IGNORE_SYSTEM_DEPENDENCIES=ON) ;;
      *) echo "[setup] WALKER_WHEEL_DEPS must be system or registry, got '$deps'" >&2; exit 2 ;;
    esac
    log "first install: building the walker wheel from a clean copy (build isolation, $deps Eigen and SUNDIALS)"
    wh=build/wheelhouse
    rm -rf "$wh" build/wheel && mkdir -p "$wh" build/wheel/src
    git ls-files -z | xargs -0 -I{} cp --parents {} build/wheel/src/
    "${PIP[@]}" wheel --no-deps -w "$wh" -C build-dir="$PWD/build/wheel/tree" "${define[@]}" "$PWD/build/wheel/src"
    echo "$deps" > "$wh/.walker-deps"
    "${PIP[@]}" install --no-deps --force-reinstall "$wh"/walker-*.whl
    echo "$src_hash" > "$wh/.walker-src"
    echo "$src_hash" > build/wheel/.walker-src
  else
    # Later builds: incremental, in the persistent build directory (build/py/...).
    log "building and installing walker into $VENV"
    "${PIP[@]}" install --no-build-isolation --no-deps .
  fi
  echo "$src_hash" > "$pkg_stamp"
else
  log "walker package up to date"
fi
log "ready"
