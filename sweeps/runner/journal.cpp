#include "sweeps/runner/journal.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "results_schema/cube.hpp"
#include "results_schema/durable_files.hpp"
#include "sweeps/runner/record_lock.hpp"

namespace rs::runner {
namespace {

[[noreturn]] void io_error(const std::string& what, const std::string& path, int err) {
  const bool full = cube::is_no_space(err);
  throw cube::CubeIoError(full ? cube::no_space_message(path) + " (" + what + " '" + path + "')"
                               : "cannot " + what + " '" + path + "': " + std::strerror(err),
                          full);
}

void write_all(int fd, const std::string& text, const std::string& path) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t w = ::write(fd, text.data() + done, text.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      io_error("write journal", path, errno);
    }
    done += static_cast<std::size_t>(w);
  }
  if (::fsync(fd) != 0) io_error("sync journal", path, errno);
}

std::string header_line(const JournalHeader& h) {
  return "{\"plan\": \"" + h.plan + "\", \"run\": \"" + h.run + "\", \"cases\": " + std::to_string(h.cases) +
         "}\n";
}

std::string case_line(std::size_t id, int status) {
  return "{\"case_id\": " + std::to_string(id) + ", \"status\": " + std::to_string(status) + "}\n";
}

// The text of "key": in a line this journal wrote (a fixed, flat layout): a quoted string's
// contents, or a bare value up to ',' or '}'. nullopt when the key is absent or the value unclosed.
std::optional<std::string> field(const std::string& line, const std::string& key) {
  const std::string tag = "\"" + key + "\": ";
  const auto p = line.find(tag);
  if (p == std::string::npos) return std::nullopt;
  const auto b = p + tag.size();
  if (b < line.size() && line[b] == '"') {
    const auto e = line.find('"', b + 1);
    if (e == std::string::npos) return std::nullopt;
    return line.substr(b + 1, e - b - 1);
  }
  const auto e = line.find_first_of(",}", b);
  if (e == std::string::npos) return std::nullopt;
  return line.substr(b, e - b);
}

template <class T>
std::optional<T> whole_number(const std::optional<std::string>& s) {
  if (!s || s->empty()) return std::nullopt;
  T v{};
  const auto r = std::from_chars(s->data(), s->data() + s->size(), v);
  if (r.ec != std::errc() || r.ptr != s->data() + s->size()) return std::nullopt;
  return v;
}

// Locks the journal for this process (see locked_by_another). Where the file system has no record
// locks, CUBE.lock alone guards it.
void lock_journal(int fd, const std::string& path) {
  flock fl = whole_file_lock(F_WRLCK);
  if (::fcntl(fd, F_SETLK, &fl) == 0) return;
  const int err = errno;
  if (err == EAGAIN || err == EACCES)
    throw std::invalid_argument("journal '" + path + "' is in use by another process");
  if (!no_record_locks(err))
    throw std::runtime_error("cannot lock journal '" + path + "': " + std::strerror(err));
}

std::string excerpt(const std::string& line) {
  return line.size() <= 80 ? line : line.substr(0, 77) + "...";
}

}  // namespace

JournalContents Journal::read(const std::string& path, std::size_t plan_size) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read journal '" + path + "': " + std::strerror(errno));
  JournalContents out;
  std::string line;
  std::size_t lineno = 0;
  auto bad = [&](const std::string& what) {
    throw std::runtime_error(path + ":" + std::to_string(lineno) + ": " + what + ": '" + excerpt(line) + "'");
  };
  while (std::getline(in, line)) {
    ++lineno;
    // A last line without its newline was being written when the process died: not committed.
    if (in.eof()) break;
    if (line.empty()) continue;  // older versions appended a blank line on resume
    if (line.front() != '{' || line.back() != '}') bad("not a journal record");
    if (!out.header) {
      const auto plan = field(line, "plan");
      if (!plan) bad("not a rotorsweep journal (its first line names the plan)");
      out.header = JournalHeader{*plan, field(line, "run").value_or(""),
                                 whole_number<std::size_t>(field(line, "cases")).value_or(0)};
      continue;
    }
    const auto id = whole_number<std::size_t>(field(line, "case_id"));
    const auto st = whole_number<int>(field(line, "status"));
    if (!id || !st) bad("expected {\"case_id\": N, \"status\": S}");
    if (*st != 0 && *st != 1) bad("status must be 0 (ok) or 1 (failed)");
    if (*id >= plan_size) continue;  // not a case of this plan: recomputed, never trusted
    out.committed[*id] = *st;
  }
  return out;
}

Journal Journal::create(const std::string& path, const JournalHeader& header) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) io_error("create journal", path, errno);
  Journal j(path, fd);
  lock_journal(fd, path);
  write_all(fd, header_line(header), path);
  cube::sync_parent_directory(path);
  return j;
}

bool Journal::locked_by_another(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  flock fl = whole_file_lock(F_WRLCK);
  const bool held = ::fcntl(fd, F_GETLK, &fl) == 0 && fl.l_type != F_UNLCK;
  ::close(fd);
  return held;
}

Journal Journal::rewrite(const std::string& path, const JournalHeader& header,
                         const std::unordered_map<std::size_t, int>& committed) {
  const std::string tmp = path + ".rewrite";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) io_error("create journal", tmp, errno);
  std::vector<std::pair<std::size_t, int>> sorted(committed.begin(), committed.end());
  std::ranges::sort(sorted);
  std::string text = header_line(header);
  for (const auto& [id, st] : sorted) text += case_line(id, st);
  try {
    write_all(fd, text, tmp);
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  ::close(fd);
  cube::durable_rename(tmp, path);
  const int afd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (afd < 0) io_error("reopen journal", path, errno);
  Journal j(path, afd);
  lock_journal(afd, path);
  return j;
}

Journal::Journal(Journal&& o) noexcept : path_(std::move(o.path_)), fd_(o.fd_) {
  o.fd_ = -1;
}

Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

void Journal::commit(const std::vector<std::pair<std::size_t, int>>& cases) {
  std::string lines;
  for (const auto& [id, st] : cases) lines += case_line(id, st);
  struct stat before {};
  const bool sized = ::fstat(fd_, &before) == 0;
  try {
    write_all(fd_, lines, path_);
  } catch (const cube::CubeIoError&) {
    // All or none: lines that did reach the disk before the failure are cut off again, so that the
    // journal commits exactly what the caller is told was not committed. (Truncating needs no space.)
    if (sized && ::ftruncate(fd_, before.st_size) == 0) ::fsync(fd_);
    throw;
  }
}

}  // namespace rs::runner
