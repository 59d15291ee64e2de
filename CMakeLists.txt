cmake_minimum_required(VERSION 3.18...3.31)
project(walker VERSION 0.1.0 DESCRIPTION "Dynamics and stability analysis of walking machines"
        LANGUAGES CXX)

set(WALKER_IS_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(WALKER_IS_TOP_LEVEL ON)
endif()

if(WALKER_IS_TOP_LEVEL)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
endif()

if(SKBUILD)  # set by scikit-build-core: the Python package build
  set(_walker_py_default ON)
  set(_walker_tests_default OFF)
else()
  set(_walker_py_default OFF)
  set(_walker_tests_default ${WALKER_IS_TOP_LEVEL})
endif()
option(WALKER_BUILD_PYTHON "Build the pybind11 extension walker._core" ${_walker_py_default})
option(WALKER_BUILD_TESTS "Build the Catch2 C++ tests" ${_walker_tests_default})
option(WALKER_BUILD_BENCHMARKS "Build the google-benchmark micro-benchmarks" OFF)
option(WALKER_SUNDIALS_STATIC "Link the static SUNDIALS libraries (for wheels)" OFF)
set(WALKER_SUNDIALS_SOLVER cvode CACHE STRING "SUNDIALS integrator library: cvode or cvodes")
option(WALKER_SANITIZE "Build tests with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)

option(WALKER_BUILD_INSTANCES "Build the compiled double instances (walker::compiled)" ON)
option(WALKER_WITH_SUNDIALS "Build the CVODE layer (walker::walker, walker::compiled)" ON)

include(GNUInstallDirs)
# Eigen and SUNDIALS from package registries where they are not installed (build tree only)
include(cmake/WalkerFallbackDependencies.cmake)
include(cmake/WalkerDependencies.cmake)

# ---------------------------------------------------------------- the library
# Header-only targets (walker/instance.hpp: every analysis is a template, instantiated where
# it is called):
#   walker::core      every domain but the CVODE layer: Eigen only, no SUNDIALS
#   walker::walker    everything, with SUNDIALS CVODE (walker/ode, hexapod/simulate.hpp,
#                     biped/balancer_simulate.hpp)
# Compiled instances (optional, WALKER_BUILD_INSTANCES): the double instances of those
# templates in static libraries; linking one defines WALKER_PRECOMPILED, so the consumer's
# translation units compile none of the bodies:
#   walker::core_compiled   the instances of walker::core
#   walker::compiled        all of them (with walker::core_compiled)

add_library(walker_core INTERFACE)
add_library(walker::core ALIAS walker_core)
target_include_directories(walker_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(walker_core INTERFACE cxx_std_17)
target_link_libraries(walker_core INTERFACE Eigen3::Eigen Threads::Threads)
set_target_properties(walker_core PROPERTIES EXPORT_NAME core)  # walker::core when installed

if(WALKER_WITH_SUNDIALS)
  add_library(walker INTERFACE)
  add_library(walker::walker ALIAS walker)
  target_link_libraries(walker INTERFACE walker_core)
  walker_link_sundials(walker)
endif()

# Warnings for walker's own targets (not for consumers).
add_library(walker_warnings INTERFACE)
target_compile_options(walker_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall -Wextra -Wpedantic -Wshadow>)
# WALKER_SANITIZE: every own target is compiled with ASan; walker_ubsan adds UBSan to the
# library code (the compiled instances and the bindings link it). The test TUs get ASan only:
# UBSan's checks in the tests' own code (reference computations, random inputs) cost 40% of the
# sanitizer build's test compile (hexapod_b group: 110 s with both, 70 s with ASan, clang 14)
# and guard none of walker's compiled code. Every link has both runtimes.
add_library(walker_ubsan INTERFACE)
if(WALKER_SANITIZE)
  target_compile_options(walker_warnings INTERFACE -fsanitize=address -fno-omit-frame-pointer)
  target_link_options(walker_warnings INTERFACE -fsanitize=address,undefined)
  target_compile_options(walker_ubsan INTERFACE -fsanitize=undefined -fno-sanitize-recover=undefined)
endif()

if(WALKER_BUILD_INSTANCES)
  # src/instances/*.cpp: each defines WALKER_INSTANTIATE_<key> for the headers it instantiates,
  # all keys before its first include. Four files of similar cost, so two or three cores stay
  # busy and no file is the build's long pole; headers that share Eigen's kernels are grouped
  # (the nine files of one group each compiled the same kernels again: 345 CPU-s with gcc -j2).
  # Never unity-built by CMake: a header included once under #pragma once cannot be
  # instantiated by a second file of the same TU.
  set(_walker_core_instances linalg_poly hexapod_model physical_biped_locus)
  set(_walker_ode_instances time_domain)
  list(TRANSFORM _walker_core_instances REPLACE "(.+)" "src/instances/\\1.cpp")
  list(TRANSFORM _walker_ode_instances REPLACE "(.+)" "src/instances/\\1.cpp")
  include(cmake/WalkerInstanceCheck.cmake)
  walker_check_instances(${_walker_core_instances} ${_walker_ode_instances})
  add_library(walker_core_compiled STATIC ${_walker_core_instances})
  add_library(walker::core_compiled ALIAS walker_core_compiled)
  target_link_libraries(walker_core_compiled PUBLIC walker_core PRIVATE $<BUILD_INTERFACE:walker_warnings> $<BUILD_INTERFACE:walker_ubsan>)
  target_compile_definitions(walker_core_compiled PUBLIC WALKER_PRECOMPILED)
  set_target_properties(walker_core_compiled PROPERTIES EXPORT_NAME core_compiled)
  set(_walker_compiled_targets walker_core_compiled)
  if(WALKER_WITH_SUNDIALS)
    add_library(walker_compiled STATIC ${_walker_ode_instances})
    add_library(walker::compiled ALIAS walker_compiled)
    set_target_properties(walker_compiled PROPERTIES EXPORT_NAME compiled)
    target_link_libraries(walker_compiled PUBLIC walker walker_core_compiled
                          PRIVATE $<BUILD_INTERFACE:walker_warnings> $<BUILD_INTERFACE:walker_ubsan>)
    list(APPEND _walker_compiled_targets walker_compiled)
  endif()
  # PIC: the Python extension links them
  set_target_properties(${_walker_compiled_targets} PROPERTIES POSITION_INDEPENDENT_CODE ON
                        UNITY_BUILD OFF)
endif()

# ---------------------------------------------------------------- Python
if(WALKER_BUILD_PYTHON)
  add_subdirectory(src/bindings)
endif()

# ---------------------------------------------------------------- tests
if(WALKER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()

if(WALKER_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# ---------------------------------------------------------------- install
# The C++ package: headers, the compiled instances, the CMake package (find_package(walker)).
# In the Python package build (scikit-build-core) the same rules exist as the component
# walker_cxx, excluded from the default install, so the wheel holds only the Python package and
# `cmake --install <wheel build tree> --component walker_cxx --prefix P` installs the C++ package
# compiled there (the test stages install it once and build the examples and the valgrind tests
# against it instead of compiling the instances again).
if(WALKER_IS_TOP_LEVEL)
  include(CMakePackageConfigHelpers)
  set(_walker_install_opts)
  if(SKBUILD)
    set(_walker_install_opts COMPONENT walker_cxx EXCLUDE_FROM_ALL)
  endif()
  install(DIRECTORY include/walker DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} ${_walker_install_opts})
  # two export sets: the config loads the SUNDIALS one only when the ode component is wanted
  set(_walker_core_export walker_core)
  set(_walker_ode_export)
  if(WALKER_WITH_SUNDIALS)
    list(APPEND _walker_ode_export walker)
  endif()
  if(WALKER_BUILD_INSTANCES)
    list(APPEND _walker_core_export walker_core_compiled)
    if(WALKER_WITH_SUNDIALS)
      list(APPEND _walker_ode_export walker_compiled)
    endif()
  endif()
  install(TARGETS ${_walker_core_export} EXPORT walkerCoreTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} ${_walker_install_opts})
  install(EXPORT walkerCoreTargets NAMESPACE walker:: FILE walkerCoreTargets.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/walker ${_walker_install_opts})
  if(WALKER_WITH_SUNDIALS)
    install(TARGETS ${_walker_ode_export} EXPORT walkerOdeTargets
            ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} ${_walker_install_opts})
    install(EXPORT walkerOdeTargets NAMESPACE walker:: FILE walkerOdeTargets.cmake
            DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/walker ${_walker_install_opts})
  endif()
  # a SUNDIALS built by walker (cmake/WalkerFallbackDependencies.cmake) goes with the package,
  # in a prefix of its own, and the installed config finds it there
  set(WALKER_SUNDIALS_BUNDLED OFF)
  if(WALKER_WITH_SUNDIALS AND WALKER_SUNDIALS_BUNDLED_PREFIX)
    set(WALKER_SUNDIALS_BUNDLED ON)
    install(DIRECTORY "${WALKER_SUNDIALS_BUNDLED_PREFIX}/"
            DESTINATION ${CMAKE_INSTALL_LIBDIR}/walker-sundials ${_walker_install_opts}
            PATTERN ".walker-*" EXCLUDE)
  endif()
  configure_package_config_file(cmake/walkerConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/walkerConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/walker)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/walkerConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/walkerConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/walkerConfigVersion.cmake
                cmake/WalkerDependencies.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/walker ${_walker_install_opts})
endif()
