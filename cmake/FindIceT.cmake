# IceT, the sort-last compositing engine ParaView and VisIt use (issue #19). Debian ships
# it inside ParaView: the libraries libvtkIceTCore-pv<version> and libvtkIceTMPI-pv<version>
# (package paraview), their headers in <prefix>/include/paraview-<version>/vtkicet/src/include
# (package paraview-dev). Found by pattern under the system prefixes, so no ParaView version
# is written here, and ParaView's own CMake package (which would bring a second VTK) is not
# loaded. Defines IceT_FOUND and the imported targets IceT::Core and IceT::MPI.
set(_icet_dirs "")
foreach(prefix IN LISTS CMAKE_PREFIX_PATH CMAKE_SYSTEM_PREFIX_PATH)
  file(GLOB _found LIST_DIRECTORIES true "${prefix}/include/paraview-*/vtkicet/src/include"
    "${prefix}/include/vtkicet/src/include" "${prefix}/include/IceT")
  list(APPEND _icet_dirs ${_found})
endforeach()
find_path(IceT_INCLUDE_DIR IceT.h HINTS ${_icet_dirs})
set(_icet_names "")
foreach(prefix IN LISTS CMAKE_PREFIX_PATH CMAKE_SYSTEM_PREFIX_PATH)
  file(GLOB _libs "${prefix}/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libvtkIceTCore-pv*.so" "${prefix}/lib/libvtkIceTCore-pv*.so")
  foreach(lib IN LISTS _libs)
    get_filename_component(_name "${lib}" NAME_WLE)
    string(REGEX REPLACE "^lib" "" _name "${_name}")
    list(APPEND _icet_names "${_name}")
  endforeach()
endforeach()
list(REMOVE_DUPLICATES _icet_names)
find_library(IceT_CORE_LIBRARY NAMES ${_icet_names} IceTCore)
string(REPLACE "IceTCore" "IceTMPI" _icet_mpi_names "${_icet_names}")
find_library(IceT_MPI_LIBRARY NAMES ${_icet_mpi_names} IceTMPI)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(IceT REQUIRED_VARS IceT_INCLUDE_DIR IceT_CORE_LIBRARY IceT_MPI_LIBRARY)
if(IceT_FOUND AND NOT TARGET IceT::Core)
  add_library(IceT::Core UNKNOWN IMPORTED)
  set_target_properties(IceT::Core PROPERTIES IMPORTED_LOCATION "${IceT_CORE_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${IceT_INCLUDE_DIR}")
  add_library(IceT::MPI UNKNOWN IMPORTED)
  set_target_properties(IceT::MPI PROPERTIES IMPORTED_LOCATION "${IceT_MPI_LIBRARY}"
    INTERFACE_LINK_LIBRARIES IceT::Core)
endif()
mark_as_advanced(IceT_INCLUDE_DIR IceT_CORE_LIBRARY IceT_MPI_LIBRARY)
