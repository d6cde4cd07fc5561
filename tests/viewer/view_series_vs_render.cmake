# The viewer over a time series: a script goes to a step, plays on (wrapping around with
# loop on, stopping at the last step with loop off) and takes screenshots; each must equal
# the headless `ptvr render` of that step's file with the line camera-out printed, alone
# (for a series it carries the session's --scalar-range and --unit-distance, which a step's
# file would not give).
# The series: ptvr_make_series on MESH, 4 steps, opened through its .pvd; then a series
# whose topology changes at step 2.
# Inputs: PTVR, MAKE_SERIES, SOURCE_DIR, OUT_DIR, MESH.
#
# Tolerance: ptvr_expect_render_matches (render_checks.cmake: same renderer, same size, a
# camera through %.17g: one 8-bit step on at most 0.1% of the pixels). The viewer's transfer
# function is fixed to the series' range [0,1] (--scalar-range), and the printed line must
# carry it, so that the step's own range, which `render` would fit a preset to, plays no
# part.
set(dir "${OUT_DIR}/series")
file(REMOVE_RECURSE "${dir}")
file(MAKE_DIRECTORY "${dir}")
execute_process(COMMAND "${MAKE_SERIES}" "${MESH}" "${dir}/steps" --steps 4
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ptvr_make_series failed (${rc}):\n${err}")
endif()

set(script "${dir}/script.txt")
file(WRITE "${script}" "# written by tests/viewer/view_series_vs_render.cmake
set loop on
step 2
wait-frames 1
screenshot ${dir}/view_step2.png
window-shot ${dir}/view_series_window.png
wait-frames 1
camera-out
# 2 -> 3 -> 0 -> 1
play 3
screenshot ${dir}/view_step1.png
set loop off
step 3
# stays at the last step
play 2
screenshot ${dir}/view_step3.png
quit
")

include("${CMAKE_CURRENT_LIST_DIR}/window_launcher.cmake")
include("${CMAKE_CURRENT_LIST_DIR}/render_checks.cmake")
if(NOT DEFINED launcher)
  return()
endif()
set(common --tf default --scalar-range 0,1 --background 0.1,0.1,0.15)
ptvr_run_view("a series" 150 "${dir}/steps/run.pvd" --size 320,240 ${common}
  --tf-range fixed --stats --script "${script}")
if(NOT err MATCHES "step 2, io wait [0-9.]+ ms, decode [0-9.]+ ms")
  message(FATAL_ERROR "--stats printed no per-frame io wait / decode for the series")
endif()
ptvr_camera_args("${out}" camera_args)
if(NOT out MATCHES "--scalar-range 0,1 --unit-distance [0-9.e-]+ .*--background 0.1,0.1,0.15")
  message(FATAL_ERROR "camera-out did not print the series' --scalar-range, --unit-distance and --background")
endif()

# The steps must differ, or the comparisons below would not show that the viewer moved.
execute_process(COMMAND "${PTVR}" compare "${dir}/view_step1.png" "${dir}/view_step2.png"
  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(rc EQUAL 0)
  message(FATAL_ERROR "steps 1 and 2 look the same: the series does not test stepping")
endif()
foreach(k 2 1 3)
  ptvr_expect_render_matches("${dir}/view_step${k}.png" "${dir}/diff_step${k}.png" "step ${k}"
    "${dir}/steps/run_000${k}.vtu" ${camera_args} -o "${dir}/render_step${k}.png")
endforeach()

# A topology change (steps 2.. drop cells): the viewer builds a new mesh for step 3 and
# again for step 0 (reached by looping); both must equal the render of their files. The
# viewer keeps the base step's transfer function, whose unit distance makeScene derives
# from the base mesh's size and cell count; --unit-distance fixes it here, and the printed
# line carries it to the render of the other topology's file.
execute_process(COMMAND "${MAKE_SERIES}" "${MESH}" "${dir}/topo" --steps 4 --topology-change 2
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ptvr_make_series --topology-change failed (${rc}):\n${err}")
endif()
file(WRITE "${script}" "# written by tests/viewer/view_series_vs_render.cmake
step 3
screenshot ${dir}/topo_step3.png
camera-out
play 1
screenshot ${dir}/topo_step0.png
quit
")
list(APPEND common --unit-distance 0.3)
ptvr_run_view("a series with a topology change" 150 "${dir}/topo/run.pvd" --size 240,180 ${common}
  --script "${script}")
if(NOT err MATCHES "step 3: topology changed .*step 0: topology changed")
  message(FATAL_ERROR "the viewer did not report the two topology changes")
endif()
ptvr_camera_args("${out}" camera_args)
foreach(k 3 0)
  ptvr_expect_render_matches("${dir}/topo_step${k}.png" "${dir}/topo_diff_step${k}.png"
    "step ${k} after a topology change" "${dir}/topo/run_000${k}.vtu" ${camera_args}
    -o "${dir}/topo_render_step${k}.png")
endforeach()
