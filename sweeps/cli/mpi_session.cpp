#include "sweeps/cli/mpi_session.hpp"

#include "sweeps/cli/commands.hpp"

#ifdef RS_HAVE_MPI
#include <mpi.h>
#endif

namespace rs::cli {

#ifdef RS_HAVE_MPI
bool mpi_built() {
  return true;
}

MpiSession::MpiSession() {
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    throw Exit(2, "--mpi: MPI_Init_thread failed");
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  MPI_Finalize();
}

int MpiSession::max_over_ranks(int value) const {
  int out = value;
  MPI_Allreduce(&value, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return out;
}

int MpiSession::from_rank0(int value) const {
  MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return value;
}
#else
bool mpi_built() {
  return false;
}

MpiSession::MpiSession() {
  throw Exit(
      2,
      "--mpi: this rotorsweep was built without MPI (install libopenmpi-dev and build again: scripts/setup)");
}

MpiSession::~MpiSession() = default;
int MpiSession::max_over_ranks(int value) const {
  return value;
}
int MpiSession::from_rank0(int value) const {
  return value;
}
#endif

}  // namespace rs::cli
