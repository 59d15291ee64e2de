# A consumer of walker's analyses only (poly, linalg, hexapod, locus): it asks for the `core`
# component, so find_package(walker) does not look for SUNDIALS, links no SUNDIALS library, and
# compiles with SUNDIALS' headers shadowed by #error stand-ins (no_sundials/): any walker header
# it includes that needed SUNDIALS would fail the build. Two programs from one source:
#   core_header_only   walker::core            (the analyses compiled here)
#   core_compiled      walker::core_compiled   (the precompiled double instances)
# scripts/run_tests.sh (stage `example`) configures it with CMAKE_DISABLE_FIND_PACKAGE_SUNDIALS.
cmake_minimum_required(VERSION 3.18)
project(walker_core_consumer LANGUAGES CXX)
find_package(walker 0.1 CONFIG REQUIRED COMPONENTS core)
if(TARGET walker::walker OR TARGET walker::compiled OR SUNDIALS_FOUND)
  message(FATAL_ERROR "find_package(walker COMPONENTS core) brought in the SUNDIALS layer")
endif()
foreach(variant header_only compiled)
  add_executable(core_${variant} main.cpp)
  target_include_directories(core_${variant} BEFORE PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/no_sundials)
  target_compile_options(core_${variant} PRIVATE -Wall -Wextra -Wpedantic)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    target_compile_options(core_${variant} PRIVATE -O2)
  endif()
endforeach()
target_link_libraries(core_header_only PRIVATE walker::core)
target_link_libraries(core_compiled PRIVATE walker::core_compiled)
