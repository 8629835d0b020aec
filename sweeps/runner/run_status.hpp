#pragma once
// What `rotorsweep inspect` says of a cube that a run is writing: HDF5 lets no reader open a file
// that a (non-SWMR) writer holds, so progress comes from the run's journal, and the values from its
// latest snapshot (CUBE.snapshot, sweep_runner.hpp), when there is one.
#include <optional>
#include <string>

namespace rs::runner {

// nullopt when no run holds `cube` (output_lock.hpp): inspect the cube itself then.
std::optional<std::string> describe_run_in_progress(const std::string& cube);

}  // namespace rs::runner
