# The options layer (src/scene): option text into scene values, GL-free (label cpu).
ptvr_add_test(ptvr_scene_iso_option_text_test LABELS cpu SOURCES IsoOptionTextTest.cpp
  LIBS ptvr_scene)
