#include "sweeps/runner/run_status.hpp"

#include <sys/stat.h>

#include <cstdio>
#include <ctime>
#include <exception>
#include <filesystem>
#include <limits>

#include "results_schema/cube.hpp"
#include "sweeps/runner/journal.hpp"
#include "sweeps/runner/output_lock.hpp"

namespace rs::runner {

std::optional<std::string> describe_run_in_progress(const std::string& cube) {
  const std::string who = OutputLock::holder(cube);
  if (who.empty()) return std::nullopt;
  std::string out = "'" + cube + "' is being written by " + who + "\n";
  try {
    const JournalContents j = Journal::read(cube + ".journal", std::numeric_limits<std::size_t>::max());
    std::size_t ok = 0;
    for (const auto& [id, st] : j.committed) ok += st == 0;
    const std::size_t total = j.header ? j.header->cases : 0;
    out += "progress (from its journal): " + std::to_string(j.committed.size()) + " of " +
           (total ? std::to_string(total) : std::string("?")) + " cases committed (" + std::to_string(ok) +
           " ok, " + std::to_string(j.committed.size() - ok) + " failed)\n";
  } catch (const std::exception& e) {
    out += "progress: its journal cannot be read: " + std::string(e.what()) + "\n";
  }
  const std::string snap = cube + ".snapshot";
  struct stat st {};
  if (::stat(snap.c_str(), &st) != 0) {
    out += "no snapshot yet: the run copies the cube to '" + snap +
           "' every --snapshot-every seconds (300 unless set); open that copy to read values meanwhile\n";
    return out;
  }
  char when[32];
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&st.st_mtime));
  out += "snapshot '" + snap + "' of " + when + " (xarray.open_dataset('" + snap + "') reads it):\n";
  try {
    out += cube::describe(cube::inspect_cube(snap));
  } catch (const std::exception& e) {
    out += "  cannot read it: " + std::string(e.what()) + "\n";
  }
  return out;
}

}  // namespace rs::runner
