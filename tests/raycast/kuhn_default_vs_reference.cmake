# The raycast renderer's defaults (early termination included) against the exact
# reference on a Kuhn grid under the default transfer function, where most rays reach
# high opacity: the issue's bounds, RMSE ≤ 0.002 and max ≤ 3/255. This case is why the
# default max-opacity is 0.999: at 0.99 this 30³ grid at 96² gives RMSE 0.00218 (and the
# 55³ grid at 512² 0.0032, bench/README.md). Inputs: PTVR, MAKE_GRID, OUT_DIR.
file(MAKE_DIRECTORY "${OUT_DIR}")
set(mesh "${OUT_DIR}/kuhn30.vtu")
execute_process(COMMAND "${MAKE_GRID}" 30 "${mesh}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ptvr_make_grid failed (${rc})")
endif()
set(view --size 96,96 --azimuth 30 --elevation 25)
foreach(r reference raycast)
  execute_process(COMMAND "${PTVR}" render "${mesh}" --renderer ${r} ${view} -o "${OUT_DIR}/kuhn30-${r}.exr"
    RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "ptvr render --renderer ${r} failed (${rc}):\n${err}")
  endif()
endforeach()
execute_process(COMMAND "${PTVR}" compare "${OUT_DIR}/kuhn30-raycast.exr" "${OUT_DIR}/kuhn30-reference.exr"
  --rmse 0.002 --max-abs 0.0117647 --max-fraction 1 --diff "${OUT_DIR}/kuhn30-diff.png"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "raycast's defaults are off the reference beyond the issue's bounds")
endif()
