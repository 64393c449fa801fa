# FOCAL_SANITIZE=address,undefined adds the sanitizers to every target of the build.
set(FOCAL_SANITIZE "" CACHE STRING "Comma-separated sanitizers (e.g. address,undefined)")
if(FOCAL_SANITIZE)
  add_compile_options(-fsanitize=${FOCAL_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${FOCAL_SANITIZE})
endif()
