// Outputs appear in full or not at all (base/atomic_file.h): a commit replaces the file, an
// abandoned or failed write leaves the old one and no temporary, and a process killed by
// SIGTERM mid-write leaves neither a truncated file nor its temporary.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include <sys/wait.h>
#include <unistd.h>

#include "base/atomic_file.h"
#include "base/text_file.h"

namespace fragcheck {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir() {
  fs::path d = fs::path(::testing::TempDir()) /
               ("fragcheck_atomic_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

size_t entries(const fs::path& d) { return size_t(std::distance(fs::directory_iterator(d), fs::directory_iterator())); }

TEST(AtomicFile, ACommitReplacesTheFileAndLeavesNoTemporary) {
  const fs::path d = fresh_dir();
  const std::string path = (d / "report.json").string();
  std::string error, text;
  ASSERT_TRUE(write_text_file(path, "old", &error)) << error;
  ASSERT_TRUE(write_text_file(path, "new contents", &error)) << error;
  ASSERT_TRUE(read_text_file(path, &text));
  EXPECT_EQ(text, "new contents");
  EXPECT_EQ(entries(d), 1u);
}

TEST(AtomicFile, TheTemporaryKeepsTheExtensionBesideTheTarget) {
  const fs::path d = fresh_dir();
  AtomicFile f((d / "out.png").string());
  EXPECT_EQ(fs::path(f.temp_path()).parent_path(), d);
  EXPECT_EQ(fs::path(f.temp_path()).extension(), ".png");  // image writers pick the format by it
}

TEST(AtomicFile, AnAbandonedWriteLeavesTheOldFile) {
  const fs::path d = fresh_dir();
  const std::string path = (d / "out.txt").string();
  std::string error, text;
  ASSERT_TRUE(write_text_file(path, "old", &error));
  {
    AtomicFile f(path);
    std::ofstream(f.temp_path()) << "half of it";
    // destroyed without commit(): the write failed somewhere
  }
  ASSERT_TRUE(read_text_file(path, &text));
  EXPECT_EQ(text, "old");
  EXPECT_EQ(entries(d), 1u);
  // A directory that does not exist: an error naming the file, nothing created.
  EXPECT_FALSE(write_text_file((d / "no" / "such.txt").string(), "x", &error));
  EXPECT_NE(error.find("such.txt"), std::string::npos) << error;
  EXPECT_EQ(entries(d), 1u);
}

TEST(AtomicFile, AProcessKilledMidWriteLeavesNeitherATruncatedFileNorItsTemporary) {
  const fs::path d = fresh_dir();
  const std::string path = (d / "image.exr").string();
  std::string error;
  ASSERT_TRUE(write_text_file(path, "the previous complete file", &error));
  pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    AtomicFile f(path);
    std::ofstream(f.temp_path()) << "truncat";
    ::kill(::getpid(), SIGTERM);  // interrupted before commit()
    _exit(0);                     // not reached
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
  std::string text;
  ASSERT_TRUE(read_text_file(path, &text));
  EXPECT_EQ(text, "the previous complete file");
  EXPECT_EQ(entries(d), 1u);  // the temporary was removed by the handler
}

}  // namespace
}  // namespace fragcheck
