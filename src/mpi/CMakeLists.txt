# Many machines (issue #19): MPI and IceT. Built only when both are found (PTVR_MPI);
# without them `ptvr` has no MPI front end. RankRegions is MPI-free and tested alone.
add_library(ptvr_mpi_regions STATIC RankRegions.cpp)
target_include_directories(ptvr_mpi_regions PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(ptvr_mpi_regions PUBLIC ptvr_bricks ptvr_core PRIVATE ptvr_warnings)
if(PTVR_MPI)
  add_library(ptvr_mpi STATIC MpiSession.cpp IceTComposite.cpp DistributedRender.cpp RankRenderer.cpp Together.cpp Redistribute.cpp)
  target_include_directories(ptvr_mpi PUBLIC "${PROJECT_SOURCE_DIR}/src")
  target_link_libraries(ptvr_mpi PUBLIC ptvr_mpi_regions ptvr_scene ptvr_render ptvr_bricks ptvr_core MPI::MPI_C
    PRIVATE ptvr_warnings IceT::MPI IceT::Core OpenMP::OpenMP_CXX)
  # The C API only: mpi.h would otherwise bring the deprecated C++ bindings (libmpi_cxx).
  target_compile_definitions(ptvr_mpi PUBLIC PTVR_WITH_MPI PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
endif()
