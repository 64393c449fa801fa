#include "parallel_run.h"

#include <cstdlib>
#include <exception>
#include <initializer_list>
#include <stdexcept>

#ifdef FOCAL_HAS_MPI
#include <mpi.h>
#endif

namespace focal::app {

namespace {
#ifdef FOCAL_HAS_MPI
bool g_active = false; // MPI initialised and not yet finalised
#endif

bool started_by_mpirun() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(name)) return true;
  return false;
}
} // namespace

ParallelRun::ParallelRun() {
#ifndef FOCAL_HAS_MPI
  // several copies of a build without MPI would each render every frame into the same files
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (started_by_mpirun() && size && std::atoi(size) > 1)
    throw std::runtime_error("focal was built without MPI (install libopenmpi-dev and rebuild); run it without "
                             "mpirun");
#else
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
