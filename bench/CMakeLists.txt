# Google Benchmark micro-benchmarks of the kernels (docs/performance.md), one file per area:
#   sampling_bench.cpp   trilinear value / central-difference gradient / precomputed gradient
#   shading_bench.cpp    SampleShader::shade: 1D / 2D TF x emission-absorption / Phong
#   blur_bench.cpp       one separable DOF filter pass (blur_row_x + blur_at_y), 512x512
#   composite_bench.cpp  composite_no_dof / composite_dof on a small frame, 1 vs 2 threads
#   gather_bench.cpp     one vector gather (the shading kernel's building block), per SIMD target
# Every benchmark reports items per second (samples or pixels). Run:
#   build/bench/bench/focal_bench_kernels --benchmark_filter=Blur --benchmark_repetitions=3
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(bench_sources)
  # The procedural volumes of tests/support (make_volume, step_tf, axis_scene) are compiled
  # in directly: test_volumes.cpp needs only focal_render, and focal_test_support (GTest) exists
  # only when FOCAL_BUILD_TESTS is ON.
  add_executable(focal_bench_kernels ${bench_sources} ${PROJECT_SOURCE_DIR}/tests/support/test_volumes.cpp)
  # the project root too: gather_bench.cpp re-includes itself per SIMD target (Highway)
  target_include_directories(focal_bench_kernels PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR})
  target_link_libraries(focal_bench_kernels PRIVATE focal benchmark::benchmark benchmark::benchmark_main)
  focal_set_warnings(focal_bench_kernels)
endif()

# Workload tools (bench/workloads/, used by scripts/bench_workloads.sh and bench/vtk/run.sh):
#   focal_resample  a volume (any format focal reads) resampled xN per axis to NRRD + raw
#   focal_make_rm   the synthetic Richtmyer-Meshkov-like 1024x1024x384 uint8 raw volume
add_executable(focal_resample ${CMAKE_CURRENT_SOURCE_DIR}/workloads/resample.cpp)
target_link_libraries(focal_resample PRIVATE focal)
focal_set_warnings(focal_resample)
add_executable(focal_make_rm ${CMAKE_CURRENT_SOURCE_DIR}/workloads/make_rm.cpp)
target_link_libraries(focal_make_rm PRIVATE focal_core)
focal_set_warnings(focal_make_rm)

# The MPI buffer hand-off measurement of docs/distributed.md (mpirun -n 3 focal_mpi_handoff)
if(MPI_CXX_FOUND)
  add_executable(focal_mpi_handoff ${CMAKE_CURRENT_SOURCE_DIR}/mpi/handoff.cpp)
  target_link_libraries(focal_mpi_handoff PRIVATE MPI::MPI_CXX)
  focal_set_warnings(focal_mpi_handoff)
endif()
