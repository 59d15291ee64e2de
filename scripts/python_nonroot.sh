#!/usr/bin/env bash
# The Python tests as a user would run them after `pip install`, without root: the wheel that
# scripts/setup.sh built from a clean copy (for make test: with the installed Eigen and SUNDIALS
# invisible to CMake, WALKER_WHEEL_DEPS=registry, so it carries CVODE built from the registry's
# source archive and Eigen from cmeel-eigen) is
#   1. checked to link nothing but the C/C++ runtime (readelf NEEDED of walker/_core*.so),
#   2. installed with its runtime dependencies from PyPI into a fresh venv by an unprivileged
#      user (created here when missing: WALKER_TEST_USER, default walker-ci),
#   3. tested: the whole of tests/python as that user, against that venv. The test-only tools
#      (pytest, hypothesis, pinocchio, ...) are read from the project's .venv through a .pth
#      file placed after the venv's own site-packages, so walker, numpy, scipy and matplotlib
#      come from the user's install.
# Usage: scripts/python_nonroot.sh WHEEL [pytest args...]   (as root; JOBS=2 by default)
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
JOBS="${JOBS:-2}"
[ $# -ge 1 ] && [ -f "$1" ] || { echo "usage: scripts/python_nonroot.sh WHEEL [pytest args...] (no wheel file '${1:-}')" >&2; exit 2; }
wheel=$1; shift
user="${WALKER_TEST_USER:-walker-ci}"
[ "$(id -u)" = 0 ] || { echo "python_nonroot.sh: run as root (it creates the test user)" >&2; exit 2; }

# 1. linkage: nothing but the C/C++ runtime
tmp=$(mktemp -d /tmp/walker-nonroot.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
.venv/bin/python -c "import sys, zipfile; zipfile.ZipFile(sys.argv[1]).extractall(sys.argv[2])" "$wheel" "$tmp/unpacked"
so=$(find "$tmp/unpacked/walker" -name '_core*.so' | head -1)
[ -n "$so" ] || { echo "python_nonroot.sh: $wheel holds no walker/_core extension" >&2; exit 1; }
needed=$(readelf -d "$so" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p' | sort)
echo "walker/_core links: $(echo "$needed" | tr '\n' ' ')"
bad=$(echo "$needed" | grep -v -E '^(libstdc\+\+\.so\.6|libm\.so\.6|libgcc_s\.so\.1|libc\.so\.6|libpthread\.so\.0|libdl\.so\.2|ld-linux-x86-64\.so\.2)$' || true)
if [ -n "$bad" ]; then
  echo "walker/_core links libraries beyond the C/C++ runtime: $bad" >&2; exit 1
fi
rm -rf "$tmp/unpacked"

# 2. an unprivileged user installs the wheel into a fresh venv
if ! id -u "$user" >/dev/null 2>&1; then
  useradd --system --no-create-home --home-dir "$tmp" --shell /usr/sbin/nologin "$user"
fi
cp "$wheel" "$tmp/"
chown -R "$user" "$tmp"
as_user() { runuser -u "$user" -- env HOME="$tmp" PIP_CACHE_DIR="$tmp/pip-cache" "$@"; }
# the interpreter .venv was made from, when the user may run it (a Python under /root, e.g.
# pyenv's, is not): else the system python3 of the same version
base_py=$(.venv/bin/python -c "import sys; print(sys._base_executable)")
if ! as_user "$base_py" -c "" 2>/dev/null; then
  ver=$(.venv/bin/python -c "import sys; print('%d.%d' % sys.version_info[:2])")
  base_py=""
  for c in $(type -ap "python$ver") "/usr/bin/python$ver" "/usr/local/bin/python$ver"; do
    if as_user "$c" -c "import venv" 2>/dev/null; then base_py=$c; break; fi
  done
  if [ -z "$base_py" ]; then
    echo "python_nonroot.sh: no Python $ver that user $user may run" >&2; exit 1
  fi
fi
as_user "$base_py" -m venv "$tmp/venv"
as_user "$tmp/venv/bin/python" -m pip --disable-pip-version-check -q install "$tmp/$(basename "$wheel")"
site=$(as_user "$tmp/venv/bin/python" -c "import sysconfig; print(sysconfig.get_paths()['purelib'])")
tools=$(.venv/bin/python -c "import sysconfig; print(sysconfig.get_paths()['purelib'])")
# (addsitedir, not a plain path line: the tools' own .pth files, e.g. pinocchio's, must run too)
echo "import site; site.addsitedir('$tools')" > "$site/zz-walker-test-tools.pth"
where=$(cd "$tmp" && as_user "$tmp/venv/bin/python" -c "import walker._core as c, numpy; print(c.__file__, numpy.__file__)")
case "$where" in
  "$site"/walker/*" $site"/numpy/*) echo "user $user, fresh venv: $where" ;;
  *) echo "the fresh venv does not import its own walker and numpy: $where" >&2; exit 1 ;;
esac

# 3. the tests, as that user, from a directory it owns (hypothesis' database, temporary files)
cd "$tmp"
as_user env PATH="$tmp/venv/bin:$PATH" OPENBLAS_NUM_THREADS="${OPENBLAS_NUM_THREADS:-1}" \
  "$tmp/venv/bin/python" -m pytest -q -n "$JOBS" -p no:cacheprovider --rootdir "$ROOT" \
  -c "$ROOT/pyproject.toml" "$ROOT/tests/python" "$@"
