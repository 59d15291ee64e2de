# Sourced by setup.sh and run_tests.sh: walker_src_hash prints a hash of everything the Python
# package is built from (tracked files, uncommitted changes, new untracked files).
walker_src_hash() {
  { git ls-files -s -- include src python pyproject.toml CMakeLists.txt cmake 2>/dev/null;
    git diff -- include src python pyproject.toml CMakeLists.txt cmake 2>/dev/null;
    git ls-files -o --exclude-standard -- include src python cmake 2>/dev/null |
      xargs -r cat 2>/dev/null; } | sha256sum | cut -d' ' -f1
}
