ptvr_add_test(raycast_renderer_test LABELS cpu
  SOURCES RaycastRendererTest.cpp
  LIBS ptvr_raycast ptvr_reference ptvr_scene)
# The same tests through the GL compute backend (--device gpu, EGL): against the same
# reference with the same bounds.
ptvr_add_test(raycast_gpu_test LABELS gl PREFIX "gpu."
  SOURCES RaycastRendererTest.cpp RaycastStabilityTest.cpp
  LIBS ptvr_raycast ptvr_reference ptvr_image ptvr_scene)
target_compile_definitions(raycast_gpu_test PRIVATE PTVR_RAYCAST_TEST_GPU)
target_include_directories(raycast_gpu_test PRIVATE "${PROJECT_SOURCE_DIR}/tests" "${PROJECT_SOURCE_DIR}")
# The GL compute walk against the CPU walk on every headless backend: images within
# float noise, the same counters.
ptvr_add_test(raycast_gpu_gl_test LABELS gl
  SOURCES RaycastGpuGLTest.cpp
  LIBS ptvr_raycast ptvr_reference ptvr_image ptvr_gl)
# The walk variants side by side (not a test): build/release/tests/raycast/ptvr_raycast_bench.
add_executable(ptvr_raycast_bench RaycastBench.cpp)
target_link_libraries(ptvr_raycast_bench PRIVATE ptvr_raycast ptvr_scene ptvr_warnings)
# The default settings against the reference on real meshes (bundled and shared).
ptvr_add_test(raycast_real_mesh_test LABELS cpu
  SOURCES RaycastRealMeshTest.cpp
  LIBS ptvr_raycast ptvr_reference ptvr_scene ptvr_image)
# The stability cases of tests/stability (their meshes and views shared through
# tests/stability/StabilityCases.h).
ptvr_add_test(raycast_stability_test LABELS cpu
  SOURCES RaycastStabilityTest.cpp
  LIBS ptvr_raycast ptvr_reference ptvr_image)
target_include_directories(raycast_stability_test PRIVATE "${PROJECT_SOURCE_DIR}/tests"
  "${PROJECT_SOURCE_DIR}")
# `ptvr render --renderer raycast --stats` reports the walk's counters.
add_test(NAME cli.render.raycast_stats COMMAND ptvr render meshes/post.vtk --renderer raycast
  --size 64,48 --stats -o ${PTVR_TEST_OUTPUT}/raycast_stats.png WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(cli.render.raycast_stats PROPERTIES LABELS cpu
  PASS_REGULAR_EXPRESSION "steps per ray: [0-9.]+\n.*boundary re-entries: [0-9]+\n.*terminated rays: [0-9]+\n.*note: raycast: device cpu")
# --device gpu walks in GL compute and says so with the GL device; --device auto (the
# default) says which it picked and why.
add_test(NAME cli.render.raycast_device_gpu COMMAND ptvr render meshes/post.vtk --renderer raycast
  --device gpu --size 64,48 --stats -o ${PTVR_TEST_OUTPUT}/raycast_gpu.png WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(cli.render.raycast_device_gpu PROPERTIES LABELS gl
  PASS_REGULAR_EXPRESSION "walk \\(gpu\\).*note: raycast: device gpu \\(--device gpu\\), [^\n]+/[^\n]+")
add_test(NAME cli.render.raycast_device_auto COMMAND ptvr render meshes/post.vtk --renderer raycast
  --size 64,48 --stats -o ${PTVR_TEST_OUTPUT}/raycast_auto.png WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(cli.render.raycast_device_auto PROPERTIES LABELS gl
  PASS_REGULAR_EXPRESSION "note: raycast: device (cpu|gpu) \\(--device auto: [^\n]+\\)")
if(TARGET ptvr_make_grid)
  add_test(NAME raycast.gpu_buffer_limit COMMAND "${CMAKE_COMMAND}" -DPTVR=$<TARGET_FILE:ptvr>
    -DMAKE_GRID=$<TARGET_FILE:ptvr_make_grid> -DOUT_DIR=${PTVR_TEST_OUTPUT}/raycast
    -P "${CMAKE_CURRENT_SOURCE_DIR}/gpu_buffer_limit.cmake")
  set_tests_properties(raycast.gpu_buffer_limit PROPERTIES LABELS gl SKIP_REGULAR_EXPRESSION "SKIPPED:")
endif()
# The viewer and the player drive raycast as they drive hapt (the registry's renderer).
add_test(NAME raycast.view_vs_render COMMAND "${CMAKE_COMMAND}" -DPTVR=$<TARGET_FILE:ptvr>
  -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT_DIR=${PTVR_TEST_OUTPUT}/raycast
  -DMESH=${PROJECT_SOURCE_DIR}/meshes/post.vtk
  -P "${CMAKE_CURRENT_SOURCE_DIR}/view_raycast.cmake")
set_tests_properties(raycast.view_vs_render PROPERTIES LABELS gl SKIP_REGULAR_EXPRESSION "SKIPPED:"
  TIMEOUT 180)
add_test(NAME raycast.view_vs_render.gpu COMMAND "${CMAKE_COMMAND}" -DPTVR=$<TARGET_FILE:ptvr>
  -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT_DIR=${PTVR_TEST_OUTPUT}/raycast -DDEVICE=gpu
  -DMESH=${PROJECT_SOURCE_DIR}/meshes/post.vtk
  -P "${CMAKE_CURRENT_SOURCE_DIR}/view_raycast.cmake")
set_tests_properties(raycast.view_vs_render.gpu PROPERTIES LABELS gl SKIP_REGULAR_EXPRESSION "SKIPPED:"
  TIMEOUT 180)
add_test(NAME cli.play.raycast COMMAND ptvr play tests/play/data/two.pvd --renderer raycast
  --size 32,24 --stats -o ${PTVR_TEST_OUTPUT}/play/raycast/%02d.png
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(cli.play.raycast PROPERTIES LABELS cpu PASS_REGULAR_EXPRESSION
  "renderer raycast, 32x24.*playback: 2 frames")
# The defaults against the reference where early termination matters most (a Kuhn grid,
# rays that reach high opacity); about 3 s.
if(TARGET ptvr_make_grid)
  add_test(NAME raycast.kuhn_default_vs_reference COMMAND "${CMAKE_COMMAND}" -DPTVR=$<TARGET_FILE:ptvr>
    -DMAKE_GRID=$<TARGET_FILE:ptvr_make_grid> -DOUT_DIR=${PTVR_TEST_OUTPUT}/raycast
    -P "${CMAKE_CURRENT_SOURCE_DIR}/kuhn_default_vs_reference.cmake")
  set_tests_properties(raycast.kuhn_default_vs_reference PROPERTIES LABELS cpu)
endif()
# How many faces part visible from culled cells, and Embree's build rate (not a test):
# build/release/tests/raycast/ptvr_empty_space_bench MESH Q-FILE|"" ARRAY.
add_executable(ptvr_empty_space_bench EmptySpaceBench.cpp)
target_link_libraries(ptvr_empty_space_bench PRIVATE ptvr_raycast ptvr_scene ptvr_culling ptvr_io ptvr_warnings)
