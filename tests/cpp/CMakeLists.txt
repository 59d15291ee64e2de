# Standalone (the source directory of a CMake run): the tests of an installed walker,
# found with find_package(walker) (CMAKE_PREFIX_PATH); scripts/valgrind.sh builds them so
# against the compiled instances that the Python package build installs.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.18...3.31)
  project(walker_installed_tests LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  find_package(walker 0.1 CONFIG REQUIRED)
  enable_testing()
  add_library(walker_warnings INTERFACE)
  target_compile_options(walker_warnings INTERFACE
    $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall -Wextra -Wpedantic -Wshadow>)
  get_target_property(_walker_cfg walker::core INTERFACE_INCLUDE_DIRECTORIES)
  message(STATUS "walker tests against the installed walker: ${_walker_cfg}")
endif()
find_package(Catch2 REQUIRED)
include(Catch)

# Every tests/cpp/test_*.cpp is one translation unit of walker_tests (parallel compile).
# WALKER_TEST_GLOB narrows the selection (the SUNDIALS 7 stage builds only test_ode*).
set(WALKER_TEST_GLOB "test_*.cpp" CACHE STRING "Which tests/cpp sources form walker_tests")
file(GLOB WALKER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${WALKER_TEST_GLOB})
# alloc_counter.cpp: the malloc replacement behind tests/cpp/alloc_counter.hpp.
add_executable(walker_tests ${WALKER_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/alloc_counter.cpp)
# the compiled instances (WALKER_PRECOMPILED): the test TUs compile only the tests; the
# header-only use is built and run by the example stage (examples/controller)
if(TARGET walker::compiled)
  target_link_libraries(walker_tests PRIVATE walker::compiled walker_warnings Catch2::Catch2WithMain)
else()
  target_link_libraries(walker_tests PRIVATE walker::walker walker_warnings Catch2::Catch2WithMain)
endif()
# Unity groups (CI time): the cost of a test TU is dominated by instantiating the Eigen solvers
# behind the headers it includes, so the tests of one domain compile as one TU per group.
option(WALKER_TEST_UNITY "Compile the tests of one domain as one translation unit" ON)
if(WALKER_TEST_UNITY)
  set_target_properties(walker_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  foreach(src IN LISTS WALKER_TEST_SOURCES)
    get_filename_component(name "${src}" NAME_WE)
    string(REGEX REPLACE "^test_([a-z0-9]+)_.*$" "\\1" domain "${name}")
    # the hexapod analyses (and the root loci over them) are the expensive headers: two groups,
    # one per core. Every extra TU that includes them pays their instantiation again (~90 s
    # under clang ASan), so the locus tests join these groups rather than forming their own.
    if(name MATCHES "^test_(linalg_qep|hexapod_simulate|hexapod_frequency_response|hexapod_physical|locus)$")
      set(domain hexapod_a)
    elseif(domain STREQUAL "hexapod" OR domain STREQUAL "locus")
      set(domain hexapod_b)
    endif()
    set_source_files_properties("${src}" PROPERTIES UNITY_GROUP "${domain}")
  endforeach()
endif()
# ctest's test discovery splits a test name at ';' into several tests that then fail (each
# runs a filter that matches nothing): refuse such a name here, at configure time.
foreach(src IN LISTS WALKER_TEST_SOURCES)
  file(READ "${src}" _text)
  string(REGEX MATCHALL "(TEST_CASE|SCENARIO)[A-Z_]*\\([^\")]*\"[^\"]*;[^\"]*\"" _bad "${_text}")
  if(_bad)
    message(FATAL_ERROR "${src}: a Catch2 test name contains ';' (ctest would split it): ${_bad}")
  endif()
endforeach()
# --warn NoTests: a test-name filter that matches nothing (e.g. a ";" in a name) fails loudly.
catch_discover_tests(walker_tests EXTRA_ARGS --warn NoTests)

# SUNDIALS 7 compatibility stage only: see tests/compat/sundials4py_shim.cpp.
option(WALKER_TEST_SUNDIALS4PY_SHIM "Link the sundials4py destroy-hook shim (SUNDIALS 7 stage)" OFF)
if(WALKER_TEST_SUNDIALS4PY_SHIM)
  target_sources(walker_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../compat/sundials4py_shim.cpp)
endif()
