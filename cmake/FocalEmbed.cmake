# focal_embed_files(TARGET target NAMESPACE ns FILES f1 f2 ...)
# Embeds text files (shaders) into the binary at build time. Each file becomes
# `std::string_view ns::<stem>_<ext>()` declared in <target>_embedded.h. Relative paths are
# taken from the calling CMakeLists.txt's folder.
function(focal_embed_files)
  cmake_parse_arguments(ARG "" "TARGET;NAMESPACE" "FILES" ${ARGN})
  set(files)
  foreach(f ${ARG_FILES})
    cmake_path(ABSOLUTE_PATH f BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    list(APPEND files ${f})
  endforeach()
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/embedded)
  set(header ${out_dir}/${ARG_TARGET}_embedded.h)
  set(source ${out_dir}/${ARG_TARGET}_embedded.cpp)
  add_custom_command(
    OUTPUT ${header} ${source}
    COMMAND ${CMAKE_COMMAND} -DHEADER=${header} -DSOURCE=${source} -DNAMESPACE=${ARG_NAMESPACE}
            "-DFILES=${files}" -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/embed_files.cmake
    DEPENDS ${files} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/embed_files.cmake
    COMMENT "Embedding ${ARG_TARGET} files"
    VERBATIM)
  target_sources(${ARG_TARGET} PRIVATE ${source} ${header})
  target_include_directories(${ARG_TARGET} PUBLIC ${out_dir})
endfunction()
set(CMAKE_CURRENT_FUNCTION_LIST_DIR ${CMAKE_CURRENT_LIST_DIR})
