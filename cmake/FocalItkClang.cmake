# focal_itk_clang_shim(target...): lets clang compile the targets that include ITK's headers.
# Debian's ITK 5.2 generated itk_compiler_detection.h for GCC only ("#error Unsupported
# compiler" under clang). A copy that declares clang's C++ features (all those of the GCC
# table: clang 14 in C++20 has every one) is force-included first; its include guard then
# skips the original. With GCC this does nothing.
function(focal_itk_clang_shim)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    return()
  endif()
  set(shim ${PROJECT_BINARY_DIR}/itk_clang/itk_compiler_detection.h)
  if(NOT EXISTS ${shim})
    find_file(FOCAL_ITK_DETECTION_HEADER itk_compiler_detection.h PATHS ${ITK_INCLUDE_DIRS} NO_DEFAULT_PATH)
    get_filename_component(itk_include_dir ${FOCAL_ITK_DETECTION_HEADER} DIRECTORY)
    file(READ ${FOCAL_ITK_DETECTION_HEADER} itk_detection)
    file(STRINGS ${itk_include_dir}/compilers/ITK_COMPILER_INFO_GNU_CXX.h itk_features
         REGEX "define ITK_COMPILER_CXX_[A-Z_]+ 1")
    list(TRANSFORM itk_features REPLACE ".*define (ITK_COMPILER_CXX_[A-Z_]+) 1.*" "#    define \\1 1")
    list(REMOVE_DUPLICATES itk_features)
    list(JOIN itk_features "\n" itk_features)
    string(REPLACE "#    error Unsupported compiler" "${itk_features}" itk_detection "${itk_detection}")
    file(CONFIGURE OUTPUT ${shim} CONTENT "${itk_detection}" @ONLY)
  endif()
  foreach(target ${ARGN})
    target_compile_options(${target} PRIVATE "SHELL:-include ${shim}")
  endforeach()
endfunction()
