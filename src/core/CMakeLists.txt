# GL-free, VTK-free core: the mesh model, camera, transfer function and image type.
# Parsers of files and option text live above it (io/TransferFunctionFile for presets,
# scene/IsoOptionText for --iso and --light); ptvr_forbid_links keeps it that way.
add_library(ptvr_core STATIC TetMesh.cpp Camera.cpp TransferFunction.cpp ColorConversion.cpp Ciede2000.cpp
  TransferFunctionNodes.cpp
  VertexGradients.cpp IsoSurface.cpp Glob.cpp ImageComposite.cpp MeshSummary.cpp OutOfMemory.cpp)
target_include_directories(ptvr_core PUBLIC "${PROJECT_SOURCE_DIR}/src")
# OpenMP: the face adjacency sorts its buckets in parallel.
target_link_libraries(ptvr_core PUBLIC glm::glm PRIVATE ptvr_warnings OpenMP::OpenMP_CXX)
ptvr_forbid_links(ptvr_core "^ptvr_(gl|shaders|presets|io)$" "^VTK::" "^nlohmann_json" "^PkgConfig::" "^CLI11")
