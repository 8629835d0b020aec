#include "sweeps/runner/progress.hpp"

#include <unistd.h>

#include <stdexcept>

#include "sweeps/runner/baseline_schema.hpp"

namespace rs::runner {
namespace {

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    if (c == '\n') {
      o += "\\n";
      continue;
    }
    o += c;
  }
  return o;
}

std::string number(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string now_unix() {
  return number("%.3f",
                std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count());
}

const char* start_name(int start) {
  switch (start) {
    case kStartDefaultGuess:
      return "default_guess";
    case kStartPrerequisite:
      return "is_its_prerequisite";
    case kStartFromPrerequisite:
      return "from_prerequisite";
    case kStartPrerequisiteFailed:
      return "prerequisite_failed";
    default:
      return "";
  }
}

}  // namespace

Progress::Progress(std::size_t total, std::size_t already_done, std::FILE* events)
    : total_(total),
      done_(already_done),
      at_start_(already_done),
      tty_(::isatty(STDERR_FILENO) != 0),
      events_(events) {
  start_ = last_draw_ = std::chrono::steady_clock::now();
}

void Progress::event(const std::string& line) {
  if (!events_) return;
  std::fputs(line.c_str(), events_);
  std::fflush(events_);
}

void Progress::started(std::size_t case_id) {
  const std::lock_guard lock(mutex_);
  event("{\"event\": \"started\", \"case_id\": " + std::to_string(case_id) + ", \"time\": " + now_unix() +
        "}\n");
}

void Progress::prerequisite(const std::string& key, std::size_t cases, const std::string& error,
                            int revolutions, double wall_s) {
  const std::lock_guard lock(mutex_);
  ++prerequisites_;
  if (!error.empty()) ++prerequisites_failed_;
  std::string line = "{\"event\": \"prerequisite\", \"prerequisite\": \"" + escape(key) +
                     "\", \"cases\": " + std::to_string(cases) +
                     ", \"ok\": " + (error.empty() ? "true" : "false");
  if (!error.empty()) line += ", \"error\": \"" + escape(error) + "\"";
  line += ", \"revolutions\": " + std::to_string(revolutions) +
          ", \"wall_time_s\": " + number("%.3f", wall_s) + ", \"time\": " + now_unix() + "}\n";
  event(line);
}

void Progress::finished(std::size_t case_id, bool ok, int start, double wall_s, const std::string& error,
                        const std::string& note) {
  const std::lock_guard lock(mutex_);
  ++done_;
  (ok ? ok_ : failed_)++;
  if (start >= 0 && start < 4) ++starts_[start];
  std::string line = std::string("{\"event\": \"") + (ok ? "finished" : "failed") +
                     "\", \"case_id\": " + std::to_string(case_id) +
                     ", \"wall_time_s\": " + number("%.3f", wall_s);
  if (start != kStartNone) line += std::string(", \"start\": \"") + start_name(start) + "\"";
  if (!ok) line += ", \"error\": \"" + escape(error) + "\"";
  if (!note.empty()) line += ", \"note\": \"" + escape(note) + "\"";
  line += ", \"time\": " + now_unix() + "}\n";
  event(line);
  draw(done_ == total_);
}

void Progress::draw(bool force) {
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_draw_).count();
  if (!force && since < (tty_ ? 0.2 : 10.0)) return;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const std::size_t here = done_ - at_start_;
  const double rate = elapsed > 0 ? here / elapsed : 0.0;
  const double eta = rate > 0 ? (total_ - done_) / rate : 0.0;
  if (tty_) {
    const int width = 30;
    const int fill = total_ ? static_cast<int>(width * done_ / total_) : width;
    std::fprintf(stderr, "\r[%.*s%*s] %zu/%zu  %zu failed  %.2f cases/s  ETA %.0f s ", fill,
                 "##############################", width - fill, "", done_, total_, failed_, rate, eta);
    if (done_ == total_) std::fputc('\n', stderr);
  } else {
    std::fprintf(stderr, "rotorsweep: %zu/%zu cases done (%zu failed), %.2f cases/s, ETA %.0f s\n", done_,
                 total_, failed_, rate, eta);
  }
  std::fflush(stderr);
}

std::size_t Progress::committed() const {
  const std::lock_guard lock(mutex_);
  return done_;
}

void Progress::summary(const char* outcome) const {
  const std::lock_guard lock(mutex_);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "rotorsweep: %s: %zu of %zu cases committed (%zu ok, %zu failed this run) in %.1f s\n",
               outcome, done_, total_, ok_, failed_, elapsed);
  std::fprintf(
      stderr,
      "rotorsweep: shared prerequisites: %zu computed this run (%zu failed or impossible); cases "
      "committed: %zu were one, %zu started from one, %zu from the default guess as theirs failed, %zu "
      "shared none\n",
      prerequisites_, prerequisites_failed_, starts_[kStartPrerequisite], starts_[kStartFromPrerequisite],
      starts_[kStartPrerequisiteFailed], starts_[kStartDefaultGuess]);
}

}  // namespace rs::runner
