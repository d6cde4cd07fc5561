# Helper programs for benchmarks and tests (not part of the ptvr command).
add_executable(ptvr_make_grid make_grid.cpp)
target_link_libraries(ptvr_make_grid PRIVATE ptvr_io ptvr_sort ptvr_core ptvr_warnings)
set_target_properties(ptvr_make_grid PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")

# A synthetic time series on a real mesh, for `ptvr play` tests and benchmarks.
add_executable(ptvr_make_series make_series.cpp)
target_link_libraries(ptvr_make_series PRIVATE ptvr_io ptvr_core ptvr_warnings)
set_target_properties(ptvr_make_series PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")

if(PTVR_BUILD_TESTS)
  # The module layering (tools/check-layers.sh holds the order): no module includes a
  # module above it, GL-free modules include no GL. The self-test plants two violations.
  add_test(NAME layers.includes COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/check-layers.sh"
    "${PROJECT_SOURCE_DIR}")
  add_test(NAME layers.self_test COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/check-layers.sh" --self-test)
  set_tests_properties(layers.includes layers.self_test PROPERTIES LABELS cpu)
endif()
