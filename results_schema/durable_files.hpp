#pragma once
// Crash-safe file replacement: a file written under a temporary name becomes visible under its final
// name only complete. POSIX rename() is atomic; syncing the file before and its folder after makes
// the new name survive a power loss too (results-cube.md §7).
#include <string>

namespace rs::cube {

// fsync of the folder holding `path` (its directory entries). Throws std::runtime_error on failure.
void sync_parent_directory(const std::string& path);

// rename(from, to), then sync_parent_directory(to). The caller has synced `from`'s contents.
void durable_rename(const std::string& from, const std::string& to);

// Copies `from` to `to` whole: into TO.part, synced, renamed into place (throws CubeIoError; a failed
// copy leaves no TO.part behind).
void durable_copy(const std::string& from, const std::string& to);

// errno values that mean "the file system is full": ENOSPC, EDQUOT.
bool is_no_space(int error_number);

// "no space left on DIR" for a path on a full file system (DIR: the folder of `path`).
std::string no_space_message(const std::string& path);

}  // namespace rs::cube
