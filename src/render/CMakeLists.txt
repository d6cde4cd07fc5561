# The renderer interface, the registry and the parameter declarations.
add_library(ptvr_render STATIC Renderer.cpp RendererParams.cpp)
target_include_directories(ptvr_render PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(ptvr_render PUBLIC ptvr_core PRIVATE ptvr_warnings)

# registerBuiltinRenderers(): links every renderer library, so it is a target of its own
# (the renderer libraries depend on ptvr_render for the interface; this avoids a cycle).
# Front ends (CLI, bench, viewer) link this one.
add_library(ptvr_builtin_renderers STATIC Builtin.cpp)
target_link_libraries(ptvr_builtin_renderers PUBLIC ptvr_render PRIVATE ptvr_reference ptvr_hapt ptvr_warnings)
