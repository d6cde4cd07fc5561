# Many machines (issue #19). The ranks' share of the bricks, MPI-free; then, when the MPI
# front end is built, mpirun runs in the suite: --oversubscribe (more ranks than cores),
# as root where CI is (OpenMPI's two variables), every rank headless.
ptvr_add_test(mpi_regions_test LABELS cpu
  SOURCES RankRegionsTest.cpp
  LIBS ptvr_mpi_regions ptvr_bricks ptvr_sort)
if(TARGET ptvr_mpi)
  find_program(PTVR_MPIRUN NAMES mpirun mpiexec HINTS ${MPIEXEC_EXECUTABLE})
  if(PTVR_MPIRUN)
    add_test(NAME mpi.render_equals_single_process COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/mpi_render.sh"
      "${PTVR_MPIRUN}" "$<TARGET_FILE:ptvr>" "${PROJECT_SOURCE_DIR}/meshes/post.vtk" "${PTVR_TEST_OUTPUT}/mpi_render")
    set_tests_properties(mpi.render_equals_single_process PROPERTIES LABELS cpu TIMEOUT 400 RUN_SERIAL TRUE)
  endif()
endif()
if(TARGET ptvr_mpi AND PTVR_MPIRUN)
  add_test(NAME mpi.faults_end_every_rank COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/mpi_faults.sh"
    "${PTVR_MPIRUN}" "$<TARGET_FILE:ptvr>" "${PROJECT_SOURCE_DIR}/meshes/post.vtk" "${PTVR_TEST_OUTPUT}/mpi_faults")
  set_tests_properties(mpi.faults_end_every_rank PROPERTIES LABELS cpu TIMEOUT 120 RUN_SERIAL TRUE)
endif()
