# Mesh files -> TetMesh. VTK stays private: no public header includes it.
add_library(ptvr_io STATIC MeshReader.cpp InputChecks.cpp OffReader.cpp AvsUcdReader.cpp VtkMeshReader.cpp VtkCapture.cpp Plot3dLayout.cpp MeshWriter.cpp MeshInfo.cpp)
target_link_libraries(ptvr_io
  PUBLIC ptvr_core
  PRIVATE ptvr_warnings
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOXML VTK::IOLegacy
    VTK::IOGeometry VTK::IOParallel VTK::IOExodus VTK::exodusII VTK::FiltersGeneral)
target_sources(ptvr_io PRIVATE Series.cpp)
# Series decodes a .vtu step's scalar block itself (zlib) when its topology is stored as
# the base step's.
find_package(ZLIB REQUIRED)
target_link_libraries(ptvr_io PRIVATE ZLIB::ZLIB)

# Transfer functions from ParaView preset JSON, and the presets shipped inside ptvr
# (presets/*.json, embedded at build time).
ptvr_embed_files(ptvr_presets NAMESPACE ptvr::presets BASE_DIR "${PROJECT_SOURCE_DIR}/presets"
  FILES ${PTVR_PRESET_FILES})
target_sources(ptvr_io PRIVATE TransferFunctionFile.cpp)
target_link_libraries(ptvr_io PRIVATE ptvr_presets nlohmann_json::nlohmann_json)
