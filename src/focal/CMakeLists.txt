# The focal library, split by module so each can be built and tested on its own.
# Sources are listed by directory: one concept per file, one directory per pipeline stage.
function(focal_module name)
  cmake_parse_arguments(ARG "" "" "DIRS;DEPS" ${ARGN})
  set(sources)
  foreach(dir ${ARG_DIRS})
    file(GLOB dir_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
    list(APPEND sources ${dir_sources})
  endforeach()
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
  focal_set_warnings(${name})
endfunction()

# The pipeline's stages as layers, each linking only the ones below it, so an upward include
# fails to link: core (errors, threads, images, SIMD) ← volume (volume model, TFs, derived
# grids) and camera ← render (the frame description, sample shading, slicing, the renderer
# interface) ← kernels (SIMD) ← backends; render ← io.
focal_module(focal_core DIRS core DEPS glm::glm TBB::tbb fmt::fmt hwy::hwy)
focal_module(focal_volume DIRS volume DEPS focal_core)
focal_module(focal_camera DIRS camera DEPS focal_core)
focal_module(focal_render DIRS render DEPS focal_volume focal_camera)
# SIMD kernels are compiled for SSE4, AVX2 and AVX-512 (plus Highway's portable fallback);
# SSSE3 and AVX3_DL would only lengthen the build (no float instructions they add are used)
target_compile_definitions(focal_core PUBLIC "HWY_DISABLED_TARGETS=(HWY_SSSE3|HWY_AVX3_DL)")
# FOCAL_SIMD_STATIC_ONLY (the asan preset): the kernels for Highway's static target alone, no
# run-time dispatch (HWY_COMPILE_ONLY_STATIC), so the sanitizer build compiles
# kernels/shade_span.cpp once instead of once per target (docs/robustness.md). With GCC
# 12.2 and the default x86-64 flags the static target is HWY_SCALAR: the sanitizers then see
# the kernels' one-lane instance, not the wider vectors' loads and stores.
option(FOCAL_SIMD_STATIC_ONLY "Compile the SIMD kernels for the baseline target only" OFF)
if(FOCAL_SIMD_STATIC_ONLY)
  # PUBLIC: every file that includes Highway must agree on the targets
  target_compile_definitions(focal_core PUBLIC HWY_COMPILE_ONLY_STATIC=1)
endif()

# the SIMD kernels (Highway: shading a run of samples, the grid blurs) and the back-set culling
# that shades through them; only the backends link them, so the readers (and the fuzz
# targets, which link only io) compile no kernel code
focal_module(focal_kernels DIRS kernels DEPS focal_render)

# readers and writers: volumes (ITK ImageIO), images (libpng, OpenEXR), scene files (JSON)
focal_module(focal_io DIRS io DEPS focal_render ${ITK_LIBRARIES} PNG::PNG OpenEXR::OpenEXR
             nlohmann_json::nlohmann_json ZLIB::ZLIB BZip2::BZip2 gdcmDICT gdcmDSED)
target_include_directories(focal_io PRIVATE ${ITK_INCLUDE_DIRS})
focal_itk_clang_shim(focal_io)

# the CPU slice renderer; the thin-lens reference
focal_module(focal_cpu DIRS backends/cpu DEPS focal_kernels)
focal_module(focal_reference DIRS backends/reference DEPS focal_kernels)

set(backend_deps focal_cpu focal_reference)
if(FOCAL_BUILD_GL)
  focal_module(focal_gl DIRS backends/gl DEPS focal_kernels PkgConfig::EPOXY OpenGL::EGL)
  file(GLOB shaders CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/backends/gl/shaders/*.vert
       ${CMAKE_CURRENT_SOURCE_DIR}/backends/gl/shaders/*.frag)
  if(shaders)
    # shader_shared.h is embedded too: the loader inserts it after each #version line
    focal_embed_files(TARGET focal_gl NAMESPACE focal::gl::shaders FILES ${shaders}
                      ${CMAKE_CURRENT_SOURCE_DIR}/backends/gl/shader_shared.h)
  endif()
  target_compile_definitions(focal_gl PUBLIC FOCAL_HAS_GL=1)
  list(APPEND backend_deps focal_gl)
endif()

# make_renderer(): the one factory over the backends
focal_module(focal_backends DIRS backends DEPS ${backend_deps})

# animation: keyframed scenes over time, focus pulls, video through the ffmpeg program
focal_module(focal_animation DIRS animation DEPS focal_io)

add_library(focal INTERFACE)
target_link_libraries(focal INTERFACE focal_backends focal_io focal_animation)
