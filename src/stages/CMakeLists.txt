# The renderer stages: the parts of a frame that any renderer drawing a tetrahedral mesh
# with GL shares, one concept per file, each keyed by what it depends on
# (StageCache.h) and timed as a named phase (Phase.h):
#   MeshUpload      positions, cells, double-buffered scalars, gradients
#   SceneUniforms   transfer function and iso-surface uniform blocks
#   VisibleSet      empty-space and frustum culling → cell list with a version (GL-free)
#   OrderStage      sorter prepare, reuse, filter → order buffer
#   IntegrationTables  Ψ and pre-integration tables as textures
#   ProgramCache    shader variant → program
# Below the renderers (hapt/ links this; a second renderer links it without ptvr_hapt).
add_library(ptvr_stages STATIC GpuBuffer.cpp MeshUpload.cpp SceneUniforms.cpp VisibleSet.cpp
  OrderStage.cpp IntegrationTables.cpp ProgramCache.cpp)
target_include_directories(ptvr_stages PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(ptvr_stages PUBLIC ptvr_core ptvr_render ptvr_gl ptvr_sort ptvr_culling
  ptvr_integration glm::glm PRIVATE ptvr_warnings)
