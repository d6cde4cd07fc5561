# Mesh readers and writer: the shared real meshes, hand-made bad files, round trips.
ptvr_add_test(ptvr_io_test LABELS cpu
  SOURCES MeshReaderTest.cpp OffReaderTest.cpp MeshWriterTest.cpp BadInputTest.cpp
    FirstArrayTest.cpp FirstArrayExodusTest.cpp MeshFormatsTest.cpp MeshAssemblyTest.cpp PvtuReaderTest.cpp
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
# ptvr's colour lookup against VTK's vtkColorTransferFunction over ParaView 5.11 presets
# (tests/io/data): VTK's rendering module is linked here only, never by a ptvr library.
find_package(VTK 9 REQUIRED COMPONENTS RenderingCore)
ptvr_add_test(ptvr_io_vtk_color_lookup_test LABELS cpu SOURCES VtkColorLookupTest.cpp
  LIBS ptvr_io VTK::RenderingCore nlohmann_json::nlohmann_json)
# Writing presets: round trips, and every file checked against ParaView's format
# (tests/common/ParaViewPresetFormat.h); ptvr_check_preset checks a file for the viewer's
# scripted tests.
ptvr_add_test(ptvr_io_preset_writer_test LABELS cpu SOURCES PresetWriterTest.cpp
  LIBS ptvr_io nlohmann_json::nlohmann_json)
add_executable(ptvr_check_preset check_preset.cpp)
target_link_libraries(ptvr_check_preset PRIVATE nlohmann_json::nlohmann_json ptvr_warnings)
if(PTVR_BUILD_BENCHMARKS)
  # Not a test: a .vtu's load, ptvr's decoder beside VTK's (`ptvr_vtu_load_bench FILE [runs]`).
  add_executable(ptvr_vtu_load_bench VtuLoadBench.cpp)
  target_link_libraries(ptvr_vtu_load_bench PRIVATE ptvr_io ptvr_warnings)
  target_include_directories(ptvr_vtu_load_bench PRIVATE "${PROJECT_SOURCE_DIR}/src")
endif()
