# `ptvr view --renderer raycast` (the CPU backend, its image presented in a real GLFW
# window under `xvfb-run -a` when DISPLAY is unset): a scripted orbit and `set
# max-opacity 1`, a screenshot and camera-out, whose line must carry the renderer and the
# parameter and render the same picture headless (tolerance: ptvr_expect_render_matches
# in tests/viewer/render_checks.cmake). Inputs: PTVR, SOURCE_DIR, OUT_DIR, MESH; DEVICE
# (optional): --device for the viewer's raycast (gpu: the GL compute walk, on a headless
# context of its own beside the window's).
if(DEFINED DEVICE)
  set(OUT_DIR "${OUT_DIR}/${DEVICE}")
  set(device_args --device ${DEVICE})
endif()
file(MAKE_DIRECTORY "${OUT_DIR}")
set(shot "${OUT_DIR}/view_raycast_screenshot.png")
file(REMOVE "${shot}")
set(script "${OUT_DIR}/view_raycast_script.txt")
file(WRITE "${script}" "# written by tests/raycast/view_raycast.cmake
orbit 25 15
set max-opacity 1
wait-frames 2
screenshot ${shot}
camera-out
quit
")
set(viewer "${SOURCE_DIR}/tests/viewer")
include("${viewer}/window_launcher.cmake")
include("${viewer}/render_checks.cmake")
if(NOT DEFINED launcher)
  return()
endif()
ptvr_run_view("raycast" 120 "${MESH}" --renderer raycast ${device_args} --size 160,120 --script "${script}")
set(expects "--renderer raycast" "--max-opacity 1")
if(DEFINED DEVICE)
  list(APPEND expects "--device ${DEVICE}")
endif()
foreach(expected ${expects})
  if(NOT out MATCHES "${expected}")
    message(FATAL_ERROR "camera-out did not print ${expected}")
  endif()
endforeach()
ptvr_camera_args("${out}" camera_args)
ptvr_expect_render_matches("${shot}" "${OUT_DIR}/view_raycast_diff.png" "raycast in the viewer"
  "${MESH}" ${camera_args} -o "${OUT_DIR}/view_raycast_render.png")
