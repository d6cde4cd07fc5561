# The transfer-function editor, scripted in a real window (under `xvfb-run -a` when
# DISPLAY is unset): add, move and remove opacity points, add a colour point, change the
# colour space, save, take a screenshot and print the view. The saved file must be one
# ParaView's format accepts (ptvr_check_preset: keys and types), camera-out must name it
# as --tf, and `ptvr render --tf saved.json` of the printed line must equal the
# screenshot. A second session edits without saving: camera-out saves the function
# itself and prints that file.
# Inputs: PTVR, CHECK_PRESET, SOURCE_DIR, OUT_DIR, MESH (meshes/post.vtk: Pressure
# 0.355 .. 1.641).
#
# Tolerance: see ptvr_expect_render_matches in render_checks.cmake.
file(MAKE_DIRECTORY "${OUT_DIR}")
set(shot "${OUT_DIR}/tf_edit_screenshot.png")
set(window "${OUT_DIR}/tf_edit_window.png")
set(saved "${OUT_DIR}/tf_edit_saved.json")
file(REMOVE "${shot}" "${window}" "${saved}")
set(script "${OUT_DIR}/tf_edit_script.txt")
file(WRITE "${script}" "# written by tests/viewer/view_tf_edit.cmake
orbit 30 25
tf add 1.0 0.9
tf add 1.3 0.1
tf move 1 0.9 0.7
tf remove 2
tf color 1.1 #ff8000
tf space Lab
tf undo
tf redo
tf save ${saved}
wait-frames 2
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
ptvr_run_view("tf add, move, remove, color, space, save" 120 "${MESH}" --size 320,240
  --background 0.1,0.1,0.15 --script "${script}")
foreach(f "${shot}" "${window}" "${saved}")
  if(NOT EXISTS "${f}")
    message(FATAL_ERROR "ptvr view did not write ${f}")
  endif()
endforeach()

function(check_preset file)
  execute_process(COMMAND "${CHECK_PRESET}" "${file}" RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  message("${o}${e}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${file} is not a preset ParaView accepts")
  endif()
endfunction()
check_preset("${saved}")
file(READ "${saved}" text)
foreach(expected "\"ColorSpace\": \"Lab\"" "\"Points\"" "\"RGBPoints\"")
  if(NOT text MATCHES "${expected}")
    message(FATAL_ERROR "${saved} lacks ${expected}:\n${text}")
  endif()
endforeach()
# The default's 2 opacity points, 2 added, 1 removed: 3, i.e. 12 numbers in Points.
string(JSON points GET "${text}" 0 Points)
string(JSON count LENGTH "${points}")
if(NOT count EQUAL 12)
  message(FATAL_ERROR "expected 3 opacity points in ${saved}, got ${count} numbers: ${points}")
endif()

ptvr_camera_args("${out}" camera_args)
if(NOT out MATCHES "--tf ${saved}")
  message(FATAL_ERROR "camera-out did not print --tf ${saved}")
endif()
ptvr_expect_render_matches("${shot}" "${OUT_DIR}/tf_edit_diff.png" "the edited transfer function"
  "${MESH}" ${camera_args} -o "${OUT_DIR}/tf_edit_render.png")

# Edited but not saved: camera-out saves it (<screenshot prefix>-tf-1.json) and names it.
set(shot2 "${OUT_DIR}/tf_edit_unsaved_screenshot.png")
set(prefix "${OUT_DIR}/tf_edit_unsaved")
file(REMOVE "${shot2}" "${prefix}-tf-1.json")
file(WRITE "${script}" "# written by tests/viewer/view_tf_edit.cmake
tf add 0.8 1.5
tf color 0.6 #20c040
tf space CIELAB
wait-frames 1
screenshot ${shot2}
camera-out
quit
")
ptvr_run_view("edited, not saved" 120 "${MESH}" --size 240,200 --screenshot-prefix "${prefix}"
  --script "${script}")
check_preset("${prefix}-tf-1.json")
if(NOT out MATCHES "--tf ${prefix}-tf-1.json")
  message(FATAL_ERROR "camera-out did not print the file it saved (${prefix}-tf-1.json)")
endif()
ptvr_camera_args("${out}" camera_args)
ptvr_expect_render_matches("${shot2}" "${OUT_DIR}/tf_edit_unsaved_diff.png" "an unsaved edit"
  "${MESH}" ${camera_args} -o "${OUT_DIR}/tf_edit_unsaved_render.png")

# Bad preset files, loaded as the panel's "load preset file" does (tf load): each gives a
# message naming the file, the session goes on, and the function stays as it was (the
# screenshots before and after are the same image, bit for bit).
set(before "${OUT_DIR}/tf_edit_bad_before.png")
set(after "${OUT_DIR}/tf_edit_bad_after.png")
set(badwindow "${OUT_DIR}/tf_edit_bad_window.png")
file(REMOVE "${before}" "${after}" "${badwindow}")
file(WRITE "${OUT_DIR}/tf_bad_malformed.json" "{\"RGBPoints\": [0, 0, 0")
file(WRITE "${OUT_DIR}/tf_bad_empty.json" "")
file(WRITE "${OUT_DIR}/tf_bad_nan.json" "{\"RGBPoints\": [0, NaN, 0, 0, 1, 1, 1, 1]}")
file(WRITE "${OUT_DIR}/tf_bad_unsorted.json" "{\"RGBPoints\": [1, 0, 0, 0, 0, 1, 1, 1]}")
file(WRITE "${script}" "# written by tests/viewer/view_tf_edit.cmake
tf add 0.9 0.8
wait-frames 1
screenshot ${before}
tf load ${OUT_DIR}/tf_bad_malformed.json
tf load ${OUT_DIR}/tf_bad_empty.json
tf load ${OUT_DIR}/tf_bad_nan.json
tf load ${OUT_DIR}/tf_bad_unsorted.json
wait-frames 2
window-shot ${badwindow}
wait-frames 1
screenshot ${after}
quit
")
ptvr_run_view("bad preset files" 120 "${MESH}" --size 480,400 --script "${script}")
foreach(name malformed empty nan unsorted)
  if(NOT err MATCHES "ptvr view: [^\n]*tf_bad_${name}.json")
    message(FATAL_ERROR "no message names tf_bad_${name}.json:\n${err}")
  endif()
endforeach()
execute_process(COMMAND "${PTVR}" compare "${before}" "${after}" --max-abs 0 --rmse 0 --max-fraction 0 RESULT_VARIABLE rc
  OUTPUT_VARIABLE cout ERROR_VARIABLE cerr)
message("before / after the bad presets: ${cout}${cerr}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "a bad preset changed the transfer function (${before} vs ${after})")
endif()
