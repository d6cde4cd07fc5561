# Visibility sorters: one per file behind sort/Sorter.h, created by name (SorterRegistry).
# ptvr_sort is GL-free (the CPU sorters, the registry, depth keys, the visibility check);
# the GL compute sorters are ptvr_sort_gl (sort/gl), registered into the same registry.
add_library(ptvr_sort STATIC
  Sorter.cpp SorterRegistry.cpp VisibilityCheck.cpp DepthKeys.cpp RadixSort.cpp
  StdSorter.cpp RadixSorter.cpp MpvoncSorter.cpp)
# Includes read "sort/Sorter.h", so the repository root is on the path.
target_include_directories(ptvr_sort PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(ptvr_sort PUBLIC ptvr_core PRIVATE OpenMP::OpenMP_CXX ptvr_warnings)
ptvr_forbid_links(ptvr_sort "^ptvr_(gl|shaders|sort_gl)$" "^PkgConfig::(EGL|OSMESA|GLFW)$")

add_subdirectory(gl)

if(PTVR_BUILD_BENCHMARKS)
  # A benchmark program, not a test: run it by hand (see the comment at its top).
  add_executable(ptvr_sort_bench bench/SortBench.cpp)
  target_link_libraries(ptvr_sort_bench PRIVATE ptvr_sort benchmark::benchmark ptvr_warnings)
endif()
