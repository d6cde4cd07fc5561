ptvr_add_test(hapt_math_test LABELS cpu
  SOURCES ProjectionClassTest.cpp
  LIBS ptvr_hapt_math)
# The shader variants: names, files and #defines (no context needed).
ptvr_add_test(hapt_variant_test LABELS cpu SOURCES HaptVariantTest.cpp LIBS ptvr_hapt)
# The GLSL mirrors (Ψ, classification) against the C++ on one table of inputs, and the
# renderer against analytic images; once per headless backend.
ptvr_add_test(hapt_gl_test LABELS gl
  SOURCES HaptShaderGLTest.cpp HaptRendererGLTest.cpp HaptFrameGLTest.cpp
  LIBS ptvr_hapt ptvr_hapt_math ptvr_integration ptvr_gl ptvr_sort ptvr_sort_gl ptvr_reference ptvr_io)
if(PTVR_BUILD_BENCHMARKS)
  # Not a test: per-phase timings on a Kuhn-split grid (`ptvr_hapt_bench [n] [frames]`).
  add_executable(ptvr_hapt_bench HaptBench.cpp)
  target_link_libraries(ptvr_hapt_bench PRIVATE ptvr_hapt ptvr_sort ptvr_sort_gl ptvr_warnings)
endif()
# Iso-surfaces in the HAPT renderer: shaders/iso_shade.glsl against core/IsoSurface.h,
# and images of small meshes against a per-pixel composition (both interpolation modes).
ptvr_add_test(hapt_iso_gl_test LABELS gl
  SOURCES HaptIsoGLTest.cpp
  LIBS ptvr_hapt ptvr_gl ptvr_sort ptvr_core)

# The parameters of "hapt" (declaration, defaults, parse into HaptConfig): no context.
ptvr_add_test(hapt_params_test LABELS cpu SOURCES HaptParamsTest.cpp LIBS ptvr_hapt)

# "--projection compute|cpu" against the geometry stage's images (bit-identical / bounded).
ptvr_add_test(hapt_projection_gl_test LABELS gl
  SOURCES CellProjectionGLTest.cpp
  LIBS ptvr_hapt ptvr_gl ptvr_sort ptvr_core)
