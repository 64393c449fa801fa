# The Python package `focal` (docs/python.md): the extension focal._core (src/, pybind11 over
# the library) and the pure-Python layer (focal/). Both land in ${CMAKE_CURRENT_BINARY_DIR}/focal,
# so PYTHONPATH=build/release/python imports the build tree; `cmake --install` puts the
# package into FOCAL_PYTHON_INSTALL_DIR.
# The bindings, one per line, sorted: adding a file is a visible CMake change.
pybind11_add_module(focal_python MODULE
  src/animation_bindings.cpp
  src/errors.cpp
  src/image_array.cpp
  src/image_bindings.cpp
  src/interrupt.cpp
  src/json_convert.cpp
  src/module.cpp
  src/render_bindings.cpp
  src/scene_bindings.cpp
  src/volume_bindings.cpp)
# the san preset does not build the module (an instrumented extension loads only into a python
# with the sanitizer runtime preloaded); where FOCAL_SANITIZE is set with it, the bindings are
# instrumented like the library linked into them
focal_set_sanitizers(focal_python)
set_target_properties(focal_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY
                                                                ${CMAKE_CURRENT_BINARY_DIR}/focal)
target_link_libraries(focal_python PRIVATE focal::focal)
# focal.__version__ (module.cpp): the project's version, which pyproject.toml repeats
set_source_files_properties(src/module.cpp PROPERTIES COMPILE_DEFINITIONS FOCAL_VERSION="${PROJECT_VERSION}")
focal_set_warnings(focal_python)

# focal-python in the build folder: the interpreter the module was built for, with the build
# tree's package first on PYTHONPATH, so `build/release/focal-python -c "import focal"` works
# whichever python3 comes first on PATH (arguments as python3's: -c, -m IPython, script.py)
set(FOCAL_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR})
configure_file(focal-python.in ${PROJECT_BINARY_DIR}/focal-python @ONLY FILE_PERMISSIONS OWNER_READ OWNER_WRITE
               OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

# the .py files beside the extension, copied again whenever one changes
set(package_sources
  focal/__init__.py
  focal/animation.py
  focal/display.py
  focal/image.py
  focal/render.py
  focal/scene.py
  focal/volume.py)
set(package_copies)
foreach(source ${package_sources})
  get_filename_component(name ${source} NAME)
  set(copy ${CMAKE_CURRENT_BINARY_DIR}/focal/${name})
  add_custom_command(OUTPUT ${copy} COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/${source} ${copy}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${source} COMMENT "focal package: ${name}")
  list(APPEND package_copies ${copy})
endforeach()
add_custom_target(focal_python_package ALL DEPENDS ${package_copies})
add_dependencies(focal_python focal_python_package)

# the interpreter's own folder for packages installed outside its package manager
# (sysconfig's platlib: on Debian /usr/local/lib/python3.X/dist-packages, in a venv its
# site-packages), not Python_SITEARCH, which on Debian is dpkg's /usr/lib/python3/dist-packages
execute_process(COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
set(FOCAL_PYTHON_INSTALL_DIR "${platlib}" CACHE PATH "Where cmake --install puts the focal package")
install(TARGETS focal_python LIBRARY DESTINATION ${FOCAL_PYTHON_INSTALL_DIR}/focal COMPONENT python)
install(FILES ${package_sources} DESTINATION ${FOCAL_PYTHON_INSTALL_DIR}/focal COMPONENT python)
