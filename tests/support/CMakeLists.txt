# focal::testing (focal_testing): the procedural test volumes and scenes that need no
# GoogleTest (make_volume, step_tf, axis_scene; the random property-test scenes; the blob time
# series), shared by the tests (through focal::test_support) and the benchmarks, the way
# OSPRay's ospray_testing is. Its headers are included as "support/<name>.h". Added by the
# top-level CMakeLists.txt whenever the tests or the benchmarks are built.
add_library(focal_testing STATIC
  blob_frames.cpp
  random_scenes.cpp
  test_volumes.cpp)
add_library(focal::testing ALIAS focal_testing)
focal_set_sanitizers(focal_testing)
target_include_directories(focal_testing PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(focal_testing PUBLIC focal::frame)
focal_set_warnings(focal_testing)
