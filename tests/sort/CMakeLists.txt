# SorterTest registers the GL sorters (ptvr_sort_gl) as the front ends do, so the registry
# tests see every sorter; the CPU build runs only the sorters that need no context.
ptvr_add_test(ptvr_sort_test LABELS cpu
  SOURCES SorterTest.cpp MpvoncSorterTest.cpp KeySortTest.cpp VisibilityCheckTest.cpp
  LIBS ptvr_sort ptvr_sort_gl)
# The GL compute sorter, on every headless backend (needs a context: label gl).
ptvr_add_test(ptvr_sort_bitonic_test LABELS gl SOURCES BitonicSorterGLTest.cpp LIBS ptvr_sort_gl)
# The same shared suite against the sorters that need a GL context (bitonic).
ptvr_add_test(ptvr_sort_suite_gl_test LABELS gl SOURCES SorterTest.cpp LIBS ptvr_sort_gl ptvr_gl)
target_compile_definitions(ptvr_sort_suite_gl_test PRIVATE PTVR_SORTER_SUITE_GL)
# ptvr_sort on its own, without ptvr_sort_gl: it links, offers the CPU sorters, and says
# which ones are valid when asked for bitonic (the GL-free half of the layering check;
# tools/check-layers.sh and cmake/LinkChecks.cmake are the other halves).
ptvr_add_test(ptvr_sort_gl_free_test LABELS cpu SOURCES SortWithoutGLTest.cpp LIBS ptvr_sort)
