# Finds walker's dependencies. Used both by the build tree and by the installed
# walkerConfig.cmake, so a consumer's find_package(walker) finds exactly what walker
# was built against (the installed config records WALKER_SUNDIALS_SOLVER/_STATIC).
#
#   WALKER_WITH_SUNDIALS    look for SUNDIALS at all: OFF for a consumer of walker::core only
#                           (the installed config sets it from the requested components)
#   WALKER_SUNDIALS_SOLVER  cvode (default) or cvodes: CVODES is a superset of CVODE with the
#                           same API; some SUNDIALS distributions ship only CVODES.
#   WALKER_SUNDIALS_STATIC  link SUNDIALS' static libraries (wheels: no runtime dependency).

# In the installed config (walker_CONFIG_MODE) find_dependency() forwards QUIET/REQUIRED
# and reports failure through walker_FOUND; in the build tree a plain REQUIRED find.
include(CMakeFindDependencyMacro)
macro(_walker_find)
  if(walker_CONFIG_MODE)
    find_dependency(${ARGN})
  else()
    find_package(${ARGN} REQUIRED)
  endif()
endmacro()

if(NOT DEFINED WALKER_WITH_SUNDIALS)
  set(WALKER_WITH_SUNDIALS ON)
endif()
if(NOT WALKER_SUNDIALS_SOLVER)
  set(WALKER_SUNDIALS_SOLVER cvode)
endif()
if(NOT WALKER_SUNDIALS_SOLVER MATCHES "^(cvode|cvodes)$")
  message(FATAL_ERROR "WALKER_SUNDIALS_SOLVER must be cvode or cvodes, got '${WALKER_SUNDIALS_SOLVER}'")
endif()
set(_walker_sundials_components ${WALKER_SUNDIALS_SOLVER} nvecserial sunmatrixdense sunlinsoldense)

_walker_find(Eigen3 3.3 NO_MODULE)
_walker_find(Threads)
if(WALKER_WITH_SUNDIALS)
  # No version argument: SUNDIALS' version file is SameMajorVersion, so "6" would reject
  # 7.x (and a range is rejected too). The version is checked by hand below.
  _walker_find(SUNDIALS COMPONENTS ${_walker_sundials_components})
  if(DEFINED SUNDIALS_VERSION AND SUNDIALS_VERSION VERSION_LESS 6.0)
    message(FATAL_ERROR "walker needs SUNDIALS >= 6.0, found ${SUNDIALS_VERSION}")
  endif()
endif()

if(NOT COMMAND walker_link_sundials)
  # The SUNDIALS CVODE libraries (and WALKER_USE_CVODES) on an INTERFACE target.
  function(walker_link_sundials target)
    set(_libs)
    foreach(_c ${_walker_sundials_components})
      if(WALKER_SUNDIALS_STATIC AND TARGET SUNDIALS::${_c}_static)
        list(APPEND _libs SUNDIALS::${_c}_static)
      elseif(TARGET SUNDIALS::${_c})
        list(APPEND _libs SUNDIALS::${_c})
      elseif(TARGET SUNDIALS::${_c}_shared)
        list(APPEND _libs SUNDIALS::${_c}_shared)
      elseif(TARGET SUNDIALS::${_c}_static)
        list(APPEND _libs SUNDIALS::${_c}_static)
      else()
        message(FATAL_ERROR "SUNDIALS provides no target for component ${_c}")
      endif()
    endforeach()
    target_link_libraries(${target} INTERFACE ${_libs})
    if(WALKER_SUNDIALS_SOLVER STREQUAL "cvodes")
      target_compile_definitions(${target} INTERFACE WALKER_USE_CVODES)
    endif()
  endfunction()
endif()
