# Bricks: the k-d partition of a mesh into disjoint boxes, cells clipped exactly at the
# planes (TetClip, PlaneSplit), sized by a budget; GL-free, between io and the scene.
add_library(ptvr_bricks STATIC BrickBudget.cpp PlaneSplit.cpp BrickPartition.cpp BrickReport.cpp
  BrickResidency.cpp BrickScreen.cpp)
target_include_directories(ptvr_bricks PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(ptvr_bricks PUBLIC ptvr_core glm::glm OpenMP::OpenMP_CXX PRIVATE ptvr_warnings)
