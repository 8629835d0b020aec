#pragma once
// The append-only journal next to a cube (CUBE.journal, JSON lines): with the cube, the record of
// what a run has committed. Its first line names the plan and the run that created the cube
// ({"plan": FINGERPRINT, "run": RUN_ID, "cases": N}); each further line commits cases ({"case_id": N,
// "status": S}). A case's line is written only after its values are synced into the cube (results-cube.md
// §7), so a line on disk means its values are on disk. A resume trusts a case only when journal and cube both
// hold it (run_outputs.hpp) and then rewrites the journal to what it found.
#include <cstddef>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace rs::runner {

struct JournalHeader {
  std::string plan;       // the plan fingerprint
  std::string run;        // the cube's run_id (empty in a journal written before run ids)
  std::size_t cases = 0;  // the plan's number of cases (0 in a journal written before)
};

struct JournalContents {
  std::optional<JournalHeader> header;  // absent: the file was cut before its first line was whole
  // case_id -> status (a later line for the same case wins).
  std::unordered_map<std::size_t, int> committed;
};

class Journal {
 public:
  // Reads a journal. Every whole line must be a record this program writes, else std::runtime_error
  // "PATH:LINE: ..."; a last line without its newline was cut by a crash and is ignored, as is a
  // case_id outside [0, plan_size).
  static JournalContents read(const std::string& path, std::size_t plan_size);
  // Starts a new journal (fails if PATH exists): the header line, synced with its folder entry.
  static Journal create(const std::string& path, const JournalHeader& header);
  // Replaces PATH by a journal of `header` and `committed` (written under a temporary name, synced,
  // renamed into place), open for appending.
  static Journal rewrite(const std::string& path, const JournalHeader& header,
                         const std::unordered_map<std::size_t, int>& committed);
  Journal(Journal&&) noexcept;
  Journal& operator=(Journal&&) = delete;
  ~Journal();

  // Whether another process holds the journal at PATH (a run's journal is locked, fcntl F_WRLCK, for
  // as long as the run has it open: a second guard beside CUBE.lock, which a cleanup script may
  // delete). False when the file system has no record locks.
  static bool locked_by_another(const std::string& path);

  // Appends committed cases (case_id, status) and syncs them to disk before returning; when that
  // fails (CubeIoError) the journal is cut back to what it was.
  void commit(const std::vector<std::pair<std::size_t, int>>& cases);
  const std::string& path() const { return path_; }

 private:
  Journal(std::string path, int fd) : path_(std::move(path)), fd_(fd) {}
  std::string path_;
  int fd_ = -1;
};

}  // namespace rs::runner
