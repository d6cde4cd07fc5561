# HAPT: the projected-tetrahedra renderer (Maximo et al. 2010) with exact segments.
# ptvr_hapt_math is GL-free (partial pre-integration, Shirley–Tuchman classification,
# segment splitting at transfer-function breakpoints, empty-space culling) and
# unit-tested on the CPU; the GLSL in shaders/hapt*.glsl mirrors it. The classic
# (s_front, s_back, length) pre-integration table is built with OpenMP.
add_library(ptvr_hapt_math STATIC PartialPreintegration.cpp SegmentIntegration.cpp
  EmptySpaceCulling.cpp PreintegrationTable.cpp)
target_include_directories(ptvr_hapt_math PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(ptvr_hapt_math PUBLIC ptvr_core glm::glm PRIVATE OpenMP::OpenMP_CXX
  ptvr_warnings)

# The GL renderer: one draw call per frame (shaders/hapt.vert, hapt.geom, hapt.frag).
add_library(ptvr_hapt STATIC HaptRenderer.cpp)
target_include_directories(ptvr_hapt PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(ptvr_hapt PUBLIC ptvr_render ptvr_hapt_math PRIVATE ptvr_gl ptvr_sort
  ptvr_warnings)

# Frustum culling of cell blocks (GL-free; wired into HaptRenderer per view).
target_sources(ptvr_hapt_math PRIVATE FrustumCulling.cpp)

# The parameters "hapt" takes (interp, integrate, cull): the declaration and its parse
# into HaptConfig, side by side (renderers/Builtin.cpp registers them).
target_sources(ptvr_hapt PRIVATE HaptParams.cpp)
