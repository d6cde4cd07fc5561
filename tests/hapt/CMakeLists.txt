ptvr_add_test(hapt_math_test LABELS cpu
  SOURCES PartialPreintegrationTest.cpp ProjectionClassTest.cpp SegmentIntegrationTest.cpp
    EmptySpaceCullingTest.cpp
  LIBS ptvr_hapt_math)
# The GLSL mirrors (Ψ, classification) against the C++ on one table of inputs, and the
# renderer against analytic images; once per headless backend.
ptvr_add_test(hapt_gl_test LABELS gl
  SOURCES HaptShaderGLTest.cpp HaptRendererGLTest.cpp
  LIBS ptvr_hapt ptvr_hapt_math ptvr_gl ptvr_sort ptvr_reference)
if(PTVR_BUILD_BENCHMARKS)
  # Not a test: per-phase timings on a Kuhn-split grid (`ptvr_hapt_bench [n] [frames]`).
  add_executable(ptvr_hapt_bench HaptBench.cpp)
  target_link_libraries(ptvr_hapt_bench PRIVATE ptvr_hapt ptvr_sort ptvr_warnings)
endif()
# The classic (s_front, s_back, length) pre-integration table against the exact segment
# integral (PreintegrationTableTest), and its GLSL lookup against the C++ one (GLTest).
ptvr_add_test(hapt_preint_table_test LABELS cpu
  SOURCES PreintegrationTableTest.cpp
  LIBS ptvr_hapt_math)
ptvr_add_test(hapt_preint_table_gl_test LABELS gl
  SOURCES PreintegrationTableGLTest.cpp
  LIBS ptvr_hapt_math ptvr_gl ptvr_shaders)
# Iso-surfaces in the HAPT renderer: shaders/iso_shade.glsl against core/IsoSurface.h,
# and images of small meshes against a per-pixel composition (both interpolation modes).
ptvr_add_test(hapt_iso_gl_test LABELS gl
  SOURCES HaptIsoGLTest.cpp
  LIBS ptvr_hapt ptvr_gl ptvr_sort ptvr_core)

ptvr_add_test(hapt_frustum_test LABELS cpu SOURCES FrustumCullingTest.cpp LIBS ptvr_hapt_math)
target_include_directories(hapt_frustum_test PRIVATE "${PROJECT_SOURCE_DIR}")

# The parameters of "hapt" (declaration, defaults, parse into HaptConfig): no context.
ptvr_add_test(hapt_params_test LABELS cpu SOURCES HaptParamsTest.cpp LIBS ptvr_hapt)
