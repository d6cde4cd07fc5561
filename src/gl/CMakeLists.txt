# The headless GL layer: entry-point loading, contexts (EGL, OSMesa, GLFW window),
# KHR_debug output, RAII handles, shader programs and float framebuffers.
# Nothing here links libGL/libOpenGL: every GL entry point is resolved at run time
# through the backend's own *GetProcAddress (see GLFunctions.inl).

# GLNames.h: one `#define glXxx ptvr_glXxx` per line of GLFunctions.inl, so adding an
# entry point stays a one-line change.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/GLFunctions.inl")
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/GLFunctions.inl" ptvr_gl_lines
  REGEX "^PTVR_GL_FUNCTION\\(")
set(ptvr_gl_names "// Generated from src/gl/GLFunctions.inl by src/gl/CMakeLists.txt; do not edit.\n")
foreach(line IN LISTS ptvr_gl_lines)
  string(REGEX REPLACE "^PTVR_GL_FUNCTION\\([A-Z0-9_]+, *([A-Za-z0-9_]+)\\).*" "\\1" name "${line}")
  string(APPEND ptvr_gl_names "#define ${name} ptvr_${name}\n")
endforeach()
set(ptvr_gl_generated "${CMAKE_CURRENT_BINARY_DIR}/generated")
file(CONFIGURE OUTPUT "${ptvr_gl_generated}/gl/GLNames.h" CONTENT "${ptvr_gl_names}" @ONLY)

add_library(ptvr_gl STATIC
  GL.cpp Requirements.cpp Context.cpp EglContext.cpp Debug.cpp ShaderSource.cpp Program.cpp
  FloatFramebuffer.cpp BufferLimits.cpp DeviceProbe.cpp)
target_include_directories(ptvr_gl PUBLIC "${PROJECT_SOURCE_DIR}/src" "${ptvr_gl_generated}")
target_link_libraries(ptvr_gl PUBLIC ptvr_core glm::glm PRIVATE ptvr_warnings ptvr_shaders
  PkgConfig::EGL)
if(PTVR_WITH_OSMESA)
  target_sources(ptvr_gl PRIVATE OSMesaContext.cpp)
  target_compile_definitions(ptvr_gl PRIVATE PTVR_WITH_OSMESA=1)
  target_link_libraries(ptvr_gl PRIVATE PkgConfig::OSMESA)
endif()
if(PTVR_WITH_GLFW)
  target_sources(ptvr_gl PRIVATE WindowContext.cpp)
  target_compile_definitions(ptvr_gl PUBLIC PTVR_WITH_GLFW=1)
  target_link_libraries(ptvr_gl PRIVATE PkgConfig::GLFW)
endif()
