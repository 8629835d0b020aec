#include "sweeps/runner/output_lock.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>

#include "sweeps/runner/record_lock.hpp"

namespace rs::runner {
namespace {

std::string this_host() {
  char buf[256] = {0};
  ::gethostname(buf, sizeof buf - 1);
  return buf;
}

std::string read_text(int fd) {
  std::string out;
  char buf[512];
  off_t at = 0;
  for (;;) {
    const ssize_t n = ::pread(fd, buf, sizeof buf, at);
    if (n <= 0 || out.size() > 4096) break;
    out.append(buf, static_cast<std::size_t>(n));
    at += n;
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\0')) out.pop_back();
  return out;
}

// The line a holder writes into the lock file.
std::string owner_line(const std::string& cmdline) {
  const std::time_t t = std::time(nullptr);
  char when[32];
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return "pid " + std::to_string(::getpid()) + " on host " + this_host() + " since " + when + ": " + cmdline +
         "\n";
}

// stale_possible: the lock is the file's existence (no record locks), which a crash leaves behind.
[[noreturn]] void in_use(const std::string& cube, const std::string& path, const std::string& who,
                         bool stale_possible) {
  throw std::invalid_argument(
      "'" + cube + "' is in use by " + (who.empty() ? std::string("another process") : who) +
      ": one rotorsweep run writes a cube at a time; wait for it or stop it" +
      (stale_possible ? " (if it no longer runs, remove " + path + ")" : std::string()));
}

// The holder of a lock file without record locks is alive if it is on this host and its pid runs.
bool holder_alive(const std::string& who) {
  unsigned long pid = 0;
  char host[256] = {0};
  if (std::sscanf(who.c_str(), "pid %lu on host %255s", &pid, host) != 2) return true;
  if (this_host() != host) return true;  // cannot tell: assume it runs
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

}  // namespace

OutputLock OutputLock::acquire(const std::string& cube, const std::string& cmdline) {
  const std::string path = lock_path(cube);
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
      throw std::invalid_argument("cannot create lock file '" + path + "': " + std::strerror(errno));
    flock fl = whole_file_lock(F_WRLCK);
    if (::fcntl(fd, F_SETLK, &fl) != 0) {
      const int err = errno;
      if (err == EAGAIN || err == EACCES) {
        const std::string who = read_text(fd);
        ::close(fd);
        in_use(cube, path, who, false);
      }
      if (!no_record_locks(err)) {
        ::close(fd);
        throw std::invalid_argument("cannot lock '" + path + "': " + std::strerror(err));
      }
      // No record locks here: the file's existence is the lock.
      const std::string who = read_text(fd);
      ::close(fd);
      if (!who.empty() && holder_alive(who)) in_use(cube, path, who, true);
      ::unlink(path.c_str());
      const int xfd = ::open(path.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
      if (xfd < 0) continue;  // another process was quicker: look again
      const std::string line = owner_line(cmdline);
      if (::write(xfd, line.data(), line.size()) < 0) {
        ::close(xfd);
        throw std::invalid_argument("cannot write lock file '" + path + "': " + std::strerror(errno));
      }
      return OutputLock(path, xfd);
    }
    // Locked, but the name may meanwhile point to a new file (a holder removes its file as it ends):
    // the lock counts only on the file the name still names.
    struct stat held {
    }, named{};
    if (::fstat(fd, &held) != 0 || ::stat(path.c_str(), &named) != 0 || held.st_ino != named.st_ino ||
        held.st_dev != named.st_dev) {
      ::close(fd);
      continue;
    }
    const std::string line = owner_line(cmdline);
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, line.data(), line.size(), 0) < 0) {
      const int err = errno;
      ::close(fd);
      throw std::invalid_argument("cannot write lock file '" + path + "': " + std::strerror(err));
    }
    return OutputLock(path, fd);
  }
  throw std::invalid_argument("cannot lock '" + path + "': it keeps changing");
}

OutputLock::OutputLock(OutputLock&& o) noexcept : path_(std::move(o.path_)), fd_(o.fd_) {
  o.fd_ = -1;
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  // Removed while still held (a process waiting on this file finds it unlinked and looks again), and
  // only if the name is still this file's: someone may have removed it and another run made its own.
  struct stat held {
  }, named{};
  if (::fstat(fd_, &held) == 0 && ::stat(path_.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
      held.st_dev == named.st_dev)
    ::unlink(path_.c_str());
  ::close(fd_);
}

std::string OutputLock::holder(const std::string& cube) {
  const std::string path = lock_path(cube);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return {};
  flock fl = whole_file_lock(F_WRLCK);
  std::string who;
  if (::fcntl(fd, F_GETLK, &fl) == 0) {
    if (fl.l_type != F_UNLCK) {
      who = read_text(fd);
      if (who.empty()) who = "pid " + std::to_string(fl.l_pid);
    }
  } else if (no_record_locks(errno)) {
    who = read_text(fd);
    if (!who.empty() && !holder_alive(who)) who.clear();
  }
  ::close(fd);
  return who;
}

}  // namespace rs::runner
