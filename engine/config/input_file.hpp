#pragma once
// Reading a file a person names (a configuration, a sweep spec, a table, a list of points). It must
// be a file, not a folder (which reads as empty on Linux and would run with the defaults), and it is
// read at most up to a size limit, so that /dev/zero or a mistaken multi-gigabyte file is an error,
// not an exhausted memory. A UTF-8 byte order mark (what some spreadsheet programs write first) is
// dropped, so it never becomes part of the first key or column name.
#include <cstddef>
#include <string>
#include <string_view>

namespace rs {

inline constexpr std::size_t kMaxConfigFileBytes = std::size_t{16} << 20;  // TOML: configurations, specs
inline constexpr std::size_t kMaxTableFileBytes = std::size_t{256} << 20;  // CSV: tables, lists of points

// The contents of `path`. Throws ConfigError "PATH: ..." naming `what` ("configuration file",
// "RFA table", ...) when it is missing, unreadable, a folder or longer than max_bytes.
std::string read_input_file(const std::string& path, std::size_t max_bytes, std::string_view what);

}  // namespace rs
