#include "saphari/core/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>
#include <thread>

#include "saphari/core/diagnostic.hpp"

namespace saphari::core {
namespace {

namespace fs = std::filesystem;

class AtomicOutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::temp_directory_path() / ("saphari-atomic-" + std::to_string(::getpid()) + "-" +
                                              ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }
  std::string contents(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  std::size_t files_in_directory() {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(directory_), fs::directory_iterator()));
  }
  fs::path directory_;
};

TEST_F(AtomicOutputTest, CommitReplacesTheTargetWhole) {
  fs::path target = directory_ / "out.plan";
  std::ofstream(target) << "old";
  {
    AtomicOutput out(target.string());
    out.stream() << "new contents\n";
    EXPECT_EQ(contents(target), "old") << "the target must not change before commit";
    out.commit();
  }
  EXPECT_EQ(contents(target), "new contents\n");
  EXPECT_EQ(files_in_directory(), 1u);
}

TEST_F(AtomicOutputTest, CommitWithAFirstLineReplacesOnlyThatLine) {
  fs::path target = directory_ / "out.trace";
  {
    AtomicOutput out(target.string());
    out.stream() << "{\"trial_count\":100}\nline 2\nline 3\n";
    EXPECT_TRUE(out.commit_with_first_line("{\"trial_count\":2}"));
  }
  EXPECT_EQ(contents(target), "{\"trial_count\":2}\nline 2\nline 3\n");
  EXPECT_EQ(files_in_directory(), 1u) << "both temporary files are gone";
}

TEST_F(AtomicOutputTest, CommitWithAFirstLineOfAOneLineFile) {
  fs::path target = directory_ / "out.trace";
  {
    AtomicOutput out(target.string());
    out.stream() << "header\n";
    EXPECT_TRUE(out.commit_with_first_line("new header"));
  }
  EXPECT_EQ(contents(target), "new header\n");
}

TEST_F(AtomicOutputTest, WithoutCommitLeavesNoFileBehind) {
  fs::path target = directory_ / "out.plan";
  {
    AtomicOutput out(target.string());
    out.stream() << "partial";
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_EQ(files_in_directory(), 0u);
}

TEST_F(AtomicOutputTest, WithoutCommitKeepsTheOldTarget) {
  fs::path target = directory_ / "out.plan";
  std::ofstream(target) << "old";
  {
    AtomicOutput out(target.string());
    out.stream() << "partial";
  }
  EXPECT_EQ(contents(target), "old");
}

TEST_F(AtomicOutputTest, MissingDirectoryFailsBeforeAnyWork) {
  EXPECT_THROW(AtomicOutput((directory_ / "no" / "such" / "out.plan").string()), OutputError);
}

// Renaming over a FIFO (or /dev/null, as root) would replace the special file by a plain one.
TEST_F(AtomicOutputTest, WritesAFifoInPlaceInsteadOfReplacingIt) {
  fs::path fifo = directory_ / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = contents(fifo); });
  {
    AtomicOutput out(fifo.string());
    out.stream() << "through the pipe\n";
    out.commit();
  }
  reader.join();
  EXPECT_EQ(received, "through the pipe\n");
  EXPECT_TRUE(fs::is_fifo(fifo)) << "the FIFO must still be a FIFO";
  EXPECT_EQ(files_in_directory(), 1u);
}

TEST(ReadTextFile, RejectsABinaryFileWithThePositionOfTheNulByte) {
  fs::path path = fs::temp_directory_path() / ("saphari-binary-input-" + std::to_string(::getpid()) + ".hddl");
  {
    std::ofstream out(path, std::ios::binary);
    out << "(define\n  (x";
    out.put('\0');
  }
  try {
    read_text_file(path.string());
    FAIL() << "a binary file must be rejected";
  } catch (const InputError& error) {
    EXPECT_EQ(format(error.diagnostic()), path.string() + ":2:5: error: binary file: NUL byte where text was expected");
  }
  fs::remove(path);
}

std::string text_error(std::string_view text) {
  try {
    check_text(text, "t.hddl");
  } catch (const InputError& error) {
    return format(error.diagnostic());
  }
  return "";
}

// Found by fuzz/plan_fuzz.cpp: a name that is not UTF-8 was read, then writing the plan as JSON threw
// std::invalid_argument, an internal error (hatp-plan --format json exited 40 on such a problem).
TEST(CheckText, RefusesBytesThatAreNotUtf8AtTheirLineAndColumn) {
  EXPECT_EQ(text_error("(a\n (b\xff c"), "t.hddl:2:4: error: not UTF-8 text: byte 0xff where a character was expected");
  EXPECT_EQ(text_error("\xc3"), "t.hddl:1:1: error: not UTF-8 text: byte 0xc3 where a character was expected");
  EXPECT_EQ(text_error("\xc0\x80"), "t.hddl:1:1: error: not UTF-8 text: byte 0xc0 where a character was expected");
  EXPECT_EQ(text_error("\xed\xa0\x80"), "t.hddl:1:1: error: not UTF-8 text: byte 0xed where a character was expected");
  EXPECT_EQ(text_error("\xf4\x90\x80\x80"),
            "t.hddl:1:1: error: not UTF-8 text: byte 0xf4 where a character was expected");
  EXPECT_EQ(text_error(std::string_view("ab\0", 3)),
            "t.hddl:1:3: error: binary file: NUL byte where text was expected");
}

TEST(CheckText, AcceptsUtf8TextAndCountsColumnsInBytes) {
  EXPECT_EQ(text_error("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\xa4\x96\r\n"), "");
  EXPECT_EQ(text_error("\xc3\xa9\xff"), "t.hddl:1:3: error: not UTF-8 text: byte 0xff where a character was expected");
}

TEST(ReadTextFile, ReportsAMissingFile) {
  try {
    read_text_file("/nonexistent/saphari.hddl");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(format(error.diagnostic()),
              "/nonexistent/saphari.hddl: error: cannot open file: No such file or directory");
  }
}

}  // namespace
}  // namespace saphari::core
