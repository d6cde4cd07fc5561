# Segment integration against closed forms and the exact segment integral: Ψ, the split
# at breakpoints, and the classic (s_front, s_back, length) pre-integration table.
ptvr_add_test(integration_test LABELS cpu
  SOURCES PartialPreintegrationTest.cpp SegmentIntegrationTest.cpp PreintegrationTableTest.cpp
  LIBS ptvr_integration ptvr_io)
# The table's GLSL lookup (shaders/hapt_preint_table.glsl) against the C++ one.
ptvr_add_test(integration_gl_test LABELS gl
  SOURCES PreintegrationTableGLTest.cpp
  LIBS ptvr_integration ptvr_gl ptvr_shaders ptvr_io)
