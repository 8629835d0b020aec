#include "results_schema/space_reserve.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "results_schema/cube.hpp"
#include "results_schema/durable_files.hpp"

namespace rs::cube {

SpaceReserve SpaceReserve::claim(const std::string& path, std::size_t bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    const int err = errno;
    throw CubeIoError(
        is_no_space(err) ? no_space_message(path) : "cannot create '" + path + "': " + std::strerror(err),
        is_no_space(err));
  }
  // posix_fallocate returns the error number (it does not set errno).
  int err = ::posix_fallocate(fd, 0, static_cast<off_t>(bytes));
  if (err == 0 && ::fsync(fd) != 0) err = errno;
  ::close(fd);
  if (err != 0) {
    ::unlink(path.c_str());
    throw CubeIoError(is_no_space(err) ? no_space_message(path) + " (the cube needs " +
                                             std::to_string(bytes >> 20) + " MiB of headroom beside it)"
                                       : "cannot reserve space at '" + path + "': " + std::strerror(err),
                      is_no_space(err));
  }
  return SpaceReserve(path);
}

SpaceReserve::SpaceReserve(SpaceReserve&& o) noexcept : path_(std::move(o.path_)) {
  o.path_.clear();
}

SpaceReserve& SpaceReserve::operator=(SpaceReserve&& o) noexcept {
  if (this != &o) {
    release();
    path_ = std::move(o.path_);
    o.path_.clear();
  }
  return *this;
}

SpaceReserve::~SpaceReserve() {
  release();
}

void SpaceReserve::release() {
  if (path_.empty()) return;
  ::unlink(path_.c_str());
  path_.clear();
}

}  // namespace rs::cube
