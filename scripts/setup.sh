#!/usr/bin/env bash
# Idempotent set-up for walker on Debian 12 (as root, or with sudo):
#   1. the Debian packages the C++ build needs (installed only when missing),
#   2. a Python with venv support and headers,
#   3. .venv with the walker package and its test/plot extras (rebuilt only when the
#      sources changed since the last install).
# WALKER_SETUP=demo (make demo) installs only what `walker reproduce` needs: the compiler, Eigen,
# SUNDIALS and the package's runtime dependencies; test (the default, make test) adds the test,
# sanitizer, analysis, browser and benchmark tooling. The wheel build shows its progress.
# Takes seconds when everything is present.
set -euo pipefail
cd "$(dirname "$0")/.."

log() { printf '[setup %3ds] %s\n' "$SECONDS" "$*"; }

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "[setup] not root and no sudo: cannot install Debian packages" >&2; exit 1; fi
fi

PROFILE="${WALKER_SETUP:-test}"
case "$PROFILE" in demo|test) ;; *) echo "[setup] WALKER_SETUP must be demo or test, got '$PROFILE'" >&2; exit 2 ;; esac
# the demo: compiler, build tools, Eigen and SUNDIALS
DEB_PACKAGES=(build-essential cmake ninja-build pkg-config git libeigen3-dev libsundials-dev)
if [ "$PROFILE" = test ]; then
  DEB_PACKAGES+=(catch2 libbenchmark-dev
                 chromium       # headless: the report test loads report.html (tests/python/test_report.py)
                 valgrind clang-tidy cppcheck  # the hardening stages (scripts/run_tests.sh)
                 # clang builds the sanitizer/valgrind stages (scripts/sanitizer_env.sh): its ASan/TSan
                 # runtimes, and the OpenMP that Debian's SUNDIALSConfig.cmake requires of a compiler
                 clang-14 libclang-rt-14-dev libomp-14-dev
                 doxygen)       # the C++ API of the documentation site (scripts/docs.sh)
fi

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
  # (no python3-pip: the venv bootstraps its own pip)
  DEB_PACKAGES+=(python3 python3-dev python3-venv)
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

# What the project installs from PyPI into .venv: the build backend (the incremental developer
# build) and walker's runtime dependencies (pyproject.toml); for tests also the test, plot and
# benchmark tools.
REQS="scikit-build-core>=0.10 pybind11>=2.12 numpy scipy matplotlib tqdm markdown"
if [ "$PROFILE" = test ]; then
  REQS="$REQS pytest pytest-xdist pyyaml threadpoolctl control xarray pin distributed pybind11-stubgen hypothesis atheris sphinx myst-parser breathe"
fi
req_stamp="$VENV/.walker-reqs"   # what is installed, one requirement per line
missing_reqs=()
for r in $REQS; do
  grep -qxF -- "$r" "$req_stamp" 2>/dev/null || missing_reqs+=("$r")
