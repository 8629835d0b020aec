#pragma once
// The MPI side of `rotorsweep run --mpi` (cmd_run.cpp), the only place the command touches MPI.
// Built with Debian's OpenMPI when CMake finds it (RS_HAVE_MPI); without it --mpi is exit 2.
//
// The ranks are peers with a static, cost-balanced partition (shared/reference/hpc.md §3, Dakota's
// "peers with static scheduling"): rank K of N runs shard K/N of the plan (shard_partition.hpp: the
// prerequisite groups split by the plan's cost estimate, longest-processing-time first) into its own
// shard cube and journal, exactly what `run --shard K/N` does; then rank 0 merges the shards into the
// one cube (shard_merge.hpp), bit for bit the one-machine cube. A killed job resumes with --resume:
// each rank continues its shard.
namespace rs::cli {

bool mpi_built();

class MpiSession {
 public:
  MpiSession();   // MPI_Init_thread (funneled: only the main thread calls MPI); Exit(2) without MPI
  ~MpiSession();  // MPI_Finalize
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  int max_over_ranks(int value) const;  // every rank gets the largest value
  int from_rank0(int value) const;      // every rank gets rank 0's value

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace rs::cli
