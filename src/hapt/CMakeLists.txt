# HAPT: the projected-tetrahedra renderer (Maximo et al. 2010) with exact segments.
# ptvr_hapt_math is GL-free and header-only: the Shirley–Tuchman classification
# (ProjectionClass.h), unit-tested on the CPU and mirrored by shaders/hapt_classify.glsl.
# Culling and segment integration, which any renderer shares, are in culling/ and
# integration/.
add_library(ptvr_hapt_math INTERFACE)
target_include_directories(ptvr_hapt_math INTERFACE "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(ptvr_hapt_math INTERFACE glm::glm)

# The GL renderer: the stages (stages/) and one draw call per frame (shaders/hapt.vert,
# hapt_exact.geom or hapt_fan.geom, hapt.frag).
add_library(ptvr_hapt STATIC HaptRenderer.cpp HaptVariant.cpp HaptDraw.cpp CellProjection.cpp
  CpuProjection.cpp)
target_include_directories(ptvr_hapt PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(ptvr_hapt PUBLIC ptvr_render ptvr_stages ptvr_hapt_math PRIVATE ptvr_gl OpenMP::OpenMP_CXX
  ptvr_sort ptvr_warnings)

# The parameters "hapt" takes (interp, integrate, cull): the declaration and its parse
# into HaptConfig, side by side (renderers/Builtin.cpp registers them).
target_sources(ptvr_hapt PRIVATE HaptParams.cpp)
