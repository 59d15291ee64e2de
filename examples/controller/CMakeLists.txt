# A controller project that links walker the way users do, in both styles:
#   controller           header-only: find_package(walker) + walker::walker; the analyses it
#                        calls are compiled in its own translation units
#   controller_compiled  the same sources against walker::compiled, the precompiled double
#                        instances (WALKER_PRECOMPILED: its TUs compile none of those bodies)
cmake_minimum_required(VERSION 3.18)
project(walker_controller_example LANGUAGES CXX)
find_package(walker 0.1 CONFIG REQUIRED)
set(_sources main.cpp isotropic_mode.cpp online_loop.cpp alloc_count.cpp)
add_executable(controller ${_sources})
target_link_libraries(controller PRIVATE walker::walker)
add_executable(controller_compiled ${_sources})
target_link_libraries(controller_compiled PRIVATE walker::compiled)
foreach(t controller controller_compiled)
  target_compile_options(${t} PRIVATE -Wall -Wextra -Wpedantic)
  # Without a build type the example is optimised with assertions kept (see below).
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    target_compile_options(${t} PRIVATE -O2)
  endif()
endforeach()
# The online loop proves that it does not allocate: alloc_count.cpp counts operator new and
# malloc. The header-only build adds Eigen's own check, an eigen_assert (off under NDEBUG) that
# needs EIGEN_RUNTIME_NO_MALLOC in every translation unit that runs Eigen code, so not in the
# compiled build (the library's TUs are compiled without it; mixing would break the ODR).
target_compile_definitions(controller PRIVATE EIGEN_RUNTIME_NO_MALLOC)
