# A controller project that links walker the way users do: find_package + walker::walker.
cmake_minimum_required(VERSION 3.18)
project(walker_controller_example LANGUAGES CXX)
find_package(walker 0.1 CONFIG REQUIRED)
add_executable(controller main.cpp)
target_link_libraries(controller PRIVATE walker::walker)
target_compile_options(controller PRIVATE -Wall -Wextra -Wpedantic)
