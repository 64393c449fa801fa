# Google Benchmark micro-benchmarks of the kernels (docs/performance.md), one file per area:
#   sampling_bench.cpp   trilinear value / central-difference gradient / precomputed gradient
#   shading_bench.cpp    SampleShader::shade: 1D / 2D TF x emission-absorption / Phong
#   blur_bench.cpp       one separable DOF filter pass (blur_row_x + blur_at_y), 512x512
#   composite_bench.cpp  composite_no_dof / composite_dof on a small frame, 1 vs 2 threads
#   gather_bench.cpp     one vector gather (the shading kernel's building block), per SIMD target
#   occlusion_bench.cpp  the occlusion factor on a row of samples: SIMD, scalar, per-sample bilinear
# (listed in focal_bench_kernels below). Every benchmark reports items per second (samples or pixels). Run:
#   build/bench/bench/focal_bench_kernels --benchmark_filter=Blur --benchmark_repetitions=3
add_executable(focal_bench_kernels
  blur_bench.cpp
  composite_bench.cpp
  gather_bench.cpp
  occlusion_bench.cpp
  sampling_bench.cpp
  shading_bench.cpp)
focal_set_sanitizers(focal_bench_kernels)
# tests/ for the procedural volumes of focal::testing ("support/test_volumes.h": make_volume,
# step_tf, axis_scene; the library adds it too, this keeps it first); the project root:
# gather_bench.cpp re-includes itself per SIMD target (Highway)
target_include_directories(focal_bench_kernels PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR})
target_link_libraries(focal_bench_kernels PRIVATE focal::testing focal::focal benchmark::benchmark
                                                  benchmark::benchmark_main)
focal_set_warnings(focal_bench_kernels)

# Workload tools (bench/workloads/, used by scripts/bench/bench_workloads.sh and bench/vtk/run.sh):
#   focal_resample  a volume (any format focal reads) resampled xN per axis to NRRD + raw
#   focal_make_rm   the synthetic Richtmyer-Meshkov-like 1024x1024x384 uint8 raw volume
add_executable(focal_resample workloads/resample.cpp)
focal_set_sanitizers(focal_resample)
target_link_libraries(focal_resample PRIVATE focal::focal)
focal_set_warnings(focal_resample)
add_executable(focal_make_rm workloads/make_rm.cpp)
focal_set_sanitizers(focal_make_rm)
target_link_libraries(focal_make_rm PRIVATE focal::core)
focal_set_warnings(focal_make_rm)

# The MPI buffer hand-off measurement of docs/distributed.md (mpirun -n 3 focal_mpi_handoff)
if(MPI_CXX_FOUND)
  add_executable(focal_mpi_handoff mpi/handoff.cpp)
  focal_set_sanitizers(focal_mpi_handoff)
  target_link_libraries(focal_mpi_handoff PRIVATE MPI::MPI_CXX)
  focal_set_warnings(focal_mpi_handoff)
endif()
