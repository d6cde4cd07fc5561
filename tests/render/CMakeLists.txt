# The renderer interface: parameter declarations and the registry's checks (no renderer,
# no GL).
ptvr_add_test(render_params_test LABELS cpu SOURCES RendererParamsTest.cpp LIBS ptvr_render)
