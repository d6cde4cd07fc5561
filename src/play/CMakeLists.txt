# Time-series playback: a reader thread decodes steps ahead (Prefetcher), the Player
# swaps the scalars into one TetMesh, renders and hands frames to a writer thread.
find_package(Threads REQUIRED)
add_library(ptvr_play STATIC Prefetcher.cpp Player.cpp RangeScan.cpp StepMesh.cpp)
target_include_directories(ptvr_play PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(ptvr_play PUBLIC ptvr_io ptvr_render ptvr_core PRIVATE ptvr_warnings Threads::Threads)
