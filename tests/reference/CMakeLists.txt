ptvr_add_test(reference_math_test LABELS cpu
  SOURCES SegmentIntegralTest.cpp TransferSegmentsTest.cpp
  LIBS ptvr_core)
ptvr_add_test(reference_renderer_test LABELS cpu
  SOURCES ReferenceRendererTest.cpp ReferenceIsoTest.cpp
  LIBS ptvr_reference)
