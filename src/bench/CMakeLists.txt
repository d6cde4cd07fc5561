# `ptvr bench`: scenes from JSON × every renderer/sorter/parameter mode, time per phase,
# error against the cached exact reference, CSV/JSON (tools/plot_bench.py plots them).
# Scenes are built by scene::makeScene/loadMesh (ptvr_scene), as `ptvr render` does;
# playback scenes play a series through ptvr_play, as `ptvr play` does.
add_library(ptvr_bench STATIC Statistics.cpp SceneFile.cpp Modes.cpp ReferenceCache.cpp ConsoleTable.cpp
  BenchRunner.cpp Results.cpp Defaults.cpp)
target_include_directories(ptvr_bench PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(ptvr_bench PUBLIC ptvr_scene ptvr_play ptvr_render ptvr_image ptvr_io ptvr_sort ptvr_core nlohmann_json::nlohmann_json PRIVATE ptvr_warnings)
target_compile_definitions(ptvr_bench PRIVATE PTVR_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
