# Test binaries, one per module. Labels: cpu (no GL), gl (needs a GL context), slow.
# Tests find the shared meshes through PTVR_SHARED_MESHES (../shared/meshes-src beside
# the checkout) and write failure artefacts under PTVR_TEST_OUTPUT.
set(PTVR_SHARED_MESHES "${PROJECT_SOURCE_DIR}/../shared/meshes-src" CACHE PATH
  "Folder of the team's shared real meshes")
set(PTVR_TEST_OUTPUT "${PROJECT_BINARY_DIR}/test-output")
file(MAKE_DIRECTORY "${PTVR_TEST_OUTPUT}")

# ptvr_add_test(<name> LABELS <l>... SOURCES <s>... LIBS <l>...)
function(ptvr_add_test name)
  cmake_parse_arguments(ARG "" "PREFIX" "LABELS;SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main ptvr_warnings)
  target_compile_definitions(${name} PRIVATE
    PTVR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PTVR_SHARED_MESHES="${PTVR_SHARED_MESHES}"
    PTVR_TEST_OUTPUT="${PTVR_TEST_OUTPUT}")
  # PREFIX: for a second build of the same sources (its test names would repeat).
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60 TEST_PREFIX "${ARG_PREFIX}")
endfunction()

# ptvr_cli_error(<name> <regex> <ptvr arguments>...): `ptvr <arguments>` must fail with a
# clear message matching <regex> and a non-zero exit (tests/cli/expect_error.cmake).
function(ptvr_cli_error name regex)
  add_test(NAME cli.error.${name} COMMAND "${CMAKE_COMMAND}" "-DPTVR=$<TARGET_FILE:ptvr>"
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} "-DREGEX=${regex}" "-DARGS=${ARGN}"
    -P "${PROJECT_SOURCE_DIR}/tests/cli/expect_error.cmake")
  set_tests_properties(cli.error.${name} PROPERTIES LABELS cpu)
endfunction()

foreach(dir core io bricks gl image render reference raycast culling integration stages hapt sort scene iso stability play fuzz bench cli mpi viewer python)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
