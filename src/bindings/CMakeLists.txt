find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

# One translation unit per domain, so the bindings compile in parallel.
pybind11_add_module(_core MODULE
  module.cpp arrays.cpp errors.cpp poly.cpp ode.cpp linalg.cpp hexapod.cpp hexapod_simulate.cpp hexapod_physical.cpp
  biped.cpp biped_balancer.cpp locus.cpp)
# the compiled instances: the binding TUs compile none of the analyses' bodies
if(TARGET walker::compiled)
  target_link_libraries(_core PRIVATE walker::compiled walker_warnings walker_ubsan)
else()
  target_link_libraries(_core PRIVATE walker::walker walker_warnings walker_ubsan)
endif()
target_compile_definitions(_core PRIVATE WALKER_VERSION_STRING="${PROJECT_VERSION}")

if(NOT WALKER_SUNDIALS_STATIC)
  # A SUNDIALS outside the system's library directories needs an explicit RPATH: CMake
  # strips the build RPATH on install, and INSTALL_RPATH_USE_LINK_PATH skips such paths.
  foreach(_lib cvode nvecserial)
    if(TARGET SUNDIALS::${_lib}_shared)
      get_target_property(_so SUNDIALS::${_lib}_shared LOCATION)
      get_filename_component(_dir "${_so}" DIRECTORY)
      if(NOT _dir IN_LIST CMAKE_CXX_IMPLICIT_LINK_DIRECTORIES)
        set_property(TARGET _core APPEND PROPERTY INSTALL_RPATH "${_dir}")
      endif()
    endif()
  endforeach()
endif()

install(TARGETS _core LIBRARY DESTINATION walker)
