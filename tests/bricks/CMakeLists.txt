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
