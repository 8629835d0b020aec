#pragma once
// Disk space held back for the last flush of a cube. A write that fails for want of space leaves
// HDF5 with dirty metadata and chunks that it could not write; closing the file then fails too and
// the cube is left unreadable (measured: a 3 MB tmpfs, a 20 000-case sweep, SIGSEGV at exit and "not
// a rotorsweep cube" afterwards). Reserving the room for that last flush up front — a file of
// allocated blocks beside the cube, given back the moment space runs out — lets the writer finish
// the file cleanly whatever filled the disk: this process, or another one.
#include <cstddef>
#include <string>

namespace rs::cube {

class SpaceReserve {
 public:
  SpaceReserve() = default;
  // Allocates `bytes` of disk at `path` (posix_fallocate: real blocks, not a sparse file). Throws
  // CubeIoError (no_space) when the file system has not that much room.
  static SpaceReserve claim(const std::string& path, std::size_t bytes);
  SpaceReserve(SpaceReserve&&) noexcept;
  SpaceReserve& operator=(SpaceReserve&&) noexcept;
  SpaceReserve(const SpaceReserve&) = delete;
  SpaceReserve& operator=(const SpaceReserve&) = delete;
  ~SpaceReserve();

  void release();  // removes the file: its blocks are free again (idempotent)
  bool held() const { return !path_.empty(); }

 private:
  explicit SpaceReserve(std::string path) : path_(std::move(path)) {}
  std::string path_;
};

}  // namespace rs::cube
