# The sorters that need a GL context (compute shaders): a target of their own, so that
# ptvr_sort stays GL-free. registerGlSorters() (GlSorters.h) adds them by name to the one
# sorter registry; front ends call it where they register the built-in renderers.
add_library(ptvr_sort_gl STATIC BitonicSorter.cpp GlSorters.cpp)
target_include_directories(ptvr_sort_gl PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(ptvr_sort_gl PUBLIC ptvr_sort ptvr_gl ptvr_core PRIVATE ptvr_warnings)

if(PTVR_BUILD_BENCHMARKS)
  # The GL compute sorter needs a context: its own program (`ptvr_bitonic_bench`).
  add_executable(ptvr_bitonic_bench bench/BitonicBench.cpp)
  target_link_libraries(ptvr_bitonic_bench PRIVATE ptvr_sort_gl benchmark::benchmark ptvr_warnings)
endif()
