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

include(GNUInstallDirs)
include(cmake/WalkerDependencies.cmake)

# ---------------------------------------------------------------- the library
add_library(walker INTERFACE)
add_library(walker::walker ALIAS walker)
target_include_directories(walker INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(walker INTERFACE cxx_std_17)
walker_link_dependencies(walker)

# Warnings for walker's own targets (not for consumers).
add_library(walker_warnings INTERFACE)
target_compile_options(walker_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall -Wextra -Wpedantic -Wshadow>)
if(WALKER_SANITIZE)
  target_compile_options(walker_warnings INTERFACE -fsanitize=address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(walker_warnings INTERFACE -fsanitize=address,undefined)
endif()


target_link_libraries(walker INTERFACE Threads::Threads)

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
if(WALKER_IS_TOP_LEVEL AND NOT SKBUILD)
  include(CMakePackageConfigHelpers)
  install(DIRECTORY include/walker DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS walker EXPORT walkerTargets)
  install(EXPORT walkerTargets NAMESPACE walker:: FILE walkerTargets.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/walker)
  configure_package_config_file(cmake/walkerConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/walkerConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/walker)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/walkerConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/walkerConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/walkerConfigVersion.cmake
                cmake/WalkerDependencies.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/walker)
endif()
