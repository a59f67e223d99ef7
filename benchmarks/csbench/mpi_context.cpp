#include "mpi_context.hpp"

#include <mpi.h>

#include <cstdlib>

namespace cs::bench {
namespace {
/// True when a process manager started us (OpenMPI, PMI/PMIx, Slurm).
bool launched_by_mpi() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "SLURM_NTASKS"})
    if (std::getenv(var)) return true;
  return false;
}
}  // namespace

MpiContext::MpiContext() {
  if (!launched_by_mpi()) return;
  int provided = 0;
  // Runs use OpenMP inside a rank; only the main thread calls MPI.
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  active_ = true;
}

MpiContext::~MpiContext() {
  if (active_) MPI_Finalize();
}

void MpiContext::barrier() const {
  if (active_) MPI_Barrier(MPI_COMM_WORLD);
}

int MpiContext::sum(int value) const {
  if (!active_) return value;
  int total = 0;
  MPI_Allreduce(&value, &total, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  return total;
}

}  // namespace cs::bench
