# Mesh readers and writer: the shared real meshes, hand-made bad files, round trips.
ptvr_add_test(ptvr_io_test LABELS cpu
  SOURCES MeshReaderTest.cpp OffReaderTest.cpp MeshWriterTest.cpp BadInputTest.cpp
    FirstArrayTest.cpp FirstArrayExodusTest.cpp MeshFormatsTest.cpp MeshAssemblyTest.cpp
  LIBS ptvr_io VTK::exodusII)
# Time series (io/Series.h): .pvd, numbered and array-glob series, topology changes, bad
# steps; its series files (SeriesFiles.h) are the play tests' too.
ptvr_add_test(ptvr_io_series_test LABELS cpu SOURCES SeriesTest.cpp LIBS ptvr_io)
# SeriesFiles.h builds its meshes with sort/testing/SyntheticMeshes.h (header-only).
target_include_directories(ptvr_io_series_test PRIVATE "${PROJECT_SOURCE_DIR}")
# The parts of a time series: the .pvd scanner, file patterns, and the .vtu scalar fast path.
ptvr_add_test(ptvr_io_series_parts_test LABELS cpu
  SOURCES PvdScannerTest.cpp FilePatternTest.cpp VtuScalarBlockTest.cpp LIBS ptvr_io)
# ParaView preset JSON and the shipped presets (io/TransferFunctionFile.h).
ptvr_add_test(ptvr_io_transfer_function_test LABELS cpu SOURCES TransferFunctionFileTest.cpp
  LIBS ptvr_io)
