#pragma once
// `rotorsweep merge OUT SHARD...`: the shards' cubes of one plan (`run --shard K/N`) joined into the
// cube that plan gives on one machine. Every case is copied from the shard that committed it, value
// for value (doubles as they are, integers exactly), so the merged cube's values are bit-identical
// to a one-machine run's; its provenance lists the shards, their hosts and run ids.
//
// Checked before anything is written: no run holds an input (its lock, output_lock.hpp), every
// input is a shard cube (its plan fingerprint ends in "/shard-K-of-N"), all of the same plan, N and
// schema, and no shard is given twice. Reported: the shards not given, the cases no shard committed
// (missing), committed by more than one (duplicated: the lowest shard's copy is taken) and recorded
// as failed. Without allow_missing, missing cases write nothing; with it, the cube holds them
// pending (a `run --resume` of the whole plan cannot continue it: it has no journal). The output is
// written aside (OUT.merging) and renamed into place.
#include <cstddef>
#include <string>
#include <vector>

namespace rs::runner {

inline constexpr int kExitMergeIncomplete = 3;  // cases missing (written only with --allow-missing)

struct MergeOptions {
  bool allow_missing = false;
  std::string cmdline;  // provenance
};

struct MergeReport {
  std::string plan_fingerprint;  // the plan's (without the shard)
  int shard_count = 0;
  std::vector<std::string> shards;  // the inputs, by shard index ("" for a shard not given)
  std::vector<int> shards_missing;
  std::size_t cases = 0, ok = 0, failed = 0;
  std::vector<std::size_t> missing, duplicated, failed_cases;  // case ids (row-major over case dims)
  bool written = false;
  std::string json() const;
  std::string text() const;
  int exit_status() const { return missing.empty() ? 0 : kExitMergeIncomplete; }
};

// std::invalid_argument for inputs that cannot be merged (nothing written); std::runtime_error (or
// cube::CubeIoError) when a file cannot be read or written.
MergeReport merge_shards(const std::string& out, const std::vector<std::string>& shards,
                         const MergeOptions& opt);

}  // namespace rs::runner
