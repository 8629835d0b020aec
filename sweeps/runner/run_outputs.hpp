#pragma once
// The files a run writes — CUBE, CUBE.journal, the events file — checked, locked and opened before the
// first case, so that a run that cannot start leaves nothing behind, and a resume starts from what
// is really on disk:
//   - every output path is checked before anything is created (folders exist and are writable, no
//     directory or dangling link where a file goes);
//   - CUBE.lock keeps a second writer out (output_lock.hpp);
//   - a new run writes its journal, then its cube (built aside and renamed into place, with the
//     resolved base configuration and a run id the journal shares);
//   - a resume trusts a case only when the journal commits it and the cube holds the same status
//     (a status is written only after the case's values are synced: sweep_runner.cpp): a cube
//     deleted, or replaced by an older copy of itself, has the missing cases recomputed; a cube of
//     another run or another plan is refused; a cube that never committed a case (a run killed
//     while starting) is started over. Every case to compute again is set back to pending in the
//     cube (its strings emptied), and the journal is rewritten to what was kept, before any case runs.
#include <cstdio>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "results_schema/cube.hpp"
#include "sweeps/runner/journal.hpp"
#include "sweeps/runner/output_lock.hpp"

namespace rs::runner {

struct OutputRequest {
  std::string cube, events, cmdline;
  bool continuing = false;    // --resume or --rerun-failed
  bool rerun_failed = false;  // --rerun-failed: committed failures count as not done
  // What the plan fingerprint covers besides the spec, for the message when it changed: "the spec,
  // the engine version or a file it names (actuator.afc_table 'rom.csv')".
  std::string plan_inputs = "the spec";
  std::size_t plan_size = 0;
  cube::Schema schema;          // of a new cube
  cube::Provenance provenance;  // of a new cube (its run_id is made here)
  // Some case runs the free wake, whose results depend on the kernels' instruction set beyond
  // round-off (kernels/simd_archs.hpp): a resume must run the set the cube was computed with.
  bool kernels_matter = false;
};

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};

struct RunOutputs {
  OutputLock lock;
  Journal journal;
  cube::CubeWriter writer;
  std::unordered_map<std::size_t, int> committed;  // case_id -> status: what this run need not compute
  std::unique_ptr<std::FILE, FileCloser> events;   // null without --events
  std::vector<std::string> notes;                  // what a resume found and did, for the log
};

// Throws std::invalid_argument for a problem of the request (paths, another writer, another plan or
// run) and cube::CubeIoError / std::runtime_error for the file system's; nothing is left behind then.
RunOutputs open_outputs(const OutputRequest& request);

// The file a cube path names: a symbolic link to an existing cube is followed, so that the lock, the
// journal and the reserve are the real cube's whatever name a run is given (two names for one cube
// would be two locks). Other paths are returned as they are.
std::string resolve_output_path(const std::string& cube);

// A new run id: 16 hex digits from std::random_device (provenance only: no value depends on it).
std::string new_run_id();
// Provenance: the time now, "2026-12-25T11:41:49Z", and this machine's host name.
std::string utc_now();
std::string host_name();

}  // namespace rs::runner
