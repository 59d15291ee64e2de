find_package(Catch2 REQUIRED)
include(Catch)

# Every tests/cpp/test_*.cpp is one translation unit of walker_tests (parallel compile).
file(GLOB WALKER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(walker_tests ${WALKER_TEST_SOURCES})
target_link_libraries(walker_tests PRIVATE walker::walker walker_warnings Catch2::Catch2WithMain)
catch_discover_tests(walker_tests)

# SUNDIALS 7 compatibility stage only: see tests/compat/sundials4py_shim.cpp.
option(WALKER_TEST_SUNDIALS4PY_SHIM "Link the sundials4py destroy-hook shim (SUNDIALS 7 stage)" OFF)
if(WALKER_TEST_SUNDIALS4PY_SHIM)
  target_sources(walker_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/compat/sundials4py_shim.cpp)
endif()
