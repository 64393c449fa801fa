# FOCAL_SANITIZE=address,undefined: the sanitizers, applied per target by focal_set_sanitizers,
# the way focal_set_warnings applies the warnings. Only the project's own targets get them
# (the library modules, tests, apps, benchmarks, fuzzers, the Python module); the third-party
# code comes prebuilt and is not compiled by us.
set(FOCAL_SANITIZE "" CACHE STRING "Comma-separated sanitizers (e.g. address,undefined)")

# focal_set_sanitizers(target): FOCAL_SANITIZE's compile and link flags on target (nothing
# when FOCAL_SANITIZE is empty). Call it right after add_library / add_executable, before any
# other target_compile_options, so the flags keep their place at the head of the options.
function(focal_set_sanitizers target)
  set_property(TARGET ${target} PROPERTY FOCAL_SANITIZED TRUE)
  if(NOT FOCAL_SANITIZE)
    return()
  endif()
  target_compile_options(${target} PRIVATE -fsanitize=${FOCAL_SANITIZE} -fno-omit-frame-pointer
                                           -fno-sanitize-recover=undefined)
  get_target_property(type ${target} TYPE)
  if(type MATCHES "^(EXECUTABLE|SHARED_LIBRARY|MODULE_LIBRARY)$")
    target_link_options(${target} PRIVATE -fsanitize=${FOCAL_SANITIZE})
  endif()
endfunction()

# focal_check_sanitized(): fails the configure when a target the project compiles was not
# given focal_set_sanitizers (a new target that would build without the sanitizers in the
# san tree). Called once at the end of the top-level CMakeLists.txt.
function(focal_check_sanitized)
  set(missing)
  set(dirs ${PROJECT_SOURCE_DIR})
  while(dirs)
    list(POP_FRONT dirs dir)
    get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
    list(APPEND dirs ${subdirs})
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(target ${targets})
      get_target_property(type ${target} TYPE)
      get_target_property(sanitized ${target} FOCAL_SANITIZED)
      if(type MATCHES "^(EXECUTABLE|STATIC_LIBRARY|SHARED_LIBRARY|MODULE_LIBRARY|OBJECT_LIBRARY)$"
         AND NOT sanitized)
        list(APPEND missing ${target})
      endif()
    endforeach()
  endwhile()
  if(missing)
    list(JOIN missing ", " missing)
    message(FATAL_ERROR "focal: targets without focal_set_sanitizers(): ${missing}")
  endif()
endfunction()
