# The viewer's screenshot equals the headless `ptvr render` of the same view.
# Runs `ptvr view` in a real GLFW window (under `xvfb-run -a` when DISPLAY is unset) with
# a script that orbits, zooms, pans, changes the transfer function, adds two iso-surfaces,
# takes a screenshot (the renderer's image), a window shot (panel included) and prints the
# view (camera-out); then renders the printed line alone headless (the mesh and -o besides:
# it carries --tf, --iso and --background itself) and compares.
# A second session sets renderer parameters and the opacity scale: the line must carry
# them (`set cull off` prints --cull off) and render the same picture.
# Inputs: PTVR, SOURCE_DIR, OUT_DIR, MESH.
#
# Tolerance: see ptvr_expect_render_matches in render_checks.cmake.
file(MAKE_DIRECTORY "${OUT_DIR}")
set(shot "${OUT_DIR}/view_screenshot.png")
set(window "${OUT_DIR}/view_window.png")
set(rendered "${OUT_DIR}/view_render.png")
file(REMOVE "${shot}" "${window}" "${rendered}")
set(script "${OUT_DIR}/view_script.txt")
file(WRITE "${script}" "# written by tests/viewer/view_vs_render.cmake
orbit 35 20
zoom 1.25
pan 0.05 -0.03
set tf viridis
set iso 0.35:orange:0.6,0.7
orbit -10 15
wait-frames 3
screenshot ${shot}
window-shot ${window}
wait-frames 1
camera-out
quit
")

include("${CMAKE_CURRENT_LIST_DIR}/window_launcher.cmake")
include("${CMAKE_CURRENT_LIST_DIR}/render_checks.cmake")
if(NOT DEFINED launcher)
  return()
endif()
set(view_args "${MESH}" --size 320,240 --tf default --background 0.1,0.1,0.15)
ptvr_run_view("orbit, zoom, pan, tf, iso" 120 ${view_args} --script "${script}")
foreach(f "${shot}" "${window}")
  if(NOT EXISTS "${f}")
    message(FATAL_ERROR "ptvr view did not write ${f}")
  endif()
endforeach()

# camera-out's line: the view as `ptvr render` options.
ptvr_camera_args("${out}" camera_args)
foreach(expected "--tf viridis" "--background 0.1,0.1,0.15" "--iso 0.35:orange:0.6,0.7")
  if(NOT out MATCHES "${expected}")
    message(FATAL_ERROR "camera-out did not print ${expected}")
  endif()
endforeach()
ptvr_expect_render_matches("${shot}" "${OUT_DIR}/view_diff.png" "the same view"
  "${MESH}" ${camera_args} -o "${rendered}")

# Renderer parameters from `set` (the panel's combos take the same path): each one the
# renderer declares reaches it and the printed line.
set(params_shot "${OUT_DIR}/view_params_screenshot.png")
file(REMOVE "${params_shot}")
file(WRITE "${script}" "# written by tests/viewer/view_vs_render.cmake
set cull off
set integrate table
set opacity 2.5
orbit 20 -10
wait-frames 1
screenshot ${params_shot}
camera-out
quit
")
# hapt named: the parameters are hapt's (under `auto` the viewer may run raycast).
ptvr_run_view("renderer parameters" 120 "${MESH}" --renderer hapt --size 240,200 --script "${script}")
foreach(expected "--cull off" "--integrate table" "--unit-distance ")
  if(NOT out MATCHES "${expected}")
    message(FATAL_ERROR "camera-out did not print ${expected}")
  endif()
endforeach()
ptvr_camera_args("${out}" camera_args)
ptvr_expect_render_matches("${params_shot}" "${OUT_DIR}/view_params_diff.png" "set cull, integrate, opacity"
  "${MESH}" ${camera_args} -o "${OUT_DIR}/view_params_render.png")
