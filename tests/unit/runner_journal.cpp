// The resume journal (sweeps/runner/journal.hpp): what it reads back from lines cut by a crash or
// damaged by hand. References: the line format it documents, and byte-exact files written here.
#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>

#include "sweeps/runner/journal.hpp"
#include "tests/support/scratch_path.hpp"

namespace {
using rs::runner::Journal;
using rs::runner::JournalHeader;

std::string write_file(const std::string& name, const std::string& text) {
  const auto p = rs::test::scratch_path(name).string();
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

const char* kHeader = "{\"plan\": \"abc\", \"run\": \"r1\", \"cases\": 10}\n";

TEST(Journal, ReadsHeaderAndCasesLaterLinesWin) {
  const auto p = write_file("j1", std::string(kHeader) + "{\"case_id\": 3, \"status\": 1}\n" +
                                      "{\"case_id\": 4, \"status\": 0}\n{\"case_id\": 3, \"status\": 0}\n");
  const auto j = Journal::read(p, 10);
  ASSERT_TRUE(j.header);
  EXPECT_EQ(j.header->plan, "abc");
  EXPECT_EQ(j.header->run, "r1");
  EXPECT_EQ(j.header->cases, 10u);
  ASSERT_EQ(j.committed.size(), 2u);
  EXPECT_EQ(j.committed.at(3), 0);
  EXPECT_EQ(j.committed.at(4), 0);
}

// A last line without its newline was being written when the process died: it commits nothing,
// even when it looks whole.
TEST(Journal, LastLineWithoutNewlineIsIgnored) {
  for (const char* tail : {"{\"case_id\": 5", "{\"case_id\": 5, \"status\": 0}"}) {
    const auto p = write_file("j2", std::string(kHeader) + "{\"case_id\": 4, \"status\": 0}\n" + tail);
    const auto j = Journal::read(p, 10);
    EXPECT_EQ(j.committed.size(), 1u) << tail;
    EXPECT_EQ(j.committed.count(5), 0u) << tail;
  }
  const auto cut_header = write_file("j3", "{\"plan\": \"ab");  // cut inside the header
  EXPECT_FALSE(Journal::read(cut_header, 10).header);
}

TEST(Journal, DamagedLinesNameFileAndLine) {
  auto expect_error = [](const std::string& text, const std::string& where) {
    const auto p = write_file("j4", text);
    try {
      Journal::read(p, 10);
      ADD_FAILURE() << "no error for: " << text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(p + ":" + where), std::string::npos) << e.what();
    }
  };
  expect_error(std::string(kHeader) + "garbage\n", "2: not a journal record");
  expect_error(std::string(kHeader) + "{\"case_id\": x, \"status\": 0}\n", "2: expected");
  expect_error(std::string(kHeader) + "{\"case_id\": 1, \"status\": 0}\n{\"case_id\": 2, \"status\": 7}\n",
               "3: status must be 0 (ok) or 1 (failed)");
  expect_error("{\"case_id\": 1, \"status\": 0}\n", "1: not a rotorsweep journal");
}

// Lines outside the plan are never trusted; blank lines (older versions appended one per resume)
// are skipped.
TEST(Journal, OutOfPlanAndBlankLines) {
  const auto p = write_file("j5", std::string(kHeader) + "\n{\"case_id\": 99, \"status\": 0}\n\n" +
                                      "{\"case_id\": 9, \"status\": 1}\n");
  const auto j = Journal::read(p, 10);
  ASSERT_EQ(j.committed.size(), 1u);
  EXPECT_EQ(j.committed.at(9), 1);
}

// rewrite() replaces the file whole with one line per case, sorted, and appends after it.
TEST(Journal, RewriteThenCommit) {
  const auto p = rs::test::scratch_path("j6").string();
  {
    Journal j = Journal::rewrite(p, JournalHeader{"fp", "run", 8}, {{5, 1}, {2, 0}});
    j.commit({{7, 0}});
  }
  std::ifstream in(p);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text,
            "{\"plan\": \"fp\", \"run\": \"run\", \"cases\": 8}\n{\"case_id\": 2, \"status\": 0}\n"
            "{\"case_id\": 5, \"status\": 1}\n{\"case_id\": 7, \"status\": 0}\n");
  EXPECT_THROW(Journal::create(p, JournalHeader{"fp", "run", 8}), std::runtime_error);  // exists
}

}  // namespace
