# The focal library, split by module so each can be built and tested on its own.
# One concept per file, one directory per pipeline stage. focal_module(<name> SOURCES ... DEPS ...)
# makes the static library <name> and its alias focal::<name without focal_>; the sources are
# listed one per line, sorted, so adding a file is a visible CMake change.
function(focal_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "focal_module(${name}): no SOURCES")
  endif()
  add_library(${name} STATIC ${ARG_SOURCES})
  string(REGEX REPLACE "^focal_" "" alias ${name})
  add_library(focal::${alias} ALIAS ${name})
  focal_set_sanitizers(${name})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
  focal_set_warnings(${name})
endfunction()

# The pipeline's stages as layers, each linking only the ones below it, so an upward include
# fails to link: core (errors, threads, images, SIMD) ← volume (volume model, TFs, derived
# grids) and camera ← scene (the settings and their key table) ← frame (the frame
# description, sample shading, slicing, the renderer interface) ← kernels (SIMD) ← backends;
# volume ← volume_io (volume and image files); scene, volume_io ← io (scene files).
focal_module(focal_core
  SOURCES
    core/error.cpp
    core/image.cpp
    core/parallel.cpp
    core/progress.cpp
  DEPS glm::glm TBB::tbb fmt::fmt)
focal_module(focal_volume
  SOURCES
    volume/gradient_field.cpp
    volume/histogram.cpp
    volume/occupancy_grid.cpp
    volume/procedural.cpp
    volume/preintegrated_tf.cpp
    volume/transfer_function.cpp
    volume/volume.cpp
    volume/voxel_buffer.cpp
  DEPS focal::core)
focal_module(focal_camera
  SOURCES
    camera/camera.cpp
  DEPS focal::core)
# the settings model: Scene and its sections, and the table of scene keys
focal_module(focal_scene
  SOURCES
    scene/builtin_scene_keys.cpp
    scene/scene.cpp
    scene/scene_key.cpp
    scene/scene_keys.cpp
  DEPS focal::volume focal::camera)
focal_module(focal_frame
  SOURCES
    frame/chromatic.cpp
    frame/circle_of_confusion.cpp
    frame/demo_scene.cpp
    frame/focal_plane.cpp
    frame/frame_setup.cpp
    frame/lens.cpp
    frame/metrics.cpp
    frame/occlusion_cone.cpp
    frame/occlusion_planes.cpp
    frame/pick_focus.cpp
    frame/post_process.cpp
    frame/renderer.cpp
    frame/segment_lengths.cpp
    frame/slicing.cpp
    frame/tilted_filters.cpp
    frame/volume_scene.cpp
  DEPS focal::scene)
# the SIMD kernels (Highway: shading a run of samples, the grid blurs; the run-time switch and
# target, simd.h) and the back-set culling that shades through them; the one target that
# links Highway, and only the backends link it, so the readers (and the fuzz
# targets, which link only io) compile no kernel code
focal_module(focal_kernels
  SOURCES
    kernels/back_set_culling.cpp
    kernels/blur_taps.cpp
    kernels/grid_blur.cpp
    kernels/occlusion_attenuate.cpp
    kernels/occlusion_gather.cpp
    kernels/shade_span.cpp
    kernels/simd.cpp
    kernels/upsample.cpp
  DEPS focal::frame hwy::hwy)
# SIMD kernels are compiled for SSE4, AVX2 and AVX-512 (plus Highway's portable fallback);
# SSSE3 and AVX3_DL would only lengthen the build (no float instructions they add are used)
target_compile_definitions(focal_kernels PUBLIC "HWY_DISABLED_TARGETS=(HWY_SSSE3|HWY_AVX3_DL)")
# FOCAL_SIMD_STATIC_ONLY (the asan preset): the kernels for Highway's static target alone, no
# run-time dispatch (HWY_COMPILE_ONLY_STATIC), so the sanitizer build compiles
# kernels/shade_span.cpp once instead of once per target (docs/robustness.md). With GCC
# 12.2 and the default x86-64 flags the static target is HWY_SCALAR: the sanitizers then see
# the kernels' one-lane instance, not the wider vectors' loads and stores.
option(FOCAL_SIMD_STATIC_ONLY "Compile the SIMD kernels for the baseline target only" OFF)
if(FOCAL_SIMD_STATIC_ONLY)
  # PUBLIC: every file that includes Highway must agree on the targets
  target_compile_definitions(focal_kernels PUBLIC HWY_COMPILE_ONLY_STATIC=1)
endif()


