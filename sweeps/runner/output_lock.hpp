#pragma once
// One writer per cube, on any file system. HDF5's own lock is off wherever HDF5_USE_FILE_LOCKING=FALSE
// (Lustre and NFS sites set it) and refuses with a bare "cannot open for writing"; this lock is ours:
// an advisory POSIX record lock (fcntl F_SETLK, which NFS and Lustre pass to their lock managers)
// on CUBE.lock, held for the whole run and dropped by the kernel when the process dies, so a kill -9
// leaves no stale lock. The file says who holds it ("pid P on host H since T"), for the message a
// second writer gets. Where the file system has no record locks (fcntl says ENOLCK or EOPNOTSUPP),
// the file's existence is the lock: stale after a crash unless its pid is gone from this host.
#include <string>

namespace rs::runner {

class OutputLock {
 public:
  // Takes the lock of the outputs of `cube` or throws std::invalid_argument "CUBE is in use by ...".
  static OutputLock acquire(const std::string& cube, const std::string& cmdline);
  OutputLock(OutputLock&&) noexcept;
  OutputLock& operator=(OutputLock&&) = delete;
  OutputLock(const OutputLock&) = delete;
  ~OutputLock();  // removes CUBE.lock and releases the lock

  static std::string lock_path(const std::string& cube) { return cube + ".lock"; }
  // The holder's line ("pid P on host H since T: CMD") when another process holds the lock of
  // `cube`; empty when nobody does (what `inspect` asks before reading a cube).
  static std::string holder(const std::string& cube);

 private:
  OutputLock(std::string path, int fd) : path_(std::move(path)), fd_(fd) {}
  std::string path_;
  int fd_ = -1;
};

}  // namespace rs::runner
