# pytest suites of the Python module: one CTest entry per test function (label `python`; the
# cases of a parametrised test run in its entry), against the build tree's package
# (PYTHONPATH), the focal command beside it and the focal-python launcher. The test files are
# listed one per line, sorted (a new file is a visible CMake change); their test functions are
# found by their `def test_` lines, so a new test function needs no CMake change.
set(python_tests
  test_animation.py
  test_display.py
  test_image.py
  test_package.py
  test_render.py
  test_scene.py
  test_tutorial.py
  test_volume.py
  test_volume_scene.py)
list(TRANSFORM python_tests PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${python_tests})
foreach(test_file ${python_tests})
  get_filename_component(module ${test_file} NAME_WE)
  file(STRINGS ${test_file} definitions REGEX "^def test_[A-Za-z0-9_]+\\(")
  foreach(definition ${definitions})
    string(REGEX REPLACE "^def (test_[A-Za-z0-9_]+)\\(.*" "\\1" name "${definition}")
    add_test(NAME python.${module}.${name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}::${name}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(python.${module}.${name} PROPERTIES LABELS python TIMEOUT 300 ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;FOCAL_BINARY=$<TARGET_FILE:focal_app>;FOCAL_SOURCE_DIR=${PROJECT_SOURCE_DIR};FOCAL_PYTHON=${PROJECT_BINARY_DIR}/focal-python;MPLBACKEND=Agg")
  endforeach()
endforeach()
