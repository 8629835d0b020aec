// Reading a file a person names (engine/config/input_file.hpp): folders and endless files are
// errors, a UTF-8 byte order mark is dropped. References: files and devices made here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "engine/config/config_error.hpp"
#include "engine/config/input_file.hpp"
#include "tests/support/scratch_path.hpp"

namespace {
using rs::read_input_file;

std::string error_of(const std::string& path, std::size_t max) {
  try {
    read_input_file(path, max, "test file");
  } catch (const rs::ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(InputFile, ReadsAFileAndDropsAByteOrderMark) {
  const auto p = rs::test::scratch_path("bom.csv").string();
  std::ofstream(p, std::ios::binary) << "\xEF\xBB\xBF"
                                     << "flight.mu\n0.3\n";
  EXPECT_EQ(read_input_file(p, 1024, "test file"), "flight.mu\n0.3\n");
}

TEST(InputFile, FoldersMissingFilesAndLimits) {
  const auto dir = rs::test::scratch_path("a_folder");
  std::filesystem::create_directories(dir);
  EXPECT_EQ(error_of(dir.string(), 1024), "test file '" + dir.string() + "' is a folder, not a file");
  EXPECT_EQ(error_of("/nonexistent/x.toml", 1024),
            "cannot read test file '/nonexistent/x.toml': No such file or directory");
  const auto big = rs::test::scratch_path("big.toml").string();
  std::ofstream(big) << std::string(3u << 20, 'a');
  EXPECT_EQ(error_of(big, 1u << 20),
            "test file '" + big + "' has 3145728 bytes, more than the 1 MiB such a file may have");
  // A device without end is read only up to the limit.
  EXPECT_EQ(error_of("/dev/zero", 1u << 20),
            "test file '/dev/zero' is longer than the 1 MiB such a file may have");
}

}  // namespace
