# Mesh readers and writer: the shared real meshes, hand-made bad files, round trips.
ptvr_add_test(ptvr_io_test LABELS cpu
  SOURCES MeshReaderTest.cpp OffReaderTest.cpp MeshWriterTest.cpp BadInputTest.cpp
    FirstArrayTest.cpp FirstArrayExodusTest.cpp MeshFormatsTest.cpp MeshAssemblyTest.cpp
  LIBS ptvr_io VTK::exodusII)
# The parts of a time series (io/Series.h is tested in tests/play): the .pvd scanner, file
# patterns, and the .vtu scalar fast path.
ptvr_add_test(ptvr_io_series_parts_test LABELS cpu
  SOURCES PvdScannerTest.cpp FilePatternTest.cpp VtuScalarBlockTest.cpp LIBS ptvr_io)
# ParaView preset JSON and the shipped presets (io/TransferFunctionFile.h).
ptvr_add_test(ptvr_io_transfer_function_test LABELS cpu SOURCES TransferFunctionFileTest.cpp
  LIBS ptvr_io)
