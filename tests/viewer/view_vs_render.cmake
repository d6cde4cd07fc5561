# The viewer's screenshot equals the headless `ptvr render` of the same view.
# Runs `ptvr view` in a real GLFW window (under `xvfb-run -a` when DISPLAY is unset) with
# a script that orbits, zooms, pans, changes the transfer function, adds two iso-surfaces
# (camera-out prints them as --iso, so the headless render gets them too), takes a screenshot
# (the renderer's image), a window shot (panel included) and prints the camera; then
# renders that camera headless and compares.
# Inputs: PTVR, SOURCE_DIR, OUT_DIR, MESH.
#
# Tolerance: both images come from the same renderer, at the same size, with a camera
# that round-trips through %.17g, written by the same PNG writer: they should agree bit
# for bit. The limit allows one 8-bit step (1/255) on at most 0.1% of the pixels, for a
# camera basis that orthogonalizeViewUp() may re-round in the last bit on the way back in.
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
if(NOT DEFINED launcher)
  return()
endif()
set(view_args "${MESH}" --size 320,240 --tf default --background 0.1,0.1,0.15)
execute_process(COMMAND ${launcher} "${PTVR}" view ${view_args} --script "${script}"
  WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
  TIMEOUT 120)
message("ptvr view: rc ${rc}\n--- stdout\n${out}--- stderr\n${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ptvr view --script failed (${rc})")
endif()
foreach(f "${shot}" "${window}")
  if(NOT EXISTS "${f}")
    message(FATAL_ERROR "ptvr view did not write ${f}")
  endif()
endforeach()

# camera-out's line: the camera (and --size) as CLI options.
string(REGEX MATCH "--camera-position[^\n]*" camera "${out}")
if(camera STREQUAL "")
  message(FATAL_ERROR "camera-out printed no --camera-position line")
endif()
separate_arguments(camera_args UNIX_COMMAND "${camera}")
execute_process(COMMAND "${PTVR}" render "${MESH}" --tf viridis --background 0.1,0.1,0.15
  ${camera_args} -o "${rendered}"
  WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ptvr render ${camera_args} failed (${rc}):\n${err}")
endif()
execute_process(COMMAND "${PTVR}" compare "${shot}" "${rendered}"
  --max-abs 0.004 --rmse 0.0005 --max-fraction 0.001 --diff "${OUT_DIR}/view_diff.png"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the viewer's screenshot differs from ptvr render of the same view")
endif()
