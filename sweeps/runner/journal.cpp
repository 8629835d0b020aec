#include "sweeps/runner/journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace rs::runner {
namespace {

void write_all(int fd, const std::string& line, const std::string& path) {
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t w = ::write(fd, line.data() + done, line.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("cannot write journal '" + path + "': " + std::strerror(errno));
    }
    done += static_cast<std::size_t>(w);
  }
  if (::fsync(fd) != 0)
    throw std::runtime_error("cannot sync journal '" + path + "': " + std::strerror(errno));
}

// The value of "key": in a line this journal wrote (a fixed, flat layout).
std::string field(const std::string& line, const std::string& key) {
  const std::string tag = "\"" + key + "\": ";
  const auto p = line.find(tag);
  if (p == std::string::npos) return {};
  auto b = p + tag.size();
  if (b < line.size() && line[b] == '"') {
    const auto e = line.find('"', b + 1);
    return e == std::string::npos ? std::string{} : line.substr(b + 1, e - b - 1);
  }
  auto e = line.find_first_of(",}", b);
  return line.substr(b, e - b);
}

}  // namespace

Journal::Journal(Journal&& o) noexcept
    : path_(std::move(o.path_)), fd_(o.fd_), committed_(std::move(o.committed_)) {
  o.fd_ = -1;
}

Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

Journal Journal::create(const std::string& path, const std::string& fingerprint) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot create journal '" + path + "': " + std::strerror(errno));
  Journal j(path, fd);
  write_all(fd, "{\"plan\": \"" + fingerprint + "\"}\n", path);
  return j;
}

Journal Journal::resume(const std::string& path, const std::string& fingerprint) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("nothing to resume: no journal '" + path + "'");
  std::string line;
  if (!std::getline(in, line) || field(line, "plan").empty())
    throw std::runtime_error("'" + path + "' is not a rotorsweep journal");
  if (field(line, "plan") != fingerprint)
    throw std::runtime_error("cannot resume: '" + path + "' belongs to another plan (fingerprint " +
                             field(line, "plan") + ", this spec gives " + fingerprint + ")");
  std::unordered_map<std::size_t, int> done;
  while (std::getline(in, line)) {
    // A line cut short by a crash has no closing brace: that case was not committed.
    if (line.empty() || line.back() != '}') continue;
    const std::string id = field(line, "case_id"), st = field(line, "status");
    if (id.empty() || st.empty()) continue;
    done[std::stoull(id)] = std::stoi(st);
  }
  in.close();
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot reopen journal '" + path + "': " + std::strerror(errno));
  Journal j(path, fd);
  j.committed_ = std::move(done);
  // A torn last line (no newline) must not glue onto the next record.
  write_all(fd, "\n", path);
  return j;
}

void Journal::commit(const std::vector<std::pair<std::size_t, int>>& cases) {
  std::string lines;
  for (const auto& [id, st] : cases)
    lines += "{\"case_id\": " + std::to_string(id) + ", \"status\": " + std::to_string(st) + "}\n";
  write_all(fd_, lines, path_);
}

}  // namespace rs::runner
