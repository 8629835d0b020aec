#pragma once
// POSIX record locks (fcntl) on a whole file, as the runner's lock file and journal use them: advisory,
// per process, dropped by the kernel when the process dies, and passed on to NFS and Lustre lock
// managers where those have them.
#include <fcntl.h>

#include <cerrno>

namespace rs::runner {

inline flock whole_file_lock(short type) {
  flock fl{};
  fl.l_type = type;
  fl.l_whence = SEEK_SET;
  fl.l_start = 0;
  fl.l_len = 0;
  return fl;
}

// errno values of a file system that has no record locks (the lock is then not available, not held).
inline bool no_record_locks(int err) {
  return err == ENOLCK || err == EOPNOTSUPP || err == ENOSYS;
}

}  // namespace rs::runner
