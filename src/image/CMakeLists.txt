# Image files (PNG through libpng, EXR through OpenEXR) and image comparison metrics. GL-free.
add_library(ptvr_image STATIC ImageIO.cpp PngFile.cpp ExrFile.cpp ImageCompare.cpp)
target_include_directories(ptvr_image PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(ptvr_image PUBLIC ptvr_core glm::glm PRIVATE ptvr_warnings PNG::PNG PkgConfig::OPENEXR)
