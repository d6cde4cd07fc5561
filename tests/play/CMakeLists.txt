# Time-series playback: Prefetcher, Player (io/Series itself: tests/io/SeriesTest.cpp).
# PlayerTest runs once with the CPU reference renderer (cpu) and once with HAPT (gl).
ptvr_add_test(ptvr_play_test LABELS cpu
  SOURCES PlayerTest.cpp
  LIBS ptvr_play ptvr_io ptvr_builtin_renderers ptvr_sort)
target_compile_definitions(ptvr_play_test PRIVATE PTVR_PLAY_RENDERER="reference")
ptvr_add_test(ptvr_play_gl_test LABELS gl
  SOURCES PlayerTest.cpp
  LIBS ptvr_play ptvr_io ptvr_builtin_renderers ptvr_sort)
target_compile_definitions(ptvr_play_gl_test PRIVATE PTVR_PLAY_RENDERER="hapt")
foreach(t ptvr_play_test ptvr_play_gl_test)
  target_include_directories(${t} PRIVATE "${PROJECT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/src")
endforeach()

# The command line.
set(PTVR_EXE "$<TARGET_FILE:ptvr>")
add_test(NAME cli.help.play COMMAND ptvr play --help)
set_tests_properties(cli.help.play PROPERTIES LABELS cpu
  PASS_REGULAR_EXPRESSION "Usage.*--output.*--every.*--range.*--prefetch.*--on-error.*--tf-range")
foreach(case match topology skip stop)
  add_test(NAME cli.play.${case} COMMAND "${CMAKE_COMMAND}" -DPTVR=${PTVR_EXE}
    -DMAKE_SERIES=$<TARGET_FILE:ptvr_make_series> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DOUT=${PTVR_TEST_OUTPUT}/play/cli_${case} -DCASE=${case}
    -P "${CMAKE_CURRENT_SOURCE_DIR}/play_cli.cmake")
  set_tests_properties(cli.play.${case} PROPERTIES LABELS gl)
endforeach()

# --stats: the per-phase table and the rates; --tf-range global: the scan's progress.
add_test(NAME cli.play.stats COMMAND ptvr play tests/play/data/two.pvd --size 32,24 --stats
  --tf-range global --static-frames 1 -o ${PTVR_TEST_OUTPUT}/play/stats/%02d.png
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(cli.play.stats PROPERTIES LABELS gl PASS_REGULAR_EXPRESSION
  "scanned 2/2 steps.*io wait +decode +upload +sort +draw +other +write.*total.*playback: 2 frames.*playback / static")

# Bad input: a clear message and exit 1 (ptvr_cli_error, tests/CMakeLists.txt).
ptvr_cli_error(play_bad_pvd "pvd: tests/play/data/bad.pvd: line 5: timestep 'zero' is not a finite number"
  play tests/play/data/bad.pvd -o ${PTVR_TEST_OUTPUT}/play/x_%d.png)
ptvr_cli_error(play_no_pattern "-o: '.*x.png' has no integer conversion .*2 frames would overwrite each other"
  play tests/play/data/two.pvd -o ${PTVR_TEST_OUTPUT}/play/x.png)
ptvr_cli_error(play_bad_range "--range: '5:9': the series has 2 steps"
  play tests/play/data/two.pvd --range 5:9 -o ${PTVR_TEST_OUTPUT}/play/x_%d.png)
ptvr_cli_error(play_fixed_preset "--tf-range fixed: the shipped preset 'default' has no data range"
  play tests/play/data/two.pvd --tf-range fixed -o ${PTVR_TEST_OUTPUT}/play/x_%d.png)
ptvr_cli_error(play_no_match "no file matches the pattern"
  play tests/play/data/none_%04d.vtu -o ${PTVR_TEST_OUTPUT}/play/x_%d.png)
ptvr_cli_error(play_array_glob "no point array matches 'temp_\\*'; the file has: Pressure"
  play meshes/post.vtk --array temp_* -o ${PTVR_TEST_OUTPUT}/play/x_%d.png)
