#pragma once
// Progress of a sweep: a bar with rate and ETA on a terminal, plain periodic lines otherwise (batch
// logs), optionally JSON lines of case and prerequisite events, and the final summary. Cases are
// reported by the serial writer only; started cases and prerequisites by the parallel nodes, so the
// events file is written under a lock.
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <mutex>
#include <string>

namespace rs::runner {

class Progress {
 public:
  // events: the JSON-lines events file (owned by the caller), or null.
  Progress(std::size_t total, std::size_t already_done, std::FILE* events);
  void started(std::size_t case_id);
  // A prerequisite trimmed for `cases` cases of this run; error empty when they can start from it.
  void prerequisite(const std::string& key, std::size_t cases, const std::string& error, int revolutions,
                    double wall_s);
  // start: the case_start flag (kStartNone when the case never ran); note: why not from its prerequisite.
  void finished(std::size_t case_id, bool ok, int start, double wall_s, const std::string& error,
                const std::string& note);
  void summary(const char* outcome) const;
  std::size_t committed()
      const;  // cases committed, this run and before  // "finished", "interrupted", "stopped"

 private:
  void event(const std::string& line);
  void draw(bool force);
  std::size_t total_, done_, ok_ = 0, failed_ = 0, at_start_;
  std::size_t prerequisites_ = 0, prerequisites_failed_ = 0;
  std::size_t starts_[4] = {};  // cases committed, by case_start flag
  bool tty_;
  std::FILE* events_ = nullptr;
  mutable std::mutex mutex_;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace rs::runner
