# VF-Ray: the visible-face driven ray caster (Maximo 2010). The CPU backend is GL-free:
# the float walk mesh, Embree boundary entries, the walk and its integration; the GL
# compute backend (GlWalk, --device gpu) shares hapt's stages and shaders.
find_package(embree 3 REQUIRED)
# xsimd is header-only: its include folder only (Debian's target also links an "xtl"
# library that does not exist).
find_package(xsimd REQUIRED)
add_library(ptvr_raycast STATIC WalkMesh.cpp BoundaryEntries.cpp FloatTransfer.cpp RayWalk.cpp PacketWalk.cpp
  PacketStepOmp.cpp PacketStepSse2.cpp PacketStepAvx2.cpp
  RaycastRenderer.cpp RaycastParams.cpp gl/GlWalk.cpp)
target_include_directories(ptvr_raycast PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(ptvr_raycast PUBLIC ptvr_render PRIVATE ptvr_core ptvr_reference
  ptvr_culling ptvr_integration ptvr_gl ptvr_stages embree OpenMP::OpenMP_CXX ptvr_warnings)
target_include_directories(ptvr_raycast SYSTEM PRIVATE
  $<TARGET_PROPERTY:xsimd,INTERFACE_INCLUDE_DIRECTORIES>)
# Watertightness: every edge test must round the same way in every cell and lane (no
# fused multiply-adds chosen per call site), as in ptvr_reference.
target_compile_options(ptvr_raycast PRIVATE -ffp-contract=off)
# The AVX2 packet kernel: this file alone is compiled for AVX2 (no FMA: the edge tests
# must round as in the scalar walk), and called only where the CPU has it.
set_source_files_properties(PacketStepAvx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2")
