ptvr_add_test(bricks_clip_test LABELS cpu
  SOURCES TetClipTest.cpp
  LIBS ptvr_bricks)
ptvr_add_test(bricks_partition_test LABELS cpu
  SOURCES PlaneSplitTest.cpp BrickPartitionTest.cpp BrickBudgetTest.cpp
  LIBS ptvr_bricks ptvr_sort)
# Bricks rendered one by one by the exact reference and composited equal the whole mesh.
ptvr_add_test(bricks_reference_test LABELS cpu
  SOURCES BrickedReferenceTest.cpp
  LIBS ptvr_bricks ptvr_reference ptvr_io ptvr_image ptvr_sort)
# The brick cache on disk and the reader thread that streams from it.
ptvr_add_test(bricks_cache_test LABELS cpu
  SOURCES BrickCacheTest.cpp
  LIBS ptvr_bricks ptvr_sort PkgConfig::XXHASH)
ptvr_add_test(bricks_screen_test LABELS cpu
  SOURCES BrickScreenTest.cpp
  LIBS ptvr_bricks ptvr_sort)
# The bricked renderer as the registry makes it, for every renderer: image equality with
# the unbricked image, streaming, time steps (hapt needs a GL context).
ptvr_add_test(bricks_renderer_gl_test LABELS gl
  SOURCES BrickedRendererGLTest.cpp
  LIBS ptvr_builtin_renderers ptvr_bricks ptvr_io ptvr_image ptvr_sort)
