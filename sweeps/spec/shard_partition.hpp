#pragma once
// Which cases of a plan shard K of N runs (`rotorsweep run SPEC --shard K/N`): a function of the plan
// and N alone, never of the scheduler's array size (a resubmitted single index of a Slurm array sees
// a count of 1: shared/reference/hpc.md §1).
//
// Balanced by the plan's cost estimate (case_cost.hpp). The cases are taken in prerequisite groups,
// so that a group's prerequisite is computed once, in one shard. A group that costs more than a
// shard's share, total / N, is split into that many pieces of near-equal cost, each computing the
// prerequisite again: a case is a pure function of its configuration and its prerequisite, so every
// copy is the same, bit for bit. The pieces go to the shards longest-processing-time first, each to
// the least loaded (ties: the lowest shard), which bounds the largest shard to (4/3 - 1/(3N)) of
// the best partition of the same pieces (Graham, SIAM J. Appl. Math. 17, 1969).
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "sweeps/spec/sweep_spec.hpp"

namespace rs::sweep {

inline constexpr int kMaxShards = 100000;

struct ShardId {
  int index = 0, count = 1;  // K of N, 0 <= K < N
};

// "K/N" with 0 <= K < N <= kMaxShards; std::invalid_argument naming the text otherwise.
ShardId parse_shard(std::string_view text);

struct ShardPartition {
  std::vector<std::vector<std::size_t>> cases;  // per shard, ascending case ids
  std::vector<double> load;                     // per shard, estimated cost (case_cost.hpp units)
  std::size_t pieces = 0;                       // prerequisite groups and their pieces
  double largest_piece = 0.0;
  std::size_t split_groups = 0;  // groups split over several shards (their prerequisite computed in each)
};

ShardPartition partition_shards(const Plan& plan, int count);

// What `rotorsweep plan SPEC --shards N` prints: cases and estimated load per shard, the balance
// (largest over mean load) and Graham's bound on it.
std::string describe_shards(const Plan& plan, int count);

}  // namespace rs::sweep
