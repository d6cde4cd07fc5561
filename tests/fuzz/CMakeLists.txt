# Fuzzing the parsers ptvr writes itself (tools/fuzz.sh runs them for a bounded time).
# - Always: ptvr_fuzz_replay_test replays the seed corpus (corpus/<target>/) and every
#   crash found (crashes/<target>/) through the same entry points, with any compiler.
# - PTVR_FUZZ=ON with clang: one libFuzzer binary per target, ptvr_fuzz_<target>. The
#   sanitizers must cover the libraries too, so tools/fuzz.sh configures a separate build
#   (build/fuzz) with -fsanitize=fuzzer-no-link,address,undefined in CMAKE_CXX_FLAGS.
option(PTVR_FUZZ "Build the libFuzzer targets (clang only; see tools/fuzz.sh)" OFF)

set(ptvr_fuzz_targets off ucd vtu tf pvd iso scene)
# SceneFile.cpp is compiled in rather than linking ptvr_bench, which would pull in every
# renderer and GL: the scene parser needs only the option layer (ptvr_scene) and io.
add_library(ptvr_fuzz_entries STATIC FuzzEntries.cpp "${PROJECT_SOURCE_DIR}/src/bench/SceneFile.cpp")
target_include_directories(ptvr_fuzz_entries PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(ptvr_fuzz_entries PUBLIC ptvr_scene ptvr_io ptvr_core CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE ptvr_warnings)

ptvr_add_test(ptvr_fuzz_replay_test LABELS cpu SOURCES FuzzReplayTest.cpp LIBS ptvr_fuzz_entries)

if(PTVR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(WARNING "PTVR_FUZZ=ON needs clang (libFuzzer); ${CMAKE_CXX_COMPILER_ID} builds only the replay test")
  else()
    foreach(t IN LISTS ptvr_fuzz_targets)
      add_executable(ptvr_fuzz_${t} FuzzMain.cpp)
      target_compile_definitions(ptvr_fuzz_${t} PRIVATE PTVR_FUZZ_TARGET="${t}")
      target_link_libraries(ptvr_fuzz_${t} PRIVATE ptvr_fuzz_entries ptvr_warnings)
      target_link_options(ptvr_fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
    endforeach()
  endif()
endif()
