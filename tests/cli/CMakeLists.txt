# Command-line tests: --help, `info` on every shared mesh, bad input, golden images.
set(PTVR_EXE "$<TARGET_FILE:ptvr>")

add_test(NAME cli.help COMMAND ptvr --help)
set_tests_properties(cli.help PROPERTIES LABELS cpu PASS_REGULAR_EXPRESSION "info.*render.*convert")
foreach(cmd info render convert compare bench view)
  add_test(NAME cli.help.${cmd} COMMAND ptvr ${cmd} --help)
  set_tests_properties(cli.help.${cmd} PROPERTIES LABELS cpu PASS_REGULAR_EXPRESSION "Usage")
endforeach()
add_test(NAME cli.render.help_lists_renderers COMMAND ptvr render --help)
set_tests_properties(cli.render.help_lists_renderers PROPERTIES LABELS cpu
  PASS_REGULAR_EXPRESSION "reference:")

# Bad input: a clear message naming the thing at fault, and a non-zero exit
# (ptvr_cli_error, tests/CMakeLists.txt).
ptvr_cli_error(missing_mesh "readMesh: .*nope.vtk: no such file" info nope.vtk)
ptvr_cli_error(unknown_array "meshes/post.vtk: no point array 'Nope'; the file has: Pressure"
  render meshes/post.vtk --array Nope -o ${PTVR_TEST_OUTPUT}/x.png)
ptvr_cli_error(unknown_renderer "--renderer: unknown renderer 'nope'; valid: .*reference"
  render meshes/post.vtk --renderer nope -o ${PTVR_TEST_OUTPUT}/x.png)
ptvr_cli_error(bad_size "--size: '0,5'" render meshes/post.vtk --size 0,5 -o ${PTVR_TEST_OUTPUT}/x.png)
ptvr_cli_error(bad_vector "--camera-position: '1,2' has 2 numbers, expected 3"
  render meshes/post.vtk --camera-position 1,2 -o ${PTVR_TEST_OUTPUT}/x.png)
ptvr_cli_error(bad_image_extension "valid: .png, .exr"
  render meshes/post.vtk --renderer reference --size 8,8 -o ${PTVR_TEST_OUTPUT}/x.jpg)
ptvr_cli_error(unknown_tf "--tf: .*'no-such-preset' is neither a shipped preset" render meshes/post.vtk --tf no-such-preset -o ${PTVR_TEST_OUTPUT}/x.png)
# Renderer parameters (issue #15): one option per declared parameter, checked against the
# chosen renderer's declaration; the help shows each one's values and default.
ptvr_cli_error(unknown_param_value "--cull: unknown value 'maybe'; valid: on, off \\(renderer 'hapt'\\)"
  render meshes/post.vtk --cull maybe -o ${PTVR_TEST_OUTPUT}/x.png)
ptvr_cli_error(param_of_another_renderer
  "--interp: renderer 'reference' has no parameter 'interp'; valid: none"
  render meshes/post.vtk --renderer reference --interp hapt -o ${PTVR_TEST_OUTPUT}/x.png)
add_test(NAME cli.render.help_lists_params COMMAND ptvr render --help)
set_tests_properties(cli.render.help_lists_params PROPERTIES LABELS cpu PASS_REGULAR_EXPRESSION
  "--interp exact\\|hapt[\n ]+hapt: how the thick vertex[^\n]*\\(default exact\\)\n.*--integrate ppi\\|table\\|preint\\|preint-whole\\|linear[\n ]+hapt: segment integration[^\n]*\\(default ppi\\)\n.*--cull on\\|off[\n ]+hapt: on leaves out[^\n]*\\(default on\\)\n")
ptvr_cli_error(convert_needs_vtu "must end in .vtu" convert meshes/post.vtk ${PTVR_TEST_OUTPUT}/x.vtk)

# `ptvr info` prints the right counts for every mesh in the shared folder.
set(S "${PTVR_SHARED_MESHES}")
function(ptvr_cli_info name regex)
  add_test(NAME cli.info.${name} COMMAND ptvr info ${ARGN})
  set_tests_properties(cli.info.${name} PROPERTIES LABELS cpu PASS_REGULAR_EXPRESSION "${regex}")
endfunction()
set(V "vertices: +")
set(T "\ntetrahedra: +")
ptvr_cli_info(bundled_post "${V}2,288${T}8,750" "${PROJECT_SOURCE_DIR}/meshes/post.vtk")
# Bricks (issue #18): the partition's report, and the budget options' errors.
ptvr_cli_info(bricks_post "\nbricks: +[0-9]+  \\(budget: 4000 cells \\(--brick-cells\\)\\)\ncells added by clipping: +[0-9,]+ .*\nbrick cells: +#0: [0-9,]+ cells.*\nhost bytes per tet: .*\nGPU bytes per tet: .*\nresident: +every brick .*\npartition time: "
  "${PROJECT_SOURCE_DIR}/meshes/post.vtk" --brick-cells 4000)
