# Mesh readers and writer: the shared real meshes, hand-made bad files, round trips.
ptvr_add_test(ptvr_io_test LABELS cpu
  SOURCES MeshReaderTest.cpp OffReaderTest.cpp MeshWriterTest.cpp BadInputTest.cpp
    FirstArrayTest.cpp FirstArrayExodusTest.cpp
  LIBS ptvr_io VTK::exodusII)
# ParaView preset JSON and the shipped presets (io/TransferFunctionFile.h).
ptvr_add_test(ptvr_io_transfer_function_test LABELS cpu SOURCES TransferFunctionFileTest.cpp
  LIBS ptvr_io)
