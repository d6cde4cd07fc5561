# Culling, GL-free: which cells can contribute to the image. Empty-space culling (cells
# whose scalar range is transparent under the transfer function) and frustum culling of
# cell blocks; stages/VisibleSet applies both per frame for the renderers.
add_library(ptvr_culling STATIC EmptySpaceCulling.cpp FrustumCulling.cpp)
target_include_directories(ptvr_culling PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(ptvr_culling PUBLIC ptvr_core glm::glm PRIVATE ptvr_warnings)
