find_package(benchmark REQUIRED)
# Every benchmarks/bench_*.cpp is its own google-benchmark program.
file(GLOB WALKER_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${WALKER_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE walker::walker walker_warnings benchmark::benchmark)
endforeach()
