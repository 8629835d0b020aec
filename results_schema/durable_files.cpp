#include "results_schema/durable_files.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "results_schema/cube.hpp"

namespace rs::cube {
namespace {

std::string parent_of(const std::string& path) {
  const auto p = std::filesystem::path(path).parent_path();
  return p.empty() ? std::string(".") : p.string();
}

}  // namespace

void sync_parent_directory(const std::string& path) {
  const std::string dir = parent_of(path);
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot open folder '" + dir + "': " + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  // Some file systems cannot sync a directory (EINVAL): their entries are as durable as they get.
  if (rc != 0 && err != EINVAL)
    throw std::runtime_error("cannot sync folder '" + dir + "': " + std::strerror(err));
}

void durable_rename(const std::string& from, const std::string& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0)
    throw std::runtime_error("cannot rename '" + from + "' to '" + to + "': " + std::strerror(errno));
  sync_parent_directory(to);
}

void durable_copy(const std::string& from, const std::string& to) {
  const std::string part = to + ".part";
  auto failure = [&](const std::string& what, int err) {
    ::unlink(part.c_str());
    return CubeIoError(is_no_space(err) ? no_space_message(to) + " (" + what + ")"
                                        : "cannot " + what + ": " + std::strerror(err),
                       is_no_space(err));
  };
  const int in = ::open(from.c_str(), O_RDONLY | O_CLOEXEC);
  if (in < 0) throw failure("read '" + from + "'", errno);
  const int out = ::open(part.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (out < 0) {
    const int err = errno;
    ::close(in);
    throw failure("create '" + part + "'", err);
  }
  std::vector<char> buf(1 << 20);
  int err = 0;
  for (;;) {
    const ssize_t n = ::read(in, buf.data(), buf.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n < 0) err = errno;
      break;
    }
    for (ssize_t done = 0; done < n && !err;) {
      const ssize_t w = ::write(out, buf.data() + done, static_cast<std::size_t>(n - done));
      if (w < 0 && errno != EINTR) err = errno;
      if (w > 0) done += w;
    }
    if (err) break;
  }
  if (!err && ::fsync(out) != 0) err = errno;
  ::close(in);
  ::close(out);
  if (err) throw failure("copy '" + from + "' to '" + part + "'", err);
  try {
    durable_rename(part, to);
  } catch (const std::runtime_error& e) {
    ::unlink(part.c_str());
    throw CubeIoError(e.what(), false);
  }
}

bool is_no_space(int error_number) {
  return error_number == ENOSPC || error_number == EDQUOT;
}

std::string no_space_message(const std::string& path) {
  return "no space left on " + parent_of(path);
}

}  // namespace rs::cube
