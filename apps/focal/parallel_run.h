#pragma once
// The MPI session of a frame-parallel run (`mpirun -n 4 focal animate …`). Without MPI in
// the build, or when focal is not started by mpirun, it is one process of rank 0 and size 1,
// and MPI is never initialised.
namespace focal::app {

class ParallelRun {
public:
  /// Initialises MPI when built with it and started by mpirun (OMPI_COMM_WORLD_SIZE,
  /// PMI_SIZE or PMIX_RANK in the environment). A build without MPI started by mpirun with
  /// several ranks throws std::runtime_error rather than render every frame on each.
  ParallelRun();
  ParallelRun(const ParallelRun&) = delete;
  ParallelRun& operator=(const ParallelRun&) = delete;
  /// Finalises MPI, except while an exception unwinds: then main() reports the error and
  /// abort_parallel_run() stops every rank.
  ~ParallelRun();

  int rank() const { return m_rank; }
  int size() const { return m_size; }

private:
  int m_rank = 0, m_size = 1;
  bool m_initialised = false;
};

/// Called by main() after printing an error: when a parallel run is active (MPI initialised),
/// aborts all of them with `exit_code` (MPI_Abort) so no rank waits for a failed one.
void abort_parallel_run(int exit_code);

} // namespace focal::app
