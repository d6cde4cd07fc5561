# The renderer interface, the registry and the parameter declarations, and the bricked
# renderer that draws any of them brick by brick. Registration of
# the built-in renderers lives above the renderers (src/renderers), not here.
add_library(ptvr_render STATIC Renderer.cpp RendererParams.cpp BrickedRenderer.cpp)
target_include_directories(ptvr_render PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(ptvr_render PUBLIC ptvr_core ptvr_bricks PRIVATE ptvr_warnings)
