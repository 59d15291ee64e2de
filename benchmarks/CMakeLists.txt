find_package(benchmark REQUIRED)
# Benchmarks are never installed: they measure what this machine can do, so they are built for
# it (Eigen's kernels vectorise to AVX2/FMA; that decides the ratio against LAPACK). GCC 12
# reports false maybe-uninitialized positives inside Eigen at -march=native, hence the -Wno.
option(WALKER_BENCH_NATIVE "Build the benchmarks with -march=native" ON)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native WALKER_HAVE_MARCH_NATIVE)
# Every benchmarks/bench_*.cpp is its own google-benchmark program.
file(GLOB WALKER_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${WALKER_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE walker::walker walker_warnings benchmark::benchmark)
  # the random models of the tests (tests/cpp/hexapod_model_util.hpp) are the benchmarks' too
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/cpp)
  if(WALKER_BENCH_NATIVE AND WALKER_HAVE_MARCH_NATIVE)
    target_compile_options(${name} PRIVATE -march=native
                           $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  endif()
endforeach()
