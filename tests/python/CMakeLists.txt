# The Python module's pytest suites, one CTest per file, run with the interpreter the
# module was built for and the package in the build tree (PYTHONPATH). They need pytest
# (python3-pytest); the PyVista and meshio tests skip, saying so, where those are missing.
if(NOT TARGET _ptvr)
  return()
endif()
execute_process(COMMAND "${PTVR_PYTHON_EXECUTABLE}" -c "import pytest, numpy"
  RESULT_VARIABLE ptvr_no_pytest OUTPUT_QUIET ERROR_QUIET)
if(NOT ptvr_no_pytest EQUAL 0)
  message(STATUS "ptvr: no pytest/numpy for ${PTVR_PYTHON_EXECUTABLE}: Python tests not added "
                 "(apt-get install python3-pytest python3-numpy)")
  return()
endif()
file(GLOB ptvr_pytests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(file IN LISTS ptvr_pytests)
  get_filename_component(name "${file}" NAME_WE)
  string(REGEX REPLACE "^test_" "" name "${name}")
  add_test(NAME python.${name}
    COMMAND "${PTVR_PYTHON_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${file}"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties(python.${name} PROPERTIES LABELS gl ENVIRONMENT
    "PYTHONPATH=${PTVR_PYTHON_DIR};PTVR_EXE=$<TARGET_FILE:ptvr>;PTVR_MAKE_SERIES=$<TARGET_FILE:ptvr_make_series>;PTVR_SOURCE_DIR=${PROJECT_SOURCE_DIR};PTVR_TEST_OUTPUT=${PTVR_TEST_OUTPUT}/python;PYTHONDONTWRITEBYTECODE=1")
endforeach()