ptvr_cli_info(bricks_post_gpu_memory "\nbricks: +[0-9]+  \\(budget: 65536 GPU bytes resident \\(--gpu-memory 64K; bricks of at most half that\\)\\).*\nresident: +[0-9]+ bricks, [0-9.]+ MiB; streamed every frame: [0-9]+ bricks through a slot of "
  "${PROJECT_SOURCE_DIR}/meshes/post.vtk" --gpu-memory 64K)
ptvr_cli_error(gpu_memory_unit "--gpu-memory: '64Q' has an unknown unit 'Q'" info meshes/post.vtk --gpu-memory 64Q)
ptvr_cli_error(brick_cells_zero "--brick-cells: '0' must be a whole number of cells, 1 or more"
  render meshes/post.vtk -o ${PTVR_TEST_OUTPUT}/never.png --brick-cells 0)
ptvr_cli_error(gpu_memory_render "--gpu-memory: 'lots' is not a size" render meshes/post.vtk
  -o ${PTVR_TEST_OUTPUT}/never.png --gpu-memory lots)
ptvr_cli_error(two_brick_budgets_render "--brick-cells and --gpu-memory both size the bricks"
  render meshes/post.vtk -o ${PTVR_TEST_OUTPUT}/never.png --gpu-memory 1M --brick-cells 4)
ptvr_cli_error(two_brick_budgets "--brick-cells and --gpu-memory both size the bricks"
  info meshes/post.vtk --gpu-memory 1M --brick-cells 4)
if(EXISTS "${S}")
  ptvr_cli_info(spx "${V}2,896${T}12,936" "${S}/spx/spx.inp")
  ptvr_cli_info(vtkdata_post "${V}2,288${T}8,750" "${S}/vtkdata-post-tets/post.vtk")
  ptvr_cli_info(bluntfin "${V}40,960${T}187,395" "${S}/bluntfin/bluntfinxyz.bin" --q "${S}/bluntfin/bluntfinq.bin")
  ptvr_cli_info(combustion "${V}47,025${T}215,040" "${S}/combustion/combxyz.bin" --q "${S}/combustion/combq.bin")
  ptvr_cli_info(oxygen_post "${V}109,744${T}513,375" "${S}/oxygen-post/postxyz.bin" --q "${S}/oxygen-post/postq.bin")
  ptvr_cli_info(disk_out_ref "${V}8,499${T}44,832" "${S}/disk_out_ref/disk_out_ref.ex2")
endif()

# convert -> info round trip.
add_test(NAME cli.convert.roundtrip COMMAND "${CMAKE_COMMAND}"
  -DPTVR=${PTVR_EXE} -DIN=${PROJECT_SOURCE_DIR}/meshes/post.vtk -DOUT=${PTVR_TEST_OUTPUT}/post_converted.vtu
  -P "${CMAKE_CURRENT_SOURCE_DIR}/convert_roundtrip.cmake")
set_tests_properties(cli.convert.roundtrip PROPERTIES LABELS cpu)

# Golden images.
macro(ptvr_golden_case name golden limits)
  cmake_parse_arguments(G "CHECK_ONLY" "" "ARGS" ${ARGN})
  add_test(NAME cli.golden.${name} COMMAND "${CMAKE_COMMAND}"
    -DPTVR=${PTVR_EXE} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT_DIR=${PTVR_TEST_OUTPUT}/golden
    -DNAME=${name} -DGOLDEN=${golden} "-DLIMITS=${limits}" "-DARGS=${G_ARGS}" -DMODE=check
    -P "${CMAKE_CURRENT_SOURCE_DIR}/golden.cmake")
  if(" ${G_ARGS} " MATCHES " --renderer;reference ")
    set_tests_properties(cli.golden.${name} PROPERTIES LABELS "cpu;golden")
  else()
    set_tests_properties(cli.golden.${name} PROPERTIES LABELS "gl;golden")
  endif()
endmacro()
include("${PROJECT_SOURCE_DIR}/tests/golden/cases.cmake")

