# `--device gpu` on a mesh whose walk buffers exceed the GL context's storage-block limit
# (Mesa llvmpipe: 128 MiB; a 90³ Kuhn grid's cells take 133 MiB) is an error naming the
# buffer, its size and the limit, with what to do instead; never a crash or a black image.
# Where the context's limit is larger the render succeeds, and the test says so.
# Inputs: PTVR, MAKE_GRID, OUT_DIR.
file(MAKE_DIRECTORY "${OUT_DIR}")
set(mesh "${OUT_DIR}/kuhn90.vtu")
if(NOT EXISTS "${mesh}")
  execute_process(COMMAND "${MAKE_GRID}" 90 "${mesh}" RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "ptvr_make_grid failed (${rc})")
  endif()
endif()
set(image "${OUT_DIR}/kuhn90-gpu.png")
file(REMOVE "${image}")
execute_process(COMMAND "${PTVR}" render "${mesh}" --renderer raycast --device gpu --size 32,24 -o "${image}"
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0)
  message("SKIPPED: this GL context's storage blocks hold the 90³ grid (no limit to hit)")
  return()
endif()
foreach(part "raycast: --device gpu: .*kuhn90.vtu: the walk's cell buffer \\(4374000 x 32 bytes\\) needs 133 MiB"
             "GL_MAX_SHADER_STORAGE_BLOCK_SIZE = [0-9]+" "use --device cpu")
  if(NOT err MATCHES "${part}")
    message(FATAL_ERROR "the error does not say /${part}/:\n${err}")
  endif()
endforeach()
if(EXISTS "${image}")
  message(FATAL_ERROR "an image was written")
endif()
message("${err}")
