# Pure CPU tests of the core: camera math, transfer functions, mesh topology.
ptvr_add_test(ptvr_core_camera_test LABELS cpu SOURCES CameraTest.cpp LIBS ptvr_core)
ptvr_add_test(ptvr_core_transfer_function_test LABELS cpu SOURCES TransferFunctionTest.cpp Ciede2000Test.cpp
  LIBS ptvr_core)
ptvr_add_test(ptvr_core_tet_mesh_test LABELS cpu SOURCES TetMeshTest.cpp LIBS ptvr_core)
ptvr_add_test(ptvr_core_iso_surface_test LABELS cpu SOURCES IsoSurfaceTest.cpp LIBS ptvr_core)
ptvr_add_test(ptvr_core_vertex_gradients_test LABELS cpu SOURCES VertexGradientsTest.cpp
  LIBS ptvr_core)
ptvr_add_test(ptvr_core_hash_test LABELS cpu SOURCES HashTest.cpp LIBS ptvr_core)
# The glob dialect of --array and --modes, checked against fnmatch().
ptvr_add_test(ptvr_core_glob_test LABELS cpu SOURCES GlobTest.cpp LIBS ptvr_core)
# core/TempFileGuard.h: a signal removes an output's temporary (death tests).
ptvr_add_test(ptvr_core_temp_file_guard_test LABELS cpu SOURCES TempFileGuardTest.cpp LIBS ptvr_core)