# volume readers (ITK ImageIO, GDCM, raw) and image files (libpng, OpenEXR): below the
# scene, so reading a NIfTI links no settings, shading or kernel code
focal_module(focal_volume_io
  SOURCES
    io/dicom_reader.cpp
    io/dicom_vr.cpp
    io/dicom_walk.cpp
    io/dicom_walk_tags.cpp
    io/image_io.cpp
    io/itk_image_io.cpp
    io/memory_limits.cpp
    io/metaimage_header.cpp
    io/metaimage_reader.cpp
    io/nifti_header.cpp
    io/nifti_reader.cpp
    io/nrrd_header.cpp
    io/nrrd_reader.cpp
    io/raw_reader.cpp
    io/raw_stream.cpp
    io/volume_formats.cpp
    io/volume_reader.cpp
  DEPS focal::volume ${ITK_LIBRARIES} PNG::PNG OpenEXR::OpenEXR ZLIB::ZLIB BZip2::BZip2 gdcmDICT gdcmDSED)
target_include_directories(focal_volume_io PRIVATE ${ITK_INCLUDE_DIRS})
focal_itk_clang_shim(focal_volume_io)

# scene files (JSON, through the key table) and ParaView presets, above the scene; links the
# readers too, so focal::io is every file format
focal_module(focal_io
  SOURCES
    io/json_document.cpp
    io/json_fields.cpp
    io/json_scene_reader.cpp
    io/json_scene_writer.cpp
    io/paraview_preset.cpp
    io/scene_file.cpp
    io/scene_volume.cpp
  DEPS focal::volume_io focal::scene nlohmann_json::nlohmann_json)

# the CPU slice renderer; the thin-lens reference
focal_module(focal_cpu
  SOURCES
    backends/cpu/cpu_renderer.cpp
    backends/cpu/occlusion_field.cpp
    backends/cpu/slice_compositor.cpp
    backends/cpu/tilted_compositor.cpp
  DEPS focal::kernels)
focal_module(focal_reference
  SOURCES
    backends/reference/adaptive_sampling.cpp
    backends/reference/cone_occlusion.cpp
    backends/reference/lens_tracer.cpp
    backends/reference/reference_renderer.cpp
  DEPS focal::kernels)

set(backend_deps focal::cpu focal::reference)
if(FOCAL_BUILD_GL)
  focal_module(focal_gl
    SOURCES
      backends/gl/blur_regions.cpp
      backends/gl/content_rows.cpp
      backends/gl/culled_tiles.cpp
      backends/gl/egl_context.cpp
      backends/gl/frame_plan.cpp
      backends/gl/frame_uniforms.cpp
      backends/gl/geometry_batch.cpp
      backends/gl/gl_check.cpp
      backends/gl/gl_context.cpp
      backends/gl/gl_renderer.cpp
      backends/gl/occlusion_layers.cpp
      backends/gl/occupied_tiles.cpp
      backends/gl/render_targets.cpp
      backends/gl/shader_program.cpp
      backends/gl/shader_programs.cpp
      backends/gl/tf_texture.cpp
      backends/gl/upsample_pass.cpp
      backends/gl/volume_textures.cpp
    DEPS focal::kernels PkgConfig::EPOXY OpenGL::EGL)
  # the shaders, embedded as focal::gl::shaders::<name>_<ext>(); shader_shared.h is embedded
  # too: the loader inserts it after each #version line
  focal_embed_files(TARGET focal_gl NAMESPACE focal::gl::shaders
    FILES
      backends/gl/shaders/blur_x.frag
      backends/gl/shaders/combine.frag
      backends/gl/shaders/copy.frag
      backends/gl/shaders/gradient.frag
      backends/gl/shaders/occlusion.frag
      backends/gl/shaders/occlusion_sweep.frag
      backends/gl/shaders/quad.vert
      backends/gl/shaders/rects.vert
      backends/gl/shaders/saturated.frag
      backends/gl/shaders/slice.frag
      backends/gl/shaders/upsample.frag
      backends/gl/shader_shared.h)
  target_compile_definitions(focal_gl PUBLIC FOCAL_HAS_GL=1)
  list(APPEND backend_deps focal::gl)
endif()

# make_renderer(): the one factory over the backends
focal_module(focal_backends
  SOURCES
    backends/make_renderer.cpp
  DEPS ${backend_deps})

# animation: keyframed scenes over time, focus pulls, video through the ffmpeg program
focal_module(focal_animation
  SOURCES
    animation/animation_file.cpp
    animation/camera_orbit.cpp
    animation/frame_output.cpp
    animation/frame_renderer.cpp
    animation/frame_scene.cpp
    animation/image_sequence.cpp
    animation/interpolation.cpp
    animation/stale_partials.cpp
    animation/video_encoder.cpp
  DEPS focal::io focal::backends)

# the whole library: focal::focal
add_library(focal INTERFACE)
add_library(focal::focal ALIAS focal)
target_link_libraries(focal INTERFACE focal::backends focal::io focal::animation)
