# libFuzzer targets over every input focal parses (docs/robustness.md). Configure with the
# `san` preset: clang, FOCAL_SANITIZE=address,undefined,fuzzer-no-link so the library is
# instrumented too; ITK is the Debian shared build and is not instrumented. They link io (and
# what it links) only: no kernels, no backends.
# scripts/checks/fuzz.sh SECONDS builds and runs them on the seeds in corpus/<name>/.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "FOCAL_BUILD_FUZZERS needs clang (cmake --preset san)")
endif()

add_custom_target(fuzzers)

# The volume harness is compiled once (its ITK headers are slow) and linked per format.
add_library(focal_volume_fuzzer OBJECT volume_fuzzer.cpp)
focal_set_sanitizers(focal_volume_fuzzer)
target_link_libraries(focal_volume_fuzzer PRIVATE focal::volume_io)
# tests/support/gzip_bytes.h: the gzip writer the reader tests use too
target_include_directories(focal_volume_fuzzer PRIVATE ${ITK_INCLUDE_DIRS} ${PROJECT_SOURCE_DIR}/tests)
focal_itk_clang_shim(focal_volume_fuzzer)
focal_set_warnings(focal_volume_fuzzer)

# focal_fuzzer(<name> <sources or objects>): builds fuzz_<name>, the name of corpus/<name>/.
function(focal_fuzzer name)
  set(target fuzz_${name})
  add_executable(${target} ${ARGN})
  focal_set_sanitizers(${target})
  target_link_libraries(${target} PRIVATE focal::io)
  target_include_directories(${target} PRIVATE ${ITK_INCLUDE_DIRS})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  focal_set_warnings(${target})
  add_dependencies(fuzzers ${target})
endfunction()

# One target per volume format entry point; the executable's name selects the format.
foreach(format nrrd nhdr nifti nifti_gz metaimage raw dicom)
  focal_fuzzer(${format} $<TARGET_OBJECTS:focal_volume_fuzzer>)
endforeach()
focal_fuzzer(scene scene_fuzzer.cpp)
focal_fuzzer(paraview_preset paraview_preset_fuzzer.cpp)
# animation files: the parser and resolve_animation (focal_animation over focal_io, no backends)
focal_fuzzer(animation animation_fuzzer.cpp)
target_link_libraries(fuzz_animation PRIVATE focal::animation)
target_compile_definitions(fuzz_animation PRIVATE FOCAL_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
