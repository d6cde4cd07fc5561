# Bricks: the k-d partition of a mesh into disjoint boxes, cells clipped exactly at the
# planes (TetClip, PlaneSplit), sized by a budget; the brick cache on disk (BrickCache)
# and the reader thread that streams bricks from it (BrickPrefetch). GL-free, between io
# and the scene.
add_library(ptvr_bricks STATIC BrickBudget.cpp PlaneSplit.cpp BrickPartition.cpp BrickReport.cpp
  BrickResidency.cpp BrickScreen.cpp BrickCache.cpp BrickCacheFormat.cpp BrickCacheWrite.cpp BrickPrefetch.cpp)
target_include_directories(ptvr_bricks PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(ptvr_bricks PUBLIC ptvr_core ptvr_io glm::glm OpenMP::OpenMP_CXX
  PRIVATE ptvr_warnings nlohmann_json::nlohmann_json PkgConfig::XXHASH)
