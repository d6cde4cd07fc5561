cmake_minimum_required(VERSION 3.25)
# C is enabled as well as C++: VTK 9.1's package probes HDF5 and MPI with C.
project(ptvr VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PTVR_BUILD_TESTS "Build the GoogleTest suites" ON)
option(PTVR_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(PTVR_WITH_OSMESA "Build the OSMesa headless backend" ON)
option(PTVR_WITH_GLFW "Build the GLFW window backend (viewer)" ON)
option(PTVR_BUILD_PYTHON "Build the Python module (import ptvr) when pybind11 is found" ON)
option(PTVR_WITH_MPI "Build the MPI front end (mpirun -np N ptvr render) when MPI and IceT are found" ON)

# Warnings on for our own targets only (not for third-party headers).
add_library(ptvr_warnings INTERFACE)
target_compile_options(ptvr_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion)

find_package(glm REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
# Image files through libpng and OpenEXR themselves, not OpenImageIO: on Debian 12
# OpenImageIO loads ~250 shared libraries (opencv, ffmpeg, gdal...), which cost every ptvr
# process ~0.3 s of CPU before main() (measured; see bench/README.md, "Start-up").
find_package(PNG REQUIRED)
pkg_check_modules(OPENEXR REQUIRED IMPORTED_TARGET OpenEXR)
# .vtu appended zlib blocks: libdeflate inflates whole buffers about twice as fast as zlib.
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
if(PTVR_WITH_OSMESA)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
endif()
if(PTVR_WITH_GLFW)
  pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
endif()
find_package(VTK 9 REQUIRED COMPONENTS
  CommonCore CommonDataModel IOXML IOLegacy IOGeometry IOParallel IOExodus FiltersGeneral)

# MPI and IceT (issue #19): optional; without them the build has no MPI front end.
set(PTVR_MPI OFF)
if(PTVR_WITH_MPI)
  find_package(MPI COMPONENTS C)
  list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
  find_package(IceT)
  if(MPI_C_FOUND AND IceT_FOUND)
    set(PTVR_MPI ON)
  else()
    message(STATUS "ptvr: no MPI front end (MPI found: ${MPI_C_FOUND}, IceT found: ${IceT_FOUND})")
  endif()
endif()

include(cmake/EmbedFiles.cmake)
include(cmake/LinkChecks.cmake)
file(GLOB PTVR_PRESET_FILES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/presets/*.json")
file(GLOB PTVR_SHADER_FILES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/shaders/*.glsl"
  "${PROJECT_SOURCE_DIR}/shaders/*.vert" "${PROJECT_SOURCE_DIR}/shaders/*.geom"
  "${PROJECT_SOURCE_DIR}/shaders/*.frag" "${PROJECT_SOURCE_DIR}/shaders/*.comp")

enable_testing()
if(PTVR_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(PTVR_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
# Order follows the pipeline; a directory joins the build once it has a CMakeLists.txt.
foreach(dir shaders src sort src/cli src/python tools tests)
  if(dir STREQUAL "tests" AND NOT PTVR_BUILD_TESTS)
    continue()
  endif()
  if(EXISTS "${PROJECT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
