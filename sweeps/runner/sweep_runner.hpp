#pragma once
// Runs a plan into a cube (DESIGN.md §1): the cases not yet committed, grouped by shared prerequisite
// (docs/sweep-spec.md), flow through a oneTBB graph
//   input (one prerequisite and its cases) -> limiter (prerequisites held) -> trim (parallel)
//   -> its cases -> queue -> limiter (cases in flight) -> solver (parallel)
//   -> writer (serial: cube, flush, journal, progress) -> decrements of both limiters.
// A failing case is recorded with its reason and NaN outputs; the others go on. SIGTERM, SIGINT and
// SIGUSR1 stop the intake: in-flight cases finish and are committed, then run() returns kInterrupted.
#include <optional>
#include <string>

#include "sweeps/spec/plan.hpp"
#include "sweeps/spec/shard_partition.hpp"

namespace rs::runner {

inline constexpr int kExitInterrupted = 10;  // resubmit the same command with --resume
inline constexpr int kMaxThreads = 4096;     // --threads and [sweep] threads
inline constexpr int kMaxRetry = 100;        // --retry
// A sweep long enough to watch gets a readable copy of its cube every 5 minutes: copying a cube of
// 10^5 cases (~40 MB) takes well under a second, so the writer loses < 1 % of its time to it.
inline constexpr double kDefaultSnapshotSeconds = 300.0;

struct RunOptions {
  std::string cube;           // output path (the spec's [sweep] output unless -o)
  int threads = 0;            // 0: the spec's, else all cores
  bool resume = false;        // continue a killed or interrupted run of the same plan
  bool rerun_failed = false;  // with resume semantics: recompute only the cases recorded as failed
  int retry = 0;              // extra attempts for a case that fails
  std::string events;         // JSON-lines event file
  // A readable copy of the cube, CUBE.snapshot, at most this often while the run writes the cube
  // (seconds; 0: none). Removed when the run ends: the cube itself is readable then.
  double snapshot_s = kDefaultSnapshotSeconds;
  std::string cmdline;  // for provenance
  // Shard K of N (shard_partition.hpp): only its cases are computed; the cube has the whole plan's
  // layout, the other shards' cases pending, and its plan fingerprint names the shard
  // (shard_fingerprint), so a resume takes only the same shard's cube and `rotorsweep merge` joins
  // them.
  std::optional<sweep::ShardId> shard;
};

// The fingerprint a shard's cube and journal carry: the plan's, then "/shard-K-of-N".
std::string shard_fingerprint(const std::string& plan_fingerprint, const sweep::ShardId& shard);

// Returns the process exit status: 0 finished (failed cases are in the cube), kExitInterrupted.
// Throws std::invalid_argument for options or outputs it cannot take (run_outputs.hpp), and
// cube::CubeIoError when an output could not be written (a full disk): the cases committed until
// then are safe and --resume computes the rest.
int run(const sweep::Plan& plan, const RunOptions& opt);

}  // namespace rs::runner
