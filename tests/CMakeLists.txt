# One test executable per module; every TEST is its own CTest entry (gtest_discover_tests).
# The sources are listed one per line, sorted, so adding a test file is a visible CMake change.

# focal::test_support: what the tests share over GoogleTest (image assertions, test data
# files, the focal command runner), over focal::testing (support/CMakeLists.txt: the
# procedural volumes and scenes, which the benchmarks link too)
add_library(focal_test_support STATIC
  support/cli_runner.cpp
  support/image_asserts.cpp
  support/test_data.cpp)
add_library(focal::test_support ALIAS focal_test_support)
focal_set_sanitizers(focal_test_support)
target_include_directories(focal_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(focal_test_support PUBLIC focal::testing focal::frame GTest::gtest)
target_compile_definitions(focal_test_support PUBLIC
  FOCAL_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  FOCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FOCAL_BINARY="$<TARGET_FILE:focal_app>")
focal_set_warnings(focal_test_support)

# focal_test_module(<dir> SOURCES <files...> LIBS <libs...> [LABELS <labels...>] [TIMEOUT s]
#                   [FOREIGN_LEAKS]): the executable <dir>_tests from SOURCES (relative to
# this folder: <dir>/<name>_test.cpp), its tests named <dir>.<Suite>.<Test>.
# FOREIGN_LEAKS: the tests create OpenGL contexts or run mpirun. Under AddressSanitizer they
# run without leak detection: Mesa's llvmpipe leaks 112 bytes in 2 allocations per process
# from a driver it unloads at exit, and OpenMPI leaks from the components it loads (its op
# selection, and blocks of modules it has unloaded), which LeakSanitizer can neither
# symbolize nor suppress (every other ASan/UBSan check stays on; docs/robustness.md
# "Sanitizers in CI").
function(focal_test_module dir)
  cmake_parse_arguments(ARG "FOREIGN_LEAKS" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "focal_test_module(${dir}): no SOURCES")
  endif()
  set(target ${dir}_tests)
  add_executable(${target} ${ARG_SOURCES})
  focal_set_sanitizers(${target})
  target_link_libraries(${target} PRIVATE focal::test_support ${ARG_LIBS} GTest::gtest_main)
  focal_set_warnings(${target})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  # gtest_discover_tests flattens a list-valued property, so the labels travel as one
  # comma-joined label; `ctest -L` takes a regular expression, so `-L gpu` still selects it
  string(JOIN "," labels ${dir} ${ARG_LABELS})
  set(environment "")
  if(ARG_FOREIGN_LEAKS AND FOCAL_SANITIZE MATCHES "address")
    set(environment ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  endif()
  gtest_discover_tests(${target} TEST_PREFIX "${dir}." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "${labels}" TIMEOUT ${ARG_TIMEOUT} ${environment}
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

focal_test_module(core
  SOURCES
    core/image_test.cpp
    core/parallel_test.cpp
    core/progress_test.cpp
    core/srgb8_test.cpp
  LIBS focal::core)
focal_test_module(volume
  SOURCES
    volume/minmax_reduce_test.cpp
    volume/preintegrated_tf_test.cpp
    volume/tf_lut_test.cpp
    volume/tf_opacity_scale_test.cpp
    volume/voxel_buffer_test.cpp
  LIBS focal::volume)
focal_test_module(camera
  SOURCES
    camera/camera_test.cpp
  LIBS focal::camera)
focal_test_module(scene
  SOURCES
    scene/dof_settings_test.cpp
    scene/scene_format_doc_test.cpp
    scene/scene_keys_test.cpp
  LIBS focal::scene)
focal_test_module(frame
  SOURCES
    frame/circle_of_confusion_test.cpp
    frame/focal_plane_test.cpp
    frame/lens_test.cpp
    frame/metrics_test.cpp
    frame/occlusion_cone_test.cpp
    frame/parameter_validation_test.cpp
    frame/pick_focus_test.cpp
    frame/slice_walk_test.cpp
    frame/slicing_test.cpp
    frame/tilted_filters_test.cpp
    frame/volume_scene_test.cpp
  LIBS focal::frame)
focal_test_module(kernels
  SOURCES
    kernels/banded_blur_test.cpp
    kernels/grid_blur_test.cpp
    kernels/occlusion_attenuate_test.cpp
    kernels/occlusion_gather_test.cpp
    kernels/shade_span_test.cpp
    kernels/upsample_test.cpp
  LIBS focal::kernels)
focal_test_module(io
  SOURCES
    io/dicom_reader_test.cpp
    io/frame_selection_test.cpp
    io/image_io_test.cpp
    io/image_limits_test.cpp
    io/metaimage_reader_test.cpp
    io/nifti_reader_test.cpp
    io/nrrd_reader_test.cpp
    io/paraview_preset_test.cpp
    io/raw_reader_test.cpp
    io/regression_test.cpp
    io/scene_file_test.cpp
    io/scene_key_round_trip_test.cpp
    io/scene_limits_test.cpp
    io/scene_opacity_scale_test.cpp
    io/scene_override_test.cpp
    io/volume_limits_test.cpp
    io/volume_reader_test.cpp
  LIBS focal::io)
target_include_directories(io_tests PRIVATE ${ITK_INCLUDE_DIRS})
target_link_libraries(io_tests PRIVATE ${ITK_LIBRARIES})
focal_itk_clang_shim(io_tests)
focal_test_module(cpu
  SOURCES
    cpu/back_set_culling_test.cpp
    cpu/dof_slice_distance_test.cpp
    cpu/dof_levels_test.cpp
    cpu/dof_test.cpp
    cpu/exact_slab_test.cpp
    cpu/gradient_field_test.cpp
    cpu/lens_effects_test.cpp
    cpu/occlusion_light_test.cpp
    cpu/occlusion_test.cpp
    cpu/occupancy_grid_test.cpp
    cpu/random_render_property_test.cpp
    cpu/renderer_api_test.cpp
    cpu/simd_frames_test.cpp
    cpu/slab_test.cpp
    cpu/volume_identity_test.cpp
  LIBS focal::backends focal::io
  # the converged-integral cases render at Δ/8, 256²: the MRI's pre-integrated one takes over
  # 300 s under the sanitizers
  TIMEOUT 900)
focal_test_module(animation
  SOURCES
    animation/animation_file_test.cpp
    animation/camera_orbit_test.cpp
    animation/frame_scene_test.cpp
    animation/interpolation_test.cpp
    animation/pixel_focus_test.cpp
    animation/stale_partials_test.cpp
  LIBS focal::animation focal::cpu)
focal_test_module(reference
  SOURCES
    reference/aperture_test.cpp
    reference/cone_occlusion_test.cpp
    reference/lens_test.cpp
    reference/reference_renderer_test.cpp
  LIBS focal::backends focal::io)
if(FOCAL_BUILD_GL)
  focal_test_module(gl
    SOURCES
      gl/content_rows_test.cpp
      gl/egl_context_test.cpp
      gl/gl_exact_slab_test.cpp
      gl/gl_occlusion_test.cpp
      gl/gl_dof_culling_test.cpp
      gl/gl_dof_levels_test.cpp
      gl/gl_dof_slice_distance_test.cpp
      gl/gl_renderer_test.cpp
      gl/gl_vs_cpu_test.cpp
      gl/occupied_tiles_test.cpp
      gl/random_render_property_test.cpp
      gl/shader_validation_test.cpp
      gl/upsample_pass_test.cpp
    LIBS focal::gl focal::cpu focal::io LABELS gpu FOREIGN_LEAKS)
endif()
focal_test_module(cli
  SOURCES
    cli/animate_test.cpp
    cli/bare_volume_test.cpp
    cli/bench_test.cpp
    cli/compare_test.cpp
    cli/error_test.cpp
    cli/info_test.cpp
    cli/key_flags_test.cpp
    cli/render_test.cpp
    cli/shipped_scenes_test.cpp
  LIBS focal::io focal::cli_flags LABELS cli)
add_dependencies(cli_tests focal_app)
# focal animate under mpirun (label mpi; each test skips with a message when mpirun is absent)
focal_test_module(mpi
  SOURCES
    mpi/animate_mpi_test.cpp
  LIBS focal::io LABELS cli mpi FOREIGN_LEAKS)
add_dependencies(mpi_tests focal_app)
if(MPI_CXX_FOUND)
  target_compile_definitions(mpi_tests PRIVATE FOCAL_HAS_MPI=1)
endif()
# the viewer's logic without a window (apps/focal's focal_viewer_logic): no display needed
focal_test_module(viewer_logic
  SOURCES
    viewer/animation_state_test.cpp
    viewer/camera_controller_test.cpp
    viewer/focus_animator_test.cpp
    viewer/frame_playback_test.cpp
    viewer/image_layout_test.cpp
    viewer/interaction_test.cpp
    viewer/keyframes_test.cpp
    viewer/render_schedule_test.cpp
    viewer/script_parse_test.cpp
    viewer/script_runner_test.cpp
  LIBS focal::viewer_logic focal::animation)
# focal view under Xvfb + Mesa: script mode end to end
if(FOCAL_BUILD_VIEWER)
  focal_test_module(viewer
    SOURCES
      viewer/animation_test.cpp
      viewer/bare_volume_test.cpp
      viewer/focus_test.cpp
      viewer/image_test.cpp
      viewer/script_test.cpp
      viewer/time_series_test.cpp
    LIBS focal::io focal::cpu LABELS gpu cli FOREIGN_LEAKS)
  add_dependencies(viewer_tests focal_app)
endif()
# pytest suites of the Python module (label python)
if(TARGET focal_python)
  add_subdirectory(python)
endif()
# The README's "Use", "Animation" and "Python" commands, run as a user of a fresh clone would
# (scripts/checks/check_readme.py; release builds only: they need the Python module)
if(TARGET focal_python AND NOT FOCAL_SANITIZE)
  add_test(NAME readme.commands
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/checks/check_readme.py --build ${PROJECT_BINARY_DIR}
                   --python ${Python_EXECUTABLE})
  set_tests_properties(readme.commands PROPERTIES LABELS "cli,readme" TIMEOUT 900)
  # the check itself: a README with a failing command fails it
  add_test(NAME readme.fails_on_a_failing_command
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/checks/check_readme.py --build ${PROJECT_BINARY_DIR}
                   --python ${Python_EXECUTABLE} --readme ${CMAKE_CURRENT_SOURCE_DIR}/readme/failing_command.md)
  set_tests_properties(readme.fails_on_a_failing_command PROPERTIES LABELS "cli,readme" TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "FAILED \\(exit 2\\).*check_readme: 1 passed, 1 failed")
endif()
