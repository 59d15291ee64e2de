# Sourced by scripts/run_tests.sh and scripts/valgrind.sh: walker_prefix prints a prefix where
# the C++ package of the current sources is installed (headers, the compiled instances
# walker::core_compiled / walker::compiled, the CMake package of find_package(walker)).
#
# The package is compiled once per source state:
#   * when setup.sh built the wheel of these sources from a clean copy (a fresh clone, as in
#     CI), its CMake build tree (build/wheel/tree, Release, the instances the wheel links) is
#     installed with `cmake --install --component walker_cxx`: nothing is compiled again;
#   * otherwise (a developer's tree) a build of the library alone in build/install, at -O1
#     (the consumers of this prefix check numbers, allocations and memory errors, not speed).
# The prefix (build/prefix) is reused while the sources are unchanged.
# shellcheck source=scripts/src_hash.sh
source "$(dirname "${BASH_SOURCE[0]}")/src_hash.sh"

walker_prefix() {
  local p="$PWD/build/prefix" h
  h=$(walker_src_hash)
  if [ -f "$p/.walker-src" ] && [ "$(cat "$p/.walker-src")" = "$h" ]; then
    echo "$p"; return 0
  fi
  rm -rf "$p"
  if [ -f build/wheel/.walker-src ] && [ "$(cat build/wheel/.walker-src)" = "$h" ] &&
     [ -f build/wheel/tree/cmake_install.cmake ]; then
    echo "walker_prefix: installing the C++ package compiled by the wheel build (build/wheel/tree)" >&2
    cmake --install build/wheel/tree --component walker_cxx --prefix "$p" >/dev/null
  else
    echo "walker_prefix: building the compiled instances in build/install (-O1)" >&2
    cmake -S . -B build/install -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS=-O1 \
          -DWALKER_BUILD_TESTS=OFF -DWALKER_BUILD_PYTHON=OFF >/dev/null
    cmake --build build/install -j "${JOBS:-2}" >&2
    cmake --install build/install --prefix "$p" >/dev/null
  fi
  echo "$h" > "$p/.walker-src"
  echo "$p"
}