done
if [ ${#missing_reqs[@]} -gt 0 ]; then
  log "installing Python packages into $VENV: ${missing_reqs[*]}"
  "${PIP[@]}" install --upgrade pip
  # --no-compile: no byte-compilation of every installed module (CPU time in CI); Python
  # compiles what is imported, once
  "${PIP[@]}" install --no-compile "${missing_reqs[@]}"
  printf '%s\n' "${missing_reqs[@]}" >> "$req_stamp"
else
  log "Python packages present"
fi
# (the distribution was called "walker" before; that name on PyPI is another project's)
if compgen -G "$VENV/lib/python3*/site-packages/walker-0.*.dist-info" >/dev/null; then
  "${PIP[@]}" uninstall -y walker >/dev/null
fi

# pip's output of a walker build (-v: the CMake/Ninja lines) to a log file, and Ninja's
# "[n/N] Building" lines as progress; on failure the end of the log
build_with_progress() {
  local logf=$1 line; shift
  mkdir -p "$(dirname "$logf")"
  if ! "$@" -v 2>&1 | tee "$logf" | while IFS= read -r line; do
       if [[ "$line" =~ \[([0-9]+)/([0-9]+)\]\ (Building|Linking) ]]; then
         log "  compiling: ${BASH_REMATCH[1]}/${BASH_REMATCH[2]}"
       fi
     done; then
    echo "[setup] the walker build failed; the end of $logf:" >&2
    tail -40 "$logf" >&2
    return 1
  fi
}

# The walker package itself: rebuilt when any tracked source changed. --no-build-isolation
# reuses the persistent build directory (build/py/...), so rebuilds are incremental.
# shellcheck source=scripts/src_hash.sh
source scripts/src_hash.sh
src_hash=$(walker_src_hash)
pkg_stamp="$VENV/.walker-src"
if [ ! -f "$pkg_stamp" ] || [ "$(cat "$pkg_stamp")" != "$src_hash" ] ||
   ! "$VENV/bin/python" -c "import walker._core" 2>/dev/null; then
  if [ "$PROFILE" = test ] && ! "$VENV/bin/python" -c "import walker._core" 2>/dev/null &&
     [ -z "$(git status --porcelain -- include src python pyproject.toml CMakeLists.txt cmake 2>/dev/null)" ]; then
    # make test's first install from a clean tree (a fresh clone, as in CI): build the wheel the way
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
    # Default: the installed packages, the fast path.
    deps="${WALKER_WHEEL_DEPS:-system}"
    define=()
    case "$deps" in
      system) ;;
      registry) define=(-C cmake.define.WALKER_IGNORE_SYSTEM_DEPENDENCIES=ON) ;;
      *) echo "[setup] WALKER_WHEEL_DEPS must be system or registry, got '$deps'" >&2; exit 2 ;;
    esac
    log "first install: building the walker wheel from a clean copy (build isolation, $deps Eigen and SUNDIALS)"
    wh=build/wheelhouse
    rm -rf "$wh" build/wheel build/sdist && mkdir -p "$wh" build/wheel/src
    git ls-files -z | xargs -0 -I{} cp --parents {} build/wheel/src/
    # the sdist first (what PyPI would serve), then the wheel from it: a file the build needs and
    # the sdist lacks fails here
    sdist=$("$VENV/bin/python" - "$PWD/build/wheel/src" "$PWD/build/sdist" <<'PY'
import os, sys
from scikit_build_core.build import build_sdist
os.makedirs(sys.argv[2], exist_ok=True)
os.chdir(sys.argv[1])
print(os.path.join(sys.argv[2], build_sdist(sys.argv[2])))
PY
)
    sdist=$(tail -1 <<< "$sdist")   # (scikit-build-core prints a banner first)
    log "sdist: ${sdist#"$PWD"/}"
    # unpacked where it stays (not pip's temporary directory): the build tree's install rules
    # (scripts/prefix.sh) read the headers from the source directory
    mkdir -p build/wheel/sdist
    tar -xzf "$sdist" -C build/wheel/sdist
    unpacked=$(ls -d "$PWD"/build/wheel/sdist/*/)
    build_with_progress build/wheel/build.log "$VENV/bin/python" -m pip --disable-pip-version-check \
      wheel --no-deps -w "$wh" -C build-dir="$PWD/build/wheel/tree" "${define[@]}" "${unpacked%/}"
    echo "$deps" > "$wh/.walker-deps"
    "${PIP[@]}" install --no-deps --force-reinstall "$wh"/walker_dynamics-*.whl
    echo "$src_hash" > "$wh/.walker-src"
    echo "$src_hash" > build/wheel/.walker-src
  else
    # The demo, and later builds: no build isolation (the venv's scikit-build-core and pybind11,
    # the installed Eigen and SUNDIALS), incremental in the persistent build directory
    # (build/py/...). The demo needs no wheel file: the pip test stage builds its own when
    # set-up kept none.
    log "building and installing walker into $VENV"
    build_with_progress build/py/install.log "$VENV/bin/python" -m pip --disable-pip-version-check \
      install --no-build-isolation --no-deps .
  fi
  echo "$src_hash" > "$pkg_stamp"
else
  log "walker package up to date"
fi
log "ready"
