# ptvr bench: scene files, reference-cache hashing, statistics, modes, and a tiny
# end-to-end run with the CPU reference only (no GL: label cpu).
ptvr_add_test(ptvr_bench_test LABELS cpu
  SOURCES SceneFileTest.cpp ReferenceCacheTest.cpp StatisticsTest.cpp ModesTest.cpp
    BenchRunTest.cpp
  LIBS ptvr_bench ptvr_builtin_renderers ptvr_reference ptvr_io ptvr_image ptvr_render ptvr_sort ptvr_sort_gl)
# What `--renderer auto` chooses (renderers/DefaultChoice.h) and `--modes default`: it
# probes this machine's GL device (label gl).
ptvr_add_test(ptvr_default_choice_test LABELS gl SOURCES DefaultChoiceTest.cpp
  LIBS ptvr_bench ptvr_builtin_renderers ptvr_render)

# tools/plot_bench.py on a hand-written results.json (a failed mode, an exact mode, a
# dominated one): the script must run and write the PNG. Only where a Python with
# matplotlib exists (python3-matplotlib; the PATH's python3 may be a pyenv one without it).
find_program(PTVR_BENCH_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(PTVR_BENCH_PYTHON)
  execute_process(COMMAND "${PTVR_BENCH_PYTHON}" -c "import matplotlib"
    RESULT_VARIABLE ptvr_bench_no_matplotlib OUTPUT_QUIET ERROR_QUIET)
  if(ptvr_bench_no_matplotlib EQUAL 0)
    add_test(NAME BenchPlotScriptTest
      COMMAND "${PTVR_BENCH_PYTHON}" "${PROJECT_SOURCE_DIR}/tools/plot_bench.py"
        "${CMAKE_CURRENT_SOURCE_DIR}/data/results-sample.json"
        -o "${PTVR_TEST_OUTPUT}/bench-plot-sample.png")
    set_tests_properties(BenchPlotScriptTest PROPERTIES LABELS cpu)
  endif()
endif()
