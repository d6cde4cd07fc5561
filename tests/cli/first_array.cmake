# `ptvr render` and `ptvr play` without --array read only the array they map
# (ReadOptions::firstArrayOnly): on a .vtu whose second point array is garbage they
# render, and render --stats says so. `ptvr info` reads every array and so fails on the
# garbage one, naming the file; so does render --array bad, which asks for it.
# -DPTVR=exe -DOUT_DIR=folder
file(MAKE_DIRECTORY "${OUT_DIR}")
set(vtu "${OUT_DIR}/garbage_second_array.vtu")
file(WRITE "${vtu}" "<?xml version=\"1.0\"?>
<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">
<UnstructuredGrid><Piece NumberOfPoints=\"4\" NumberOfCells=\"1\">
<PointData>
<DataArray type=\"Float32\" Name=\"good\" format=\"ascii\">0.5 1.5 2.5 3.5</DataArray>
<DataArray type=\"Float32\" Name=\"bad\" format=\"ascii\">1 2 garbage</DataArray>
</PointData>
<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0 0 0 1</DataArray></Points>
<Cells>
<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1 2 3</DataArray>
<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">4</DataArray>
<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">10</DataArray>
</Cells>
</Piece></UnstructuredGrid></VTKFile>
")

execute_process(COMMAND "${PTVR}" render "${vtu}" --renderer reference --size 16,16 --stats
  -o "${OUT_DIR}/garbage_second_array.png"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ptvr render without --array failed on a file whose unmapped array is bad "
                      "(it should not read that array), exit ${rc}:\n${err}")
endif()
foreach(want "array 'good'" "reader: point arrays loaded: 1 of 2 \\('good', the first; --array picks another\\)")
  if(NOT err MATCHES "${want}")
    message(FATAL_ERROR "ptvr render --stats: no '${want}' in:\n${err}")
  endif()
endforeach()

# play (a series of one, no --array) maps the first array too, and reads only that one.
execute_process(COMMAND "${PTVR}" play "${vtu}" --renderer reference --size 16,16
  -o "${OUT_DIR}/garbage_play_%04d.png"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ptvr play without --array failed on the file whose unmapped array is bad, "
                      "exit ${rc}:\n${err}")
endif()

# info lists every array, so it reads the bad one: an error (exit 1) naming the file.
execute_process(COMMAND "${PTVR}" info "${vtu}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "readVtu: .*garbage_second_array.vtu")
  message(FATAL_ERROR "ptvr info on the bad array: expected exit 1 and an error naming the file, "
                      "got exit ${rc}:\n${out}\n${err}")
endif()
# --array bad asks for it: the same error from render.
execute_process(COMMAND "${PTVR}" render "${vtu}" --array bad --renderer reference --size 16,16
  -o "${OUT_DIR}/garbage_second_array_bad.png"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "readVtu: .*garbage_second_array.vtu")
  message(FATAL_ERROR "ptvr render --array bad: expected exit 1 naming the file, got ${rc}:\n${err}")
endif()
message("${err}")
