ptvr_add_test(raycast_renderer_test LABELS cpu
  SOURCES RaycastRendererTest.cpp
  LIBS ptvr_raycast ptvr_reference)
# The walk variants side by side (not a test): build/release/tests/raycast/ptvr_raycast_bench.
add_executable(ptvr_raycast_bench RaycastBench.cpp)
target_link_libraries(ptvr_raycast_bench PRIVATE ptvr_raycast ptvr_scene ptvr_warnings)
