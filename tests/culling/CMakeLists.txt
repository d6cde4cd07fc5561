# Empty-space culling against the transfer function's exact opacity, and frustum culling
# of cell blocks against the clip volume (GL-free).
ptvr_add_test(culling_test LABELS cpu
  SOURCES EmptySpaceCullingTest.cpp FrustumCullingTest.cpp
  LIBS ptvr_culling)
# sort/testing/SyntheticMeshes.h (header-only) sits under the repository root.
target_include_directories(culling_test PRIVATE "${PROJECT_SOURCE_DIR}")
