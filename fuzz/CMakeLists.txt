# libFuzzer targets over every input focal parses (docs/robustness.md). Configure with the
# `fuzz` preset: clang, FOCAL_SANITIZE=address,undefined,fuzzer-no-link so the library is
# instrumented too; ITK is the Debian shared build and is not instrumented.
# scripts/fuzz.sh SECONDS builds and runs them on the seeds in corpus/<name>/.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "FOCAL_BUILD_FUZZERS needs clang (cmake --preset fuzz)")
endif()

add_custom_target(fuzzers)

# Debian's ITK 5.2 generated itk_compiler_detection.h for GCC only ("#error Unsupported
# compiler" under clang). A copy that declares clang's C++ features (all those of the GCC
# table: clang 14 in C++20 has every one) is force-included first; its include guard then
# skips the original. Only this build sees it.
find_file(FOCAL_ITK_DETECTION_HEADER itk_compiler_detection.h PATHS ${ITK_INCLUDE_DIRS} NO_DEFAULT_PATH)
get_filename_component(itk_include_dir ${FOCAL_ITK_DETECTION_HEADER} DIRECTORY)
file(READ ${FOCAL_ITK_DETECTION_HEADER} itk_detection)
file(STRINGS ${itk_include_dir}/compilers/ITK_COMPILER_INFO_GNU_CXX.h itk_features REGEX "define ITK_COMPILER_CXX_[A-Z_]+ 1")
list(TRANSFORM itk_features REPLACE ".*define (ITK_COMPILER_CXX_[A-Z_]+) 1.*" "#    define \\1 1")
list(REMOVE_DUPLICATES itk_features)
list(JOIN itk_features "\n" itk_features)
string(REPLACE "#    error Unsupported compiler" "${itk_features}" itk_detection "${itk_detection}")
set(itk_shim ${CMAKE_CURRENT_BINARY_DIR}/itk_clang/itk_compiler_detection.h)
file(CONFIGURE OUTPUT ${itk_shim} CONTENT "${itk_detection}" @ONLY)
target_compile_options(focal_io PRIVATE "SHELL:-include ${itk_shim}")

# The volume harness is compiled once (its ITK headers are slow) and linked per format.
add_library(focal_volume_fuzzer OBJECT volume_fuzzer.cpp)
target_link_libraries(focal_volume_fuzzer PRIVATE focal_io)
# tests/support/gzip_bytes.h: the gzip writer the reader tests use too
target_include_directories(focal_volume_fuzzer PRIVATE ${ITK_INCLUDE_DIRS} ${PROJECT_SOURCE_DIR}/tests)
target_compile_options(focal_volume_fuzzer PRIVATE "SHELL:-include ${itk_shim}")
focal_set_warnings(focal_volume_fuzzer)

# focal_fuzzer(<name> <sources or objects>): builds fuzz_<name>, the name of corpus/<name>/.
function(focal_fuzzer name)
  set(target fuzz_${name})
  add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE focal_io)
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
target_link_libraries(fuzz_animation PRIVATE focal_animation)
target_compile_definitions(fuzz_animation PRIVATE FOCAL_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
