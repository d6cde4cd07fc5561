# registerBuiltinRenderers(): links every renderer library, so it sits above them (the
# renderer libraries depend on ptvr_render for the interface; this avoids a cycle).
# Front ends (CLI, bench tests, viewer) link this one.
# DefaultChoice: what `--renderer auto` draws with (probes the GL device through ptvr_gl).
add_library(ptvr_builtin_renderers STATIC Builtin.cpp DefaultChoice.cpp)
target_include_directories(ptvr_builtin_renderers PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(ptvr_builtin_renderers PUBLIC ptvr_render PRIVATE ptvr_reference ptvr_hapt ptvr_raycast
  ptvr_gl ptvr_warnings)
