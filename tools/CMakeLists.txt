# Helper programs for benchmarks and tests (not part of the ptvr command).
add_executable(ptvr_make_grid make_grid.cpp)
target_link_libraries(ptvr_make_grid PRIVATE ptvr_io ptvr_sort ptvr_core ptvr_warnings)
set_target_properties(ptvr_make_grid PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")

# A synthetic time series on a real mesh, for `ptvr play` tests and benchmarks.
add_executable(ptvr_make_series make_series.cpp)
target_link_libraries(ptvr_make_series PRIVATE ptvr_io ptvr_core ptvr_warnings)
set_target_properties(ptvr_make_series PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
