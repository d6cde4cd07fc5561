# Iso-surfaces: the HAPT GL renderer against the exact CPU reference (and both against
# geometry: a sphere's silhouette radius), once per headless backend.
ptvr_add_test(iso_gl_test LABELS gl
  SOURCES IsoSurfaceGLTest.cpp
  LIBS ptvr_hapt ptvr_gl ptvr_sort ptvr_reference ptvr_io ptvr_image ptvr_scene)
