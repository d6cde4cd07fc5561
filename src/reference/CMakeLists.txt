# The exact CPU reference renderer (ray caster through the tetrahedra); GL-free.
add_library(ptvr_reference STATIC BoundaryBvh.cpp BoundaryTriangles.cpp TetRayCaster.cpp ReferenceRenderer.cpp)
target_include_directories(ptvr_reference PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(ptvr_reference PUBLIC ptvr_core ptvr_render OpenMP::OpenMP_CXX
  PRIVATE ptvr_warnings)
# Watertightness needs every edge test to round the same way wherever it is inlined (the
# walk and the boundary BVH): no fused multiply-adds chosen per call site.
target_compile_options(ptvr_reference PRIVATE -ffp-contract=off)
