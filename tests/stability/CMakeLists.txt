# Numerical stability on stiff and extreme cases (issue 7): Ψ against a long-double
# quadrature in double, float and table form; the GLSL Ψ on the same inputs; degenerate
# cells, extreme transfer functions, extreme coordinates and accumulation precision
# through the HAPT and reference renderers.
# The CPU test compiles the two Ψ sources itself rather than linking ptvr_integration, so it
# measures exactly these files and builds without the rest of the module.
ptvr_add_test(stability_cpu_test LABELS cpu
  SOURCES PsiStabilityTest.cpp SegmentStabilityTest.cpp
    "${PROJECT_SOURCE_DIR}/src/integration/PartialPreintegration.cpp"
    "${PROJECT_SOURCE_DIR}/src/integration/SegmentIntegration.cpp"
  LIBS ptvr_core glm::glm)
target_include_directories(stability_cpu_test PRIVATE "${PROJECT_SOURCE_DIR}/tests"
  "${PROJECT_SOURCE_DIR}/src")

# The GLSL Ψ on the same inputs, and the renderers on degenerate and extreme scenes.
ptvr_add_test(stability_gl_test LABELS gl
  SOURCES PsiShaderGLTest.cpp RenderStabilityGLTest.cpp AccumulationGLTest.cpp
  LIBS ptvr_hapt ptvr_integration ptvr_gl ptvr_sort ptvr_reference ptvr_image)
target_include_directories(stability_gl_test PRIVATE "${PROJECT_SOURCE_DIR}/tests")
