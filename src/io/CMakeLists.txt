# Mesh files -> TetMesh. VTK stays private: no public header includes it.
add_library(ptvr_io STATIC MeshReader.cpp MeshInfo.cpp MeshWriter.cpp InputChecks.cpp VtkCapture.cpp)
# The formats: the table (MeshFormats.cpp, one row each) and one reader per format.
# CellSplit and MeshAssembly turn what the VTK-based readers read into a TetMesh.
target_sources(ptvr_io PRIVATE MeshFormats.cpp CellSplit.cpp MeshAssembly.cpp
  VtuReader.cpp LegacyVtkReader.cpp AvsUcdReader.cpp AvsUcdBinaryReader.cpp
  Plot3dReader.cpp Plot3dLayout.cpp ExodusReader.cpp OffReader.cpp PvtuReader.cpp)
target_link_libraries(ptvr_io
  PUBLIC ptvr_core
  PRIVATE ptvr_warnings
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOXML VTK::IOLegacy
    VTK::IOGeometry VTK::IOParallel VTK::IOExodus VTK::exodusII VTK::FiltersGeneral)
target_sources(ptvr_io PRIVATE Series.cpp PvdScanner.cpp FilePattern.cpp)
# VtuAppendedData decodes .vtu appended data itself (zlib streams inflated by libdeflate,
# blocks in parallel):
# whole meshes (VtuAppendedReader, the .vtu reader's fast path) and a series step's
# scalar block when its topology is stored as the base step's.
target_sources(ptvr_io PRIVATE VtuAppendedData.cpp VtuAppendedReader.cpp MappedFile.cpp FileIdentity.cpp)
target_link_libraries(ptvr_io PRIVATE PkgConfig::LIBDEFLATE OpenMP::OpenMP_CXX)

# Transfer functions from ParaView preset JSON, and the presets shipped inside ptvr
# (presets/*.json, embedded at build time).
ptvr_embed_files(ptvr_presets NAMESPACE ptvr::presets BASE_DIR "${PROJECT_SOURCE_DIR}/presets"
  FILES ${PTVR_PRESET_FILES})
target_sources(ptvr_io PRIVATE TransferFunctionFile.cpp TransferFunctionWriter.cpp)
target_link_libraries(ptvr_io PRIVATE ptvr_presets nlohmann_json::nlohmann_json)
