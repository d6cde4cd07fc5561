# GL-free, VTK-free core: the mesh model, camera, transfer function and image type.
ptvr_embed_files(ptvr_presets NAMESPACE ptvr::presets BASE_DIR "${PROJECT_SOURCE_DIR}/presets"
  FILES ${PTVR_PRESET_FILES})
add_library(ptvr_core STATIC TetMesh.cpp Camera.cpp TransferFunction.cpp
  VertexGradients.cpp IsoSurface.cpp Glob.cpp)
target_include_directories(ptvr_core PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(ptvr_core PUBLIC glm::glm PRIVATE ptvr_warnings ptvr_presets nlohmann_json::nlohmann_json)
