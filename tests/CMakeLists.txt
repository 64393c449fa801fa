# One test executable per module; every TEST is its own CTest entry (gtest_discover_tests).
file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(focal_test_support STATIC ${support_sources})
target_include_directories(focal_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(focal_test_support PUBLIC focal_render GTest::gtest)
target_compile_definitions(focal_test_support PUBLIC
  FOCAL_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  FOCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FOCAL_BINARY="$<TARGET_FILE:focal_app>")
focal_set_warnings(focal_test_support)

# focal_test_module(<dir> LIBS <libs...> [LABELS <labels...>] [TIMEOUT s] [FOREIGN_LEAKS])
# FOREIGN_LEAKS: the tests create OpenGL contexts or run mpirun. Under AddressSanitizer they
# run without leak detection: Mesa's llvmpipe leaks 112 bytes in 2 allocations per process
# from a driver it unloads at exit, and OpenMPI leaks from the components it loads (its op
# selection, and blocks of modules it has unloaded), which LeakSanitizer can neither
# symbolize nor suppress (every other ASan/UBSan check stays on; docs/robustness.md
# "Sanitizers in CI").
function(focal_test_module dir)
  cmake_parse_arguments(ARG "FOREIGN_LEAKS" "TIMEOUT" "LIBS;LABELS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  set(target ${dir}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE focal_test_support ${ARG_LIBS} GTest::gtest_main)
  focal_set_warnings(${target})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  # gtest_discover_tests flattens a list-valued property, so the labels travel as one
  # comma-joined label; `ctest -L` takes a regular expression, so `-L gpu` still selects it
  string(JOIN "," labels ${dir} ${ARG_LABELS})
  set(environment "")
  if(ARG_FOREIGN_LEAKS AND FOCAL_SANITIZE MATCHES "address")
    set(environment ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  endif()
  gtest_discover_tests(${target} TEST_PREFIX "${dir}." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "${labels}" TIMEOUT ${ARG_TIMEOUT} ${environment}
                       WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

focal_test_module(core LIBS focal_core)
focal_test_module(volume LIBS focal_volume)
focal_test_module(camera LIBS focal_camera)
focal_test_module(render LIBS focal_render)
focal_test_module(kernels LIBS focal_kernels)
focal_test_module(io LIBS focal_io)
if(TARGET io_tests)
  target_include_directories(io_tests PRIVATE ${ITK_INCLUDE_DIRS})
  target_link_libraries(io_tests PRIVATE ${ITK_LIBRARIES})
  focal_itk_clang_shim(io_tests)
endif()
focal_test_module(cpu LIBS focal_backends)
focal_test_module(animation LIBS focal_animation focal_cpu)
focal_test_module(reference LIBS focal_backends focal_io)
if(FOCAL_BUILD_GL)
  focal_test_module(gl LIBS focal_gl focal_cpu focal_io LABELS gpu FOREIGN_LEAKS)
endif()
focal_test_module(cli LIBS focal_io LABELS cli)
if(TARGET cli_tests)
  add_dependencies(cli_tests focal_app)
endif()
# focal animate under mpirun (label mpi; each test skips with a message when mpirun is absent)
focal_test_module(mpi LIBS focal_io LABELS cli mpi FOREIGN_LEAKS)
if(TARGET mpi_tests)
  add_dependencies(mpi_tests focal_app)
  if(MPI_CXX_FOUND)
    target_compile_definitions(mpi_tests PRIVATE FOCAL_HAS_MPI=1)
  endif()
endif()
# focal view under Xvfb + Mesa: script mode end to end
if(FOCAL_BUILD_VIEWER)
  focal_test_module(viewer LIBS focal_io focal_cpu LABELS gpu cli FOREIGN_LEAKS)
  if(TARGET viewer_tests)
    add_dependencies(viewer_tests focal_app)
  endif()
endif()
# pytest suites of the Python module (label python)
if(TARGET focal_python)
  add_subdirectory(python)
endif()
# The README's "Use", "Animation" and "Python" commands, run as a user of a fresh clone would
# (scripts/check_readme.py; release builds only: they need the Python module)
if(TARGET focal_python AND NOT FOCAL_SANITIZE)
  add_test(NAME readme.commands
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_readme.py --build ${PROJECT_BINARY_DIR}
                   --python ${Python_EXECUTABLE})
  set_tests_properties(readme.commands PROPERTIES LABELS "cli,readme" TIMEOUT 900)
  # the check itself: a README with a failing command fails it
  add_test(NAME readme.fails_on_a_failing_command
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_readme.py --build ${PROJECT_BINARY_DIR}
                   --python ${Python_EXECUTABLE} --readme ${CMAKE_CURRENT_SOURCE_DIR}/readme/failing_command.md)
  set_tests_properties(readme.fails_on_a_failing_command PROPERTIES LABELS "cli,readme" TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "FAILED \\(exit 2\\).*check_readme: 1 passed, 1 failed")
endif()
