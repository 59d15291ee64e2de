#!/usr/bin/env bash
# The documentation site (Sphinx + MyST + breathe) into build/docs/html, warnings as errors:
#   1. Doxygen: the C++ headers of include/walker to XML (docs/Doxyfile; a warning fails),
#   2. `walker reproduce` on small grids into docs/_generated/report: the report page of the
#      site, with its figures and the table of the papers' printed values,
#   3. sphinx-build -W: the theory pages, the guides, the Python API (autodoc of the installed
#      package) and the C++ API (breathe).
# Needs doxygen (Debian) and sphinx, myst-parser, breathe in .venv (scripts/setup.sh installs
# them for make test / make docs).
set -euo pipefail
cd "$(dirname "$0")/.."
PY="${PYTHON:-.venv/bin/python}"
out=build/docs
rm -rf "$out" docs/_generated
mkdir -p "$out/doxygen" docs/_generated
t0=$SECONDS
(cd docs && WALKER_DOXYGEN_OUT="../$out/doxygen" doxygen Doxyfile)
echo "doxygen: $(find "$out/doxygen/xml" -name '*.xml' | wc -l) XML files ($((SECONDS - t0)) s)"
t1=$SECONDS
"$PY" -m walker reproduce --out docs/_generated/report --grid 10 --stance-grid 3 > "$out/reproduce.log" 2>&1 ||
  { tail -20 "$out/reproduce.log" >&2; exit 1; }
echo "report: $(find docs/_generated/report -name '*.png' | wc -l) figures ($((SECONDS - t1)) s)"
t2=$SECONDS
WALKER_DOXYGEN_XML="$PWD/$out/doxygen/xml" "$PY" -m sphinx -W --keep-going -q -b html docs "$out/html"
echo "site: $out/html/index.html ($((SECONDS - t2)) s; $((SECONDS - t0)) s in all)"
