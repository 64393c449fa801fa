# Google Benchmark micro-benchmarks of the kernels (issue: performance).
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(bench_sources)
  add_executable(focal_bench_kernels ${bench_sources})
  target_link_libraries(focal_bench_kernels PRIVATE focal benchmark::benchmark benchmark::benchmark_main)
  focal_set_warnings(focal_bench_kernels)
endif()
