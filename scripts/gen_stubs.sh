#!/usr/bin/env bash
# Regenerate the type stubs of the extension module walker._core with pybind11-stubgen:
# python/walker/_core/__init__.pyi and one .pyi per submodule (poly, ode, linalg, hexapod,
# biped, locus). Type checkers read them in place of the compiled module (the stub package
# walker/_core/ sits next to _core.*.so; the interpreter still imports the .so).
#
#   bash scripts/gen_stubs.sh          # rewrite python/walker/_core/ (commit the result)
#   bash scripts/gen_stubs.sh DIR      # write DIR/walker/_core/ instead (the CI check does this)
#
# The stubs are generated from the walker installed in .venv, so run `make setup`
# (scripts/setup.sh) after changing src/bindings/ first. tests/python/test_stubs_generated.py
# fails when the checked-in stubs differ from a fresh generation.
set -euo pipefail
cd "$(dirname "$0")/.."
PY="${PYTHON:-.venv/bin/python}"
root="${1:-python}"

tmp=$(mktemp -d /tmp/walker-stubs.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
# --numpy-array-wrap-with-annotated: Eigen arguments as Annotated[NDArray[float64], "[3, 3]"]
# (valid Python, the shape kept as a string); --exit-code: fail on any signature stubgen cannot
# parse (a C++ type leaking into a docstring, a default argument without a Python repr).
"$PY" -m pybind11_stubgen walker._core -o "$tmp" --numpy-array-wrap-with-annotated --exit-code
# Values that depend on the build, not on the bindings: keep their types only.
sed -i -E 's/^(__version__|sundials_version): str = .*/\1: str/' "$tmp"/walker/_core/*.pyi

mkdir -p "$root/walker"
rm -rf "$root/walker/_core"
cp -r "$tmp/walker/_core" "$root/walker/_core"
echo "stubs written to $root/walker/_core/: $(cd "$root/walker/_core" && ls | tr '\n' ' ')"
