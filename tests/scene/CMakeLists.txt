# Scene construction: the view printed as `ptvr render` options (ViewArgs) read back
# through the CLI's own options to the same scene (cpu: renderers are registered, never
# created).
ptvr_add_test(scene_view_args_test LABELS cpu SOURCES ViewArgsTest.cpp
  LIBS ptvr_cli_options ptvr_scene ptvr_builtin_renderers ptvr_sort)
