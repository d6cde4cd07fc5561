# Scene construction: the view printed as `ptvr render` options (ViewArgs) read back
# through the CLI's own options to the same scene (cpu: renderers are registered, never
# created).
ptvr_add_test(scene_view_args_test LABELS cpu SOURCES ViewArgsTest.cpp
  LIBS ptvr_cli_options ptvr_scene ptvr_builtin_renderers ptvr_sort)
# The options layer (src/scene): option text into scene values, GL-free (label cpu).
ptvr_add_test(ptvr_scene_iso_option_text_test LABELS cpu SOURCES IsoOptionTextTest.cpp
  LIBS ptvr_scene)
# scene::cameraArgs read back field by field (moved from Camera::toOptions's test in core).
ptvr_add_test(ptvr_scene_camera_args_test LABELS cpu SOURCES CameraArgsTest.cpp LIBS ptvr_scene)
