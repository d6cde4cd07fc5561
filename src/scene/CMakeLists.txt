# Scene construction: the options every front end shares (ViewOptions) and makeScene(),
# GL-free. The CLI (ptvr_cli_options adds them as CLI11 options) and the bench (its scene
# files) both build scenes through this one library; ViewArgs prints a scene back as options.
add_library(ptvr_scene STATIC ViewOptions.cpp OptionParse.cpp ViewArgs.cpp)
target_include_directories(ptvr_scene PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(ptvr_scene PUBLIC ptvr_io ptvr_render ptvr_sort ptvr_core glm::glm PRIVATE ptvr_warnings)
# The text of --iso and --light, parsed into core's IsoSurface and Light.
target_sources(ptvr_scene PRIVATE IsoOptionText.cpp)
# The shared options as one table (the CLI's options and Python's keywords are made from
# it) and the one frame path `ptvr render` and Python's ptvr.render share.
target_sources(ptvr_scene PRIVATE OptionTable.cpp FrameRenderer.cpp BrickCacheBuild.cpp)
