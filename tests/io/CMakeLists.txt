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
  SOURCES PvdScannerTest.cpp FilePatternTest.cpp VtuAppendedDataTest.cpp LIBS ptvr_io)
# The .vtu reader's own decoder (io/VtuAppendedReader.h) against VTK's reader: files
# written by VTK's writer in every variant, bad files, the real meshes converted.
ptvr_add_test(ptvr_io_vtu_test LABELS cpu SOURCES VtuAppendedReaderTest.cpp
  LIBS ptvr_io VTK::IOXML VTK::CommonDataModel VTK::CommonCore)
# ParaView preset JSON and the shipped presets (io/TransferFunctionFile.h).
ptvr_add_test(ptvr_io_transfer_function_test LABELS cpu SOURCES TransferFunctionFileTest.cpp
  LIBS ptvr_io)
if(PTVR_BUILD_BENCHMARKS)
  # Not a test: a .vtu's load, ptvr's decoder beside VTK's (`ptvr_vtu_load_bench FILE [runs]`).
  add_executable(ptvr_vtu_load_bench VtuLoadBench.cpp)
  target_link_libraries(ptvr_vtu_load_bench PRIVATE ptvr_io ptvr_warnings)
  target_include_directories(ptvr_vtu_load_bench PRIVATE "${PROJECT_SOURCE_DIR}/src")
endif()
