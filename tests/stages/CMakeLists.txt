# The renderer stages, each against what it promises: StageCache recomputes on a key
# change only; VisibleSet keeps what can show and versions the set (GL-free); the GL
# stages (MeshUpload, SceneUniforms, OrderStage, IntegrationTables, ProgramCache, the
# phase helper) on every headless backend.
ptvr_add_test(stages_test LABELS cpu
  SOURCES StageCacheTest.cpp VisibleSetTest.cpp BackgroundBuildTest.cpp
  LIBS ptvr_stages)
ptvr_add_test(stages_gl_test LABELS gl
  SOURCES MeshUploadGLTest.cpp SceneUniformsGLTest.cpp OrderStageGLTest.cpp
    IntegrationTablesGLTest.cpp ProgramCacheGLTest.cpp PhaseGLTest.cpp
  LIBS ptvr_stages ptvr_sort ptvr_sort_gl ptvr_gl)
# sort/testing/SyntheticMeshes.h (header-only) sits under the repository root.
target_include_directories(stages_test PRIVATE "${PROJECT_SOURCE_DIR}")
target_include_directories(stages_gl_test PRIVATE "${PROJECT_SOURCE_DIR}")
