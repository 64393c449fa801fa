#include "parallel_run.h"

#include <cstdlib>
#include <exception>

#ifdef FOCAL_HAS_MPI
#include <mpi.h>
#endif

namespace focal::app {

namespace {
bool g_active = false; // MPI initialised and not yet finalised

bool started_by_mpirun() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(name)) return true;
  return false;
}
} // namespace

bool built_with_mpi() {
#ifdef FOCAL_HAS_MPI
  return true;
#else
  return false;
#endif
}

ParallelRun::ParallelRun() {
#ifdef FOCAL_HAS_MPI
  if (!started_by_mpirun()) return;
  MPI_Init(nullptr, nullptr);
  m_initialised = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &m_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &m_size);
  g_active = true;
#endif
}

ParallelRun::~ParallelRun() {
#ifdef FOCAL_HAS_MPI
  if (!m_initialised || std::uncaught_exceptions() > 0) return;
  g_active = false;
  MPI_Finalize();
#endif
}

void abort_parallel_run(int exit_code) {
#ifdef FOCAL_HAS_MPI
  if (g_active) MPI_Abort(MPI_COMM_WORLD, exit_code);
#else
  (void)exit_code;
#endif
}

} // namespace focal::app
