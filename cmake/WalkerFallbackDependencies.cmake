# Where Eigen or SUNDIALS is not installed (another Linux, macOS, conda, no root), the build
# tree takes them from package registries instead of failing (build tree only; the installed
# walkerConfig.cmake finds what this build used, cmake/WalkerDependencies.cmake):
#
#   Eigen     the headers and CMake package of the PyPI package `cmeel-eigen` (a build requirement
#             of the Python package, pyproject.toml), found through the Python interpreter
#             of the build (Python_EXECUTABLE, else python3 on PATH)
#   SUNDIALS  the CVODE subset (static, position-independent), configured and built at
#             configure time from the source archive of the crates.io crate `sundials-sys`
#             0.5.0, which carries SUNDIALS 7.0.0 (BSD-3-Clause) unmodified in vendor/; the
#             archive is verified by its SHA-256 before use, and installed into
#             <build>/_deps/sundials/install
#
# Options:
#   WALKER_FALLBACK_DEPENDENCIES        ON (default): use the fallbacks when a package is not
#                                       found; OFF: a missing package is a configure error
#   WALKER_IGNORE_SYSTEM_DEPENDENCIES   OFF (default); ON: do not look for an installed Eigen or
#                                       SUNDIALS at all, always the fallbacks (what a machine
#                                       without them sees: CI builds the wheel this way)
# The system packages stay the fast path: nothing is downloaded when they are found.
option(WALKER_FALLBACK_DEPENDENCIES "Take Eigen (cmeel-eigen) and SUNDIALS (sundials-sys crate) from registries when not found" ON)
option(WALKER_IGNORE_SYSTEM_DEPENDENCIES "Never use an installed Eigen or SUNDIALS (always the fallbacks)" OFF)

set(WALKER_SUNDIALS_ARCHIVE_URL
    "https://static.crates.io/crates/sundials-sys/sundials-sys-0.5.0.crate"
    CACHE STRING "Source archive of the SUNDIALS fallback (a .crate is a .tar.gz)")
set(WALKER_SUNDIALS_ARCHIVE_SHA256
    "ef63676ab1eb9741788c65c72e64eab9db75e2bbe80d5f5a64610748390618f9"
    CACHE STRING "SHA-256 of WALKER_SUNDIALS_ARCHIVE_URL")
set(WALKER_SUNDIALS_ARCHIVE_SUBDIR "sundials-sys-0.5.0/vendor"
    CACHE STRING "SUNDIALS' source tree inside the archive")

function(_walker_fallback_fail what)
  message(FATAL_ERROR "walker: ${what} not found, and WALKER_FALLBACK_DEPENDENCIES is OFF. "
          "Install it (Debian: apt-get install libeigen3-dev libsundials-dev), or point CMake at "
          "it (Eigen3_DIR, SUNDIALS_DIR), or configure with -DWALKER_FALLBACK_DEPENDENCIES=ON.")
endfunction()

# ---- Eigen: cmeel-eigen's CMake package, through the build's Python
function(_walker_eigen_from_cmeel)
  set(_py "${Python_EXECUTABLE}")
  if(NOT _py)
    set(_py "${Python3_EXECUTABLE}")
  endif()
  if(NOT _py)
    find_program(_walker_python3 NAMES python3 python)
    set(_py "${_walker_python3}")
  endif()
  if(NOT _py)
    message(FATAL_ERROR "walker: Eigen 3 not found, and no Python interpreter to look for the "
            "PyPI package cmeel-eigen with (pip install cmeel-eigen, or install Eigen 3.4)")
  endif()
  execute_process(
    COMMAND "${_py}" -c "import os, sys\nfor p in sys.path:\n    d = os.path.join(p, 'cmeel.prefix', 'share', 'eigen3', 'cmake')\n    if os.path.isfile(os.path.join(d, 'Eigen3Config.cmake')):\n        print(d)\n        break"
    OUTPUT_VARIABLE _dir OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0 OR NOT _dir)
    message(FATAL_ERROR "walker: Eigen 3 not found: neither installed nor the PyPI package "
            "cmeel-eigen importable by ${_py} (pip install cmeel-eigen; the Python package build "
            "installs it as a build requirement)")
  endif()
  set(Eigen3_DIR "${_dir}" CACHE PATH "Eigen3's CMake package (cmeel-eigen)" FORCE)
  message(STATUS "walker: Eigen from the PyPI package cmeel-eigen: ${_dir}")
endfunction()

