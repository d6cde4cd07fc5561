# The interactive viewer (`ptvr view`). GL-free parts (the view state and its set keys,
# camera moves, scripts and their runner, frame scheduling, series playback) are a
# library of their own so that their tests need no display. StepLoader (a series' steps
# decoded on a thread of its own) is GL-free too.
find_package(Threads REQUIRED)
add_library(ptvr_viewer_control STATIC CameraControl.cpp Script.cpp ScriptRunner.cpp SeriesPlayback.cpp
  TfEdit.cpp Histogram.cpp
  StepLoader.cpp ViewKeys.cpp ViewState.cpp)
target_include_directories(ptvr_viewer_control PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(ptvr_viewer_control PUBLIC ptvr_scene ptvr_play ptvr_io ptvr_render ptvr_core glm::glm
  PRIVATE ptvr_warnings Threads::Threads)

if(NOT PTVR_WITH_GLFW)
  return()
endif()
# Debian's libimgui-dev: a static libimgui.a that already holds the GLFW and OpenGL3
# backends (headers under backends/). Its OpenGL3 backend loads GL itself (dlopen).
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(ptvr_viewer STATIC Viewer.cpp Panel.cpp TfEditorPanel.cpp ImagePresenter.cpp ContextSwitch.cpp)
# ptvr_gl is public: ImagePresenter.h holds GL handles.
target_link_libraries(ptvr_viewer PUBLIC ptvr_viewer_control ptvr_play ptvr_io ptvr_render ptvr_gl ptvr_core
  PRIVATE ptvr_scene ptvr_image ptvr_sort PkgConfig::GLFW PkgConfig::EGL PkgConfig::IMGUI ${CMAKE_DL_LIBS}
  ptvr_warnings)
