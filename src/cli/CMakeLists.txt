# The shared options (ptvr_scene) as CLI11 options, for every render-like command.
add_library(ptvr_cli_options STATIC Options.cpp)
target_include_directories(ptvr_cli_options PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(ptvr_cli_options PUBLIC ptvr_scene ptvr_bricks ptvr_io ptvr_render ptvr_sort ptvr_core
  CLI11::CLI11 PRIVATE ptvr_warnings)

# The `ptvr` command: thin mains over the libraries.
add_executable(ptvr main.cpp InfoCommand.cpp RenderCommand.cpp ConvertCommand.cpp
  CompareCommand.cpp BenchCommand.cpp PlayCommand.cpp)
target_include_directories(ptvr PRIVATE "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(ptvr PRIVATE ptvr_cli_options ptvr_play ptvr_bench ptvr_io ptvr_image
  ptvr_builtin_renderers ptvr_sort_gl ptvr_sort ptvr_core CLI11::CLI11 ptvr_warnings)
# `ptvr view` when the viewer library is built (PTVR_WITH_GLFW).
if(TARGET ptvr_viewer)
  target_sources(ptvr PRIVATE ViewCommand.cpp)
  target_link_libraries(ptvr PRIVATE ptvr_viewer)
  target_compile_definitions(ptvr PRIVATE PTVR_WITH_VIEWER=1)
endif()
# `mpirun -np N ptvr render` when MPI and IceT are found (PTVR_MPI).
if(TARGET ptvr_mpi)
  target_link_libraries(ptvr PRIVATE ptvr_mpi)
endif()
set_target_properties(ptvr PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
install(TARGETS ptvr)
