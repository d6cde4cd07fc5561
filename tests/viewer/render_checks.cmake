# Included by the viewer's window tests (after window_launcher.cmake): running `ptvr view`
# and the two checks they make after it.
#
# ptvr_run_view(WHAT TIMEOUT ARGS...): `ptvr view ARGS...` through the launcher, which must
# exit 0 within TIMEOUT seconds; its stdout and stderr are printed and left in `out` and
# `err`. WHAT names the run in messages.
#
# ptvr_camera_args(OUT VAR): the camera line that the script's `camera-out` printed in the
# viewer's stdout OUT, split into a list of `ptvr render` arguments in VAR; a missing line
# is a failure.
#
# ptvr_expect_render_matches(SHOT DIFF WHAT ARGS...): `ptvr render ARGS...` (ARGS holds the
# mesh, the options and `-o RENDERED`) must equal the viewer's screenshot SHOT. Both come
# from the same renderer at the same size, with a camera that round-trips through %.17g
# and the same PNG writer, so they should agree bit for bit; the limit allows one 8-bit
# step (1/255) on at most 0.1% of the pixels, for a camera basis that
# orthogonalizeViewUp() may re-round in the last bit on the way back in. WHAT names the
# case in messages; the difference goes to DIFF. Needs PTVR and SOURCE_DIR.
function(ptvr_run_view what timeout)
  execute_process(COMMAND ${launcher} "${PTVR}" view ${ARGN}
    WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
    TIMEOUT ${timeout})
  message("ptvr view (${what}): rc ${rc}\n--- stdout\n${out}--- stderr\n${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "ptvr view --script (${what}) failed (${rc})")
  endif()
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

function(ptvr_camera_args out var)
  string(REGEX MATCH "--camera-position[^\n]*" camera "${out}")
  if(camera STREQUAL "")
    message(FATAL_ERROR "camera-out printed no --camera-position line")
  endif()
  separate_arguments(args UNIX_COMMAND "${camera}")
  set(${var} "${args}" PARENT_SCOPE)
endfunction()

function(ptvr_expect_render_matches shot diff what)
  if(NOT EXISTS "${shot}")
    message(FATAL_ERROR "ptvr view did not write ${shot}")
  endif()
  list(FIND ARGN -o at)
  math(EXPR at "${at} + 1")
  list(GET ARGN ${at} rendered)
  execute_process(COMMAND "${PTVR}" render ${ARGN}
    WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "ptvr render of ${what} failed (${rc}):\n${err}")
  endif()
  execute_process(COMMAND "${PTVR}" compare "${shot}" "${rendered}"
    --max-abs 0.004 --rmse 0.0005 --max-fraction 0.001 --diff "${diff}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE cout ERROR_VARIABLE cerr)
  message("${what}: ${cout}${cerr}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the viewer's screenshot of ${what} differs from ptvr render of it")
  endif()
endfunction()
