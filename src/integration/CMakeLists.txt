# Segment integration, GL-free: partial pre-integration (Ψ, Moreland & Angel 2004), the
# exact colour of a segment split at transfer-function breakpoints, and the classic
# (s_front, s_back, length) pre-integration table, built with OpenMP. Unit-tested on the
# CPU; the GLSL in shaders/hapt_psi.glsl, hapt_transfer.glsl and hapt_preint_table.glsl
# mirrors it, and stages/IntegrationTables puts its tables on the GPU.
add_library(ptvr_integration STATIC PartialPreintegration.cpp SegmentIntegration.cpp
  PreintegrationTable.cpp)
target_include_directories(ptvr_integration PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(ptvr_integration PUBLIC ptvr_core glm::glm PRIVATE OpenMP::OpenMP_CXX
  ptvr_warnings)
