# The Python front end: `import ptvr` (module _ptvr, pybind11) and the package around it
# (ptvr/*.py). Built when PTVR_BUILD_PYTHON is on and pybind11 is found (Debian's
# pybind11-dev); `pip install .` builds this directory through scikit-build-core
# (pyproject.toml). The interpreter is Debian's /usr/bin/python3 unless Python_EXECUTABLE
# says otherwise (a pyenv python3 on the PATH often has no NumPy).
if(NOT PTVR_BUILD_PYTHON)
  return()
endif()
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "ptvr: pybind11 not found (apt-get install pybind11-dev): no Python module")
  return()
endif()
message(STATUS "ptvr: Python module for ${Python_EXECUTABLE} (${Python_VERSION})")

# A shared module links the static libraries: they must be position-independent. Only
# the libraries get -fPIC (the executables keep their flags and their ccache entries).
# Every library the module links, directly or through another (a renderer library new to
# ptvr_builtin_renderers belongs here too, or the module fails to link).
set(ptvr_python_libs ptvr_core ptvr_io ptvr_gl ptvr_image ptvr_culling ptvr_integration ptvr_sort
  ptvr_sort_gl ptvr_render ptvr_stages ptvr_scene ptvr_reference ptvr_hapt ptvr_raycast ptvr_bricks
  ptvr_builtin_renderers ptvr_play ptvr_bench)
foreach(lib IN LISTS ptvr_python_libs ITEMS ptvr_presets ptvr_shaders)
  if(TARGET ${lib})
    set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
endforeach()

pybind11_add_module(_ptvr Module.cpp MeshArrays.cpp RenderThread.cpp Bindings.cpp Extras.cpp)
target_include_directories(_ptvr PRIVATE "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(_ptvr PRIVATE ${ptvr_python_libs} ptvr_warnings)
# In the build tree the package is build/<preset>/python/ptvr: the .py files beside the
# module, so PYTHONPATH=build/release/python imports it (the tests do).
set(PTVR_PYTHON_DIR "${PROJECT_BINARY_DIR}/python" CACHE INTERNAL "")
set_target_properties(_ptvr PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${PTVR_PYTHON_DIR}/ptvr")
file(GLOB ptvr_python_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/ptvr/*.py")
foreach(file IN LISTS ptvr_python_sources)
  get_filename_component(name "${file}" NAME)
  configure_file("${file}" "${PTVR_PYTHON_DIR}/ptvr/${name}" COPYONLY)
endforeach()
set(PTVR_PYTHON_EXECUTABLE "${Python_EXECUTABLE}" CACHE INTERNAL "")

# `pip install .`: the module and the package only (component python).
install(TARGETS _ptvr LIBRARY DESTINATION ptvr COMPONENT python)
install(FILES ${ptvr_python_sources} DESTINATION ptvr COMPONENT python)
