# The viewer: GL-free view state, camera moves, scripts and scheduling (cpu), and a scripted window
# session under Xvfb compared with the headless render of the same view (gl).
ptvr_add_test(viewer_control_test LABELS cpu
  SOURCES CameraControlTest.cpp ScriptTest.cpp ScriptRunnerTest.cpp FrameSchedulerTest.cpp StepLoaderTest.cpp
    SeriesPlaybackTest.cpp
    ViewStateTest.cpp TfEditTest.cpp HistogramTest.cpp
  LIBS ptvr_viewer_control ptvr_io)
if(NOT TARGET ptvr_viewer)
  return()
endif()
ptvr_add_test(viewer_composite_test LABELS cpu SOURCES CompositeTest.cpp
  LIBS ptvr_viewer ptvr_image)

add_test(NAME viewer.view_vs_render COMMAND "${CMAKE_COMMAND}" -DPTVR=$<TARGET_FILE:ptvr>
  -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT_DIR=${PTVR_TEST_OUTPUT}/viewer
  -DMESH=${PROJECT_SOURCE_DIR}/meshes/post.vtk
  -P "${CMAKE_CURRENT_SOURCE_DIR}/view_vs_render.cmake")
set_tests_properties(viewer.view_vs_render PROPERTIES LABELS gl SKIP_REGULAR_EXPRESSION "SKIPPED:"
  TIMEOUT 180)

# The same over a time series: step, play (with and without loop), each screenshot equal
# to the headless render of that step's file.
if(TARGET ptvr_make_series)
  add_test(NAME viewer.view_series_vs_render COMMAND "${CMAKE_COMMAND}" -DPTVR=$<TARGET_FILE:ptvr>
    -DMAKE_SERIES=$<TARGET_FILE:ptvr_make_series> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DOUT_DIR=${PTVR_TEST_OUTPUT}/viewer -DMESH=${PROJECT_SOURCE_DIR}/meshes/post.vtk
    -P "${CMAKE_CURRENT_SOURCE_DIR}/view_series_vs_render.cmake")
  set_tests_properties(viewer.view_series_vs_render PROPERTIES LABELS gl
    SKIP_REGULAR_EXPRESSION "SKIPPED:" TIMEOUT 180)
endif()

# A script error names the file and the line, before any window opens.
add_test(NAME viewer.script_error COMMAND "${CMAKE_COMMAND}" -DPTVR=$<TARGET_FILE:ptvr>
  -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT_DIR=${PTVR_TEST_OUTPUT}/viewer
  -P "${CMAKE_CURRENT_SOURCE_DIR}/script_error.cmake")
set_tests_properties(viewer.script_error PROPERTIES LABELS cpu)

# The transfer-function editor scripted in a window: the saved preset passes ParaView's
# format check and renders headless to the viewer's screenshot.
add_test(NAME viewer.view_tf_edit COMMAND "${CMAKE_COMMAND}" -DPTVR=$<TARGET_FILE:ptvr>
  -DCHECK_PRESET=$<TARGET_FILE:ptvr_check_preset> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
  -DOUT_DIR=${PTVR_TEST_OUTPUT}/viewer -DMESH=${PROJECT_SOURCE_DIR}/meshes/post.vtk
  -P "${CMAKE_CURRENT_SOURCE_DIR}/view_tf_edit.cmake")
set_tests_properties(viewer.view_tf_edit PROPERTIES LABELS gl SKIP_REGULAR_EXPRESSION "SKIPPED:"
  TIMEOUT 180)
