# GL layer tests. *GLTest need a GL context (label gl) and run once per headless backend
# (egl, osmesa); the others are pure CPU.
ptvr_add_test(gl_requirements_test LABELS cpu SOURCES RequirementsTest.cpp ShaderSourceTest.cpp
  BindingsTest.cpp LIBS ptvr_gl ptvr_shaders)
# gl/BufferLimits.h is GL-free (the check, not the query), so its test needs no context.
ptvr_add_test(ptvr_buffer_limits_test LABELS cpu SOURCES BufferLimitsTest.cpp LIBS ptvr_core)
ptvr_add_test(gl_context_test LABELS gl SOURCES ContextGLTest.cpp LIBS ptvr_gl)
ptvr_add_test(gl_program_test LABELS gl SOURCES ProgramGLTest.cpp BindingsGLTest.cpp LIBS ptvr_gl)
ptvr_add_test(gl_framebuffer_test LABELS gl SOURCES FloatFramebufferGLTest.cpp LIBS ptvr_gl)
if(PTVR_WITH_GLFW)
  ptvr_add_test(gl_window_test LABELS gl SOURCES WindowContextGLTest.cpp LIBS ptvr_gl)
endif()
if(PTVR_BUILD_BENCHMARKS)
  # Not a test: clear + readback cost per float format (`ptvr_gl_bench`).
  add_executable(ptvr_gl_bench FloatFramebufferBench.cpp)
  target_link_libraries(ptvr_gl_bench PRIVATE ptvr_gl benchmark::benchmark ptvr_warnings)
  if(PTVR_WITH_OSMESA)
    target_compile_definitions(ptvr_gl_bench PRIVATE PTVR_BENCH_OSMESA=1)
  endif()
endif()
