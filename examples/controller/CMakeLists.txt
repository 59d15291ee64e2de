# A controller project that links walker the way users do: find_package + walker::walker.
cmake_minimum_required(VERSION 3.18)
project(walker_controller_example LANGUAGES CXX)
find_package(walker 0.1 CONFIG REQUIRED)
add_executable(controller main.cpp isotropic_mode.cpp online_loop.cpp alloc_count.cpp)
target_link_libraries(controller PRIVATE walker::walker)
target_compile_options(controller PRIVATE -Wall -Wextra -Wpedantic)
# The online loop proves that it does not allocate: alloc_count.cpp counts operator new, and
# Eigen's own check (its allocations go through std::malloc) needs EIGEN_RUNTIME_NO_MALLOC in
# every translation unit. That check is an eigen_assert, off under NDEBUG: without a build
# type the example is optimised with assertions kept (the program fails if the check is off).
target_compile_definitions(controller PRIVATE EIGEN_RUNTIME_NO_MALLOC)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  target_compile_options(controller PRIVATE -O2)
endif()