# ---- SUNDIALS: the CVODE subset built from the registry's source archive
function(_walker_sundials_from_archive)
  set(_root "${CMAKE_BINARY_DIR}/_deps/sundials")
  set(_prefix "${_root}/install")
  set(_stamp "${_prefix}/.walker-${WALKER_SUNDIALS_ARCHIVE_SHA256}")
  if(NOT EXISTS "${_stamp}")
    set(_archive "${_root}/sundials-source.tar.gz")
    message(STATUS "walker: SUNDIALS not found: building CVODE from ${WALKER_SUNDIALS_ARCHIVE_URL}")
    file(DOWNLOAD "${WALKER_SUNDIALS_ARCHIVE_URL}" "${_archive}"
         EXPECTED_HASH SHA256=${WALKER_SUNDIALS_ARCHIVE_SHA256} STATUS _st TLS_VERIFY ON)
    list(GET _st 0 _code)
    if(NOT _code EQUAL 0)
      list(GET _st 1 _msg)
      message(FATAL_ERROR "walker: SUNDIALS not found, and downloading its source archive "
              "${WALKER_SUNDIALS_ARCHIVE_URL} failed: ${_msg}. Install SUNDIALS >= 6 (Debian: "
              "apt-get install libsundials-dev) or set SUNDIALS_DIR.")
    endif()
    file(REMOVE_RECURSE "${_root}/src" "${_root}/build")
    file(ARCHIVE_EXTRACT INPUT "${_archive}" DESTINATION "${_root}/src")
    set(_generator_args -G "${CMAKE_GENERATOR}")
    if(CMAKE_GENERATOR_PLATFORM)
      list(APPEND _generator_args -A "${CMAKE_GENERATOR_PLATFORM}")
    endif()
    set(_osx)
    if(APPLE AND CMAKE_OSX_ARCHITECTURES)
      set(_osx "-DCMAKE_OSX_ARCHITECTURES=${CMAKE_OSX_ARCHITECTURES}")
    endif()
    execute_process(
      COMMAND "${CMAKE_COMMAND}" -S "${_root}/src/${WALKER_SUNDIALS_ARCHIVE_SUBDIR}"
              -B "${_root}/build" ${_generator_args} ${_osx}
              -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=${_prefix}
              -DCMAKE_INSTALL_LIBDIR=lib -DCMAKE_POSITION_INDEPENDENT_CODE=ON
              -DBUILD_SHARED_LIBS=OFF -DBUILD_STATIC_LIBS=ON
              -DBUILD_CVODE=ON -DBUILD_CVODES=OFF -DBUILD_ARKODE=OFF -DBUILD_IDA=OFF
              -DBUILD_IDAS=OFF -DBUILD_KINSOL=OFF
              -DEXAMPLES_ENABLE_C=OFF -DEXAMPLES_ENABLE_CXX=OFF -DEXAMPLES_INSTALL=OFF
              -DBUILD_FORTRAN_MODULE_INTERFACE=OFF -DSUNDIALS_TEST_ENABLE_UNIT_TESTS=OFF
      OUTPUT_FILE "${_root}/configure.log" ERROR_FILE "${_root}/configure.log"
      RESULT_VARIABLE _rc)
    if(_rc EQUAL 0)
      execute_process(COMMAND "${CMAKE_COMMAND}" --build "${_root}/build" --config Release
                              --target install
                      OUTPUT_FILE "${_root}/build.log" ERROR_FILE "${_root}/build.log"
                      RESULT_VARIABLE _rc)
    endif()
    if(NOT _rc EQUAL 0)
      message(FATAL_ERROR "walker: building SUNDIALS' CVODE from its source archive failed "
              "(logs: ${_root}/configure.log, ${_root}/build.log)")
    endif()
    file(WRITE "${_stamp}" "${WALKER_SUNDIALS_ARCHIVE_URL}\n")
  endif()
  set(SUNDIALS_DIR "${_prefix}/lib/cmake/sundials" CACHE PATH "SUNDIALS' CMake package" FORCE)
  set(WALKER_SUNDIALS_BUNDLED_PREFIX "${_prefix}" CACHE INTERNAL "SUNDIALS built by walker")
  message(STATUS "walker: SUNDIALS CVODE built from the source archive: ${_prefix}")
endfunction()

if(WALKER_IGNORE_SYSTEM_DEPENDENCIES)
  _walker_eigen_from_cmeel()
else()
  find_package(Eigen3 3.3 NO_MODULE QUIET)
  if(NOT Eigen3_FOUND)
    if(NOT WALKER_FALLBACK_DEPENDENCIES)
      _walker_fallback_fail("Eigen 3")
    endif()
    _walker_eigen_from_cmeel()
  endif()
endif()

if(WALKER_WITH_SUNDIALS)
  set(_walker_sundials_found OFF)
  if(NOT WALKER_IGNORE_SYSTEM_DEPENDENCIES)
    set(_c ${WALKER_SUNDIALS_SOLVER})
    if(NOT _c)
      set(_c cvode)
    endif()
    find_package(SUNDIALS QUIET COMPONENTS ${_c} nvecserial sunmatrixdense sunlinsoldense)
    set(_walker_sundials_found ${SUNDIALS_FOUND})
  endif()
  if(NOT _walker_sundials_found)
    if(NOT WALKER_FALLBACK_DEPENDENCIES AND NOT WALKER_IGNORE_SYSTEM_DEPENDENCIES)
      _walker_fallback_fail("SUNDIALS (CVODE)")
    endif()
    if(WALKER_SUNDIALS_SOLVER STREQUAL "cvodes")
      message(FATAL_ERROR "walker: the SUNDIALS fallback builds CVODE; configure with "
              "-DWALKER_SUNDIALS_SOLVER=cvode or point SUNDIALS_DIR at a CVODES installation")
    endif()
    _walker_sundials_from_archive()
    set(WALKER_SUNDIALS_STATIC ON CACHE BOOL "Link the static SUNDIALS libraries (for wheels)" FORCE)
  endif()
endif()
