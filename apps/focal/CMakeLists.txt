# the scene key table's command-line flags (a library, so tests/cli can give it a table of their own)
add_library(focal_cli_flags STATIC key_flags.cpp)
add_library(focal::cli_flags ALIAS focal_cli_flags)
focal_set_sanitizers(focal_cli_flags)
target_include_directories(focal_cli_flags PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(focal_cli_flags PUBLIC focal::scene CLI11::CLI11 nlohmann_json::nlohmann_json)
focal_set_warnings(focal_cli_flags)

# the viewer's logic: script parser and runner, keyframes, camera controller, render
# scheduling, playback and interaction state. No window, GLFW or ImGui here (those stay in
# focal_app below), so tests/viewer's unit tests run without a display.
add_library(focal_viewer_logic STATIC
  view/animation_export.cpp
  view/animation_state.cpp
  view/camera_controller.cpp
  view/focus_animator.cpp
  view/frame_playback.cpp
  view/image_layout.cpp
  view/interaction.cpp
  view/keyframes.cpp
  view/render_schedule.cpp
  view/script.cpp
  view/script_runner.cpp
  view/volume_histogram.cpp)
add_library(focal::viewer_logic ALIAS focal_viewer_logic)
focal_set_sanitizers(focal_viewer_logic)
target_include_directories(focal_viewer_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(focal_viewer_logic PUBLIC focal::io fmt::fmt nlohmann_json::nlohmann_json)
focal_set_warnings(focal_viewer_logic)

# the focal command (sources one per line, sorted: adding a file is a visible CMake change)
add_executable(focal_app
  cmd_animate.cpp
  cmd_bench.cpp
  cmd_compare.cpp
  cmd_info.cpp
  cmd_render.cpp
  cmd_view.cpp
  frame_farm.cpp
  main.cpp
  parallel_run.cpp
  raw_options.cpp
  scene_loading.cpp
  terminal_progress.cpp)
focal_set_sanitizers(focal_app)
set_target_properties(focal_app PROPERTIES OUTPUT_NAME focal)
target_link_libraries(focal_app PRIVATE focal::focal focal::cli_flags CLI11::CLI11)
focal_set_warnings(focal_app)
# CLI11 is header-only and costs ~6 s of compile per file that includes it: parsed once
target_precompile_headers(focal_app PRIVATE <CLI/CLI.hpp>)

# frame-parallel `focal animate` over MPI ranks: one binary, MPI when found (top-level
# CMakeLists.txt); it still runs as a single process without mpirun
if(MPI_CXX_FOUND)
  target_link_libraries(focal_app PRIVATE MPI::MPI_CXX)
  target_compile_definitions(focal_app PRIVATE FOCAL_HAS_MPI=1)
endif()

# focal view: GLFW + Dear ImGui live here only, never in the library (docs/conventions.md "Layout").
# Debian's libimgui-dev compiles the GLFW and OpenGL 3 backends into libimgui.a.
if(FOCAL_BUILD_VIEWER)
  find_package(glfw3 3.3 REQUIRED)
  find_package(Threads REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  if(NOT TARGET PkgConfig::EPOXY)
    pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
  endif()
  target_sources(focal_app PRIVATE
    view/animation_panel.cpp
    view/frame_loader.cpp
    view/image_texture.cpp
    view/key_widgets.cpp
    view/panels.cpp
    view/render_service.cpp
    view/render_view.cpp
    view/run_viewer.cpp
    view/tf_editor_1d.cpp
    view/tf_editor_2d.cpp
    view/viewer.cpp
    view/window.cpp)
  target_link_libraries(focal_app PRIVATE focal::viewer_logic glfw PkgConfig::IMGUI PkgConfig::EPOXY Threads::Threads ${CMAKE_DL_LIBS})
  target_compile_definitions(focal_app PRIVATE FOCAL_HAS_VIEWER=1)
endif()