# --stats with bricks streamed under --gpu-memory: the bricks' counters, and the
# violations counted in each brick's own order (MPVONC: none, cutting adds none).
add_test(NAME cli.render.stats_bricks COMMAND ptvr render meshes/post.vtk --size 64,48 --renderer hapt
  --sorter mpvonc --gpu-memory 120K --stats -o ${PTVR_TEST_OUTPUT}/stats_bricks.png
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(cli.render.stats_bricks PROPERTIES LABELS gl
  PASS_REGULAR_EXPRESSION "bricks: [0-9]+\n.*bricks streamed: [1-9][0-9]*\n.*visibility violations \\(mpvonc\\): 0 interior faces \\(in [0-9]+ bricks' orders\\)")
# --stats reports the frame's phases and the sorter's visibility violations.
add_test(NAME cli.render.stats COMMAND ptvr render meshes/post.vtk --size 64,48 --sorter mpvonc
  --stats -o ${PTVR_TEST_OUTPUT}/stats.png WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(cli.render.stats PROPERTIES LABELS gl
  PASS_REGULAR_EXPRESSION "draw .* ms.*visibility violations \\(mpvonc\\): 0 interior faces")
# A plain render (--renderer auto) says which renderer drew and why, and names it when done.
add_test(NAME cli.render.auto_says_why COMMAND ptvr render meshes/post.vtk --size 64,48 --stats
  -o ${PTVR_TEST_OUTPUT}/auto.png WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(cli.render.auto_says_why PROPERTIES LABELS gl
  PASS_REGULAR_EXPRESSION "frame: renderer (raycast|hapt),.*note: renderer: (raycast|hapt) \\(--renderer auto: GL is [^\n]+\\).*wrote [^\n]+ \\(64x48, (raycast|hapt)\\)")
ptvr_cli_error(auto_two_renderers "--renderer auto: --max-opacity is raycast's, but --interp is hapt's"
  render meshes/post.vtk --interp exact --max-opacity 1 -o ${PTVR_TEST_OUTPUT}/x.png)

# --- bad input (issue 7): hostile files generated at configure time into the build
# tree; each is a clear error (exit 1) naming the file and the line, cell or vertex.
set(H "${PTVR_TEST_OUTPUT}/hostile")
file(MAKE_DIRECTORY "${H}")
set(ptvr_tet4 "0 0 0 0\n1 0 0 1\n0 1 0 2\n0 0 1 3\n")
file(WRITE "${H}/nan.off" "4 1\n0 0 0 0\n1 0 nan 1\n0 1 0 2\n0 0 1 3\n0 1 2 3\n")
file(WRITE "${H}/truncated.off" "4 1\n${ptvr_tet4}")
file(WRITE "${H}/out_of_range.off" "4 1\n${ptvr_tet4}0 1 2 4\n")
file(WRITE "${H}/empty.off" "")
file(WRITE "${H}/quirks.off" "6 3\n${ptvr_tet4}1 0 0 1\n5 5 5 5\n0 1 2 3\n0 1 1 3\n3 2 4 0\n")
file(WRITE "${H}/allbad.off" "4 1\n${ptvr_tet4}0 1 1 3\n")
file(WRITE "${H}/bad_index.inp" "4 1 0 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n1 1 tet 1 2 3 9\n")
file(WRITE "${H}/text.vtu" "hello, not XML\n")
file(WRITE "${H}/bad_tf.json" "{\"RGBPoints\": [0, 1, 0, 0, 1, 2, 0, 0]}")
file(WRITE "${H}/broken_tf.json" "{\"RGBPoints\": [0, 1, 0,")
# A PNG renamed .vtu / .ex2: the shipped bench plot.
configure_file("${PROJECT_SOURCE_DIR}/bench/targets-llvmpipe.png" "${H}/image.vtu" COPYONLY)
configure_file("${PROJECT_SOURCE_DIR}/bench/targets-llvmpipe.png" "${H}/image.ex2" COPYONLY)
ptvr_cli_error(hostile_nan_off "readOff: .*nan.off: line 3: z 'nan' is not finite.*--sanitize" info ${H}/nan.off)
ptvr_cli_error(hostile_truncated_off "readOff: .*truncated.off: file ends at line 5: expected 1 tetrahedra, found 0"
  info ${H}/truncated.off)
ptvr_cli_error(hostile_index_off "out_of_range.off: line 6: tetrahedron 0 has vertex 4, but the mesh has 4 vertices"
  info ${H}/out_of_range.off)
ptvr_cli_error(hostile_empty_off "empty.off: file ends at line 0: no header" info ${H}/empty.off)
ptvr_cli_error(hostile_index_inp "bad_index.inp: line 6: cell 0 has node 9, which the file does not define"
  info ${H}/bad_index.inp)
ptvr_cli_error(hostile_png_vtu "readVtu: .*image.vtu: not a VTK XML file: it starts like a PNG image" info ${H}/image.vtu)
ptvr_cli_error(hostile_png_ex2 "readExodus: .*image.ex2: not an Exodus II file: it starts like a PNG image"
  info ${H}/image.ex2)
ptvr_cli_error(hostile_text_vtu "text.vtu: not a VTK XML file: it starts with \"hello, not XML" info ${H}/text.vtu)
ptvr_cli_error(hostile_sanitize_nothing_left "allbad.off: no cells are left after --sanitize"
  info ${H}/allbad.off --sanitize)
ptvr_cli_error(hostile_tf_colour "--tf: .*bad_tf.json: RGBPoints node 1 has colour \\(2, 0, 0\\) outside \\[0,1\\]"
  render meshes/post.vtk --tf ${H}/bad_tf.json -o ${PTVR_TEST_OUTPUT}/x.png)
ptvr_cli_error(hostile_tf_json "--tf: .*broken_tf.json: not valid JSON"
  render meshes/post.vtk --tf ${H}/broken_tf.json -o ${PTVR_TEST_OUTPUT}/x.png)
ptvr_cli_error(hostile_azimuth_nan "--azimuth" render meshes/post.vtk --azimuth nan -o ${PTVR_TEST_OUTPUT}/x.png)
ptvr_cli_error(hostile_clipping "--clipping-range: '5,1': need 0 < near < far"
  render meshes/post.vtk --clipping-range 5,1 -o ${PTVR_TEST_OUTPUT}/x.png)
ptvr_cli_error(hostile_view_up "--view-up: 'inf,0,0' is not a list of 3 finite numbers"
  render meshes/post.vtk --view-up inf,0,0 -o ${PTVR_TEST_OUTPUT}/x.png)
# Quirks that render are warnings in `info`; --sanitize repairs them and counts.
ptvr_cli_info(hostile_quirk_warnings
  "warning: 1 cell repeats a vertex \\(first: cell 1.*warning: 1 vertex lies at the position of another.*warning: 1 vertex is used by no cell"
  ${H}/quirks.off)
ptvr_cli_info(hostile_sanitize_counts
  "tetrahedra: +1\n.*sanitize: merged 1 coincident vertex.*sanitize: dropped 1 cell that repeats a vertex.*sanitize: removed 2 vertices"
  ${H}/quirks.off --sanitize)
# The brick cache: written, drawn from bit for bit, found stale, corrupt or truncated and
# written anew, never half-written by a full disk or a killed writer (brick_cache.sh).
add_test(NAME cli.brick_cache COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/brick_cache.sh" ${PTVR_EXE}
  "${PROJECT_SOURCE_DIR}/meshes/post.vtk" "${PTVR_TEST_OUTPUT}/brick_cache")
set_tests_properties(cli.brick_cache PROPERTIES LABELS cpu TIMEOUT 120)
# An interrupted render leaves no partial file and no temporary (SIGINT, then SIGTERM).
add_test(NAME cli.render.interrupted_leaves_no_file COMMAND bash
  "${CMAKE_CURRENT_SOURCE_DIR}/interrupted_render.sh" ${PTVR_EXE}
  "${PROJECT_SOURCE_DIR}/meshes/post.vtk" "${PTVR_TEST_OUTPUT}/interrupted")
set_tests_properties(cli.render.interrupted_leaves_no_file PROPERTIES LABELS cpu TIMEOUT 60)
# Without --array, render reads only the mapped array (issue 10): a garbage second array
# does not stop it; info, which lists every array, reports it.
add_test(NAME cli.render.first_array_only COMMAND "${CMAKE_COMMAND}" -DPTVR=${PTVR_EXE}
  -DOUT_DIR=${PTVR_TEST_OUTPUT}/first_array -P "${CMAKE_CURRENT_SOURCE_DIR}/first_array.cmake")
set_tests_properties(cli.render.first_array_only PROPERTIES LABELS cpu)
# Out of memory (a data limit too small for a 1600² image) is an error that says so, with
# the limit, exit status 1, and no image: not an internal error.
add_test(NAME cli.render.out_of_memory_says_so COMMAND bash -c
  "ulimit -d 200000 && ! \"$1\" render meshes/post.vtk --size 1600,1600 -o \"$2\" && test ! -e \"$2\" && echo failed, no image"
  bash ${PTVR_EXE} ${PTVR_TEST_OUTPUT}/out_of_memory.png WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(cli.render.out_of_memory_says_so PROPERTIES LABELS gl
  PASS_REGULAR_EXPRESSION "ptvr: error: .*out of memory.*ulimit -d 200000 KiB.*failed, no image"
  FAIL_REGULAR_EXPRESSION "internal error")
