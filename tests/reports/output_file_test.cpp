// reports/output_file: the target checked before the run, the temporary file made by mkstemp (never through
// a link placed beside the target), publication that never replaces without force, force only over regular
// files and keeping their mode, owner and group, and nothing left behind. Each case fails under the previous
// implementation (a predictable ".<name>.tmp<pid>" opened with truncation, exists() before the run and
// rename() after it).
#include "reports/output_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "studies/input/input_error.hpp"
#include "tests/support/private_temp_folder.hpp"

namespace ergopop::reports {
namespace {

namespace fs = std::filesystem;

class OutputFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test_support::private_temp_folder().path() /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  // Names in the folder other than `keep`: a temporary file left behind would show here.
  [[nodiscard]] std::vector<std::string> others(const std::vector<std::string>& keep) const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) {
      const std::string name = entry.path().filename().string();
      if (std::find(keep.begin(), keep.end(), name) == keep.end()) names.push_back(name);
    }
    return names;
  }
  static mode_t mode_of(const fs::path& path) {
    struct stat info {};
    EXPECT_EQ(::lstat(path.c_str(), &info), 0);
    return info.st_mode & 07777;
  }

  fs::path dir_;
};

TEST_F(OutputFileTest, WritesTheWholeContentsAndLeavesNothingElse) {
  const fs::path target = dir_ / "result.md";
  write_output_file(target.string(), "all of it\n", false);
  EXPECT_EQ(read(target), "all of it\n");
  EXPECT_TRUE(others({"result.md"}).empty());
}

TEST_F(OutputFileTest, NewFileGetsTheUmaskedDefaultMode) {
  const mode_t previous = ::umask(027);
  write_output_file((dir_ / "result.md").string(), "x", false);
  ::umask(previous);
  EXPECT_EQ(mode_of(dir_ / "result.md"), static_cast<mode_t>(0640));  // 0666 & ~027
}

TEST_F(OutputFileTest, NeverWritesThroughALinkAtTheOldTemporaryName) {
  // The name the previous implementation used for this process; a link there made it write into `victim`.
  const fs::path victim = dir_ / "victim.txt";
  { std::ofstream(victim) << "someone else's file\n"; }
  fs::create_symlink(victim, dir_ / (".result.md.tmp" + std::to_string(::getpid())));
  write_output_file((dir_ / "result.md").string(), "the result\n", false);
  EXPECT_EQ(read(victim), "someone else's file\n");
  EXPECT_EQ(read(dir_ / "result.md"), "the result\n");
}

TEST_F(OutputFileTest, ExistingFileIsRefusedBeforeTheRunWithoutForce) {
  const fs::path target = dir_ / "notes.md";
  { std::ofstream(target) << "the user's notes\n"; }
  EXPECT_THROW(check_output_target(target.string(), false), studies::InputError);
  EXPECT_THROW(write_output_file(target.string(), "x", false), studies::InputError);
  EXPECT_EQ(read(target), "the user's notes\n");
  EXPECT_NO_THROW(check_output_target(target.string(), true));
}

TEST_F(OutputFileTest, DanglingSymlinkCountsAsExisting) {
  const fs::path target = dir_ / "result.md";
  fs::create_symlink(dir_ / "nowhere", target);
  EXPECT_THROW(check_output_target(target.string(), false), studies::InputError);
  EXPECT_THROW(check_output_target(target.string(), true), studies::InputError);  // not a regular file
  EXPECT_FALSE(fs::exists(dir_ / "nowhere"));
}

TEST_F(OutputFileTest, MissingFolderIsRefusedBeforeTheRun) {
  EXPECT_THROW(check_output_target((dir_ / "no_such_folder" / "r.md").string(), false), studies::InputError);
  EXPECT_THROW(check_output_target((dir_ / "sub" / "").string(), false), studies::InputError);
  EXPECT_THROW(check_output_target("", false), studies::InputError);
}

TEST_F(OutputFileTest, ForceRefusesAFifoAndLeavesItAFifo) {
  const fs::path fifo = dir_ / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THROW(check_output_target(fifo.string(), true), studies::InputError);
  EXPECT_THROW(write_output_file(fifo.string(), "x", true), studies::InputError);
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_TRUE(others({"pipe"}).empty());
}

TEST_F(OutputFileTest, ForceRefusesASymlinkToARegularFile) {
  const fs::path real = dir_ / "real.md";
  { std::ofstream(real) << "kept\n"; }
  fs::create_symlink(real, dir_ / "link.md");
  EXPECT_THROW(write_output_file((dir_ / "link.md").string(), "x", true), studies::InputError);
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.md"));
  EXPECT_EQ(read(real), "kept\n");
}

TEST_F(OutputFileTest, ForceKeepsAPrivateFilePrivate) {
  const fs::path target = dir_ / "private.md";
  { std::ofstream(target) << "old\n"; }
  fs::permissions(target, fs::perms::owner_read | fs::perms::owner_write);
  write_output_file(target.string(), "new\n", true);
  EXPECT_EQ(read(target), "new\n");
  EXPECT_EQ(mode_of(target), static_cast<mode_t>(0600));
  EXPECT_TRUE(others({"private.md"}).empty());
}

// As root (the CI container), a file of another user (uid 12345, gid 23456) replaced with --force keeps its
// owner and group; the previous implementation left it root's.
TEST_F(OutputFileTest, ForceKeepsTheOwnerAndGroupOfAnotherUsersFile) {
  const fs::path target = dir_ / "theirs.md";
  { std::ofstream(target) << "old\n"; }
  constexpr uid_t kOwner = 12345;
  constexpr gid_t kGroup = 23456;
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to give the file to another user";
  ASSERT_EQ(::chown(target.c_str(), kOwner, kGroup), 0);
  fs::permissions(target, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  write_output_file(target.string(), "new\n", true);
  EXPECT_EQ(read(target), "new\n");
  struct stat info {};
  ASSERT_EQ(::lstat(target.c_str(), &info), 0);
  EXPECT_EQ(info.st_uid, kOwner);
  EXPECT_EQ(info.st_gid, kGroup);
  EXPECT_EQ(info.st_mode & 07777, static_cast<mode_t>(0640));
  EXPECT_TRUE(others({"theirs.md"}).empty());
}

TEST_F(OutputFileTest, OfTwoConcurrentPublishesWithoutForceExactlyOneWins) {
  // Both pass the check before either publishes (the barrier), as two long runs started together would.
  for (int round = 0; round < 20; ++round) {
    const fs::path target = dir_ / ("race" + std::to_string(round) + ".md");
    std::atomic<int> ready{0};
    std::atomic<int> won{0};
    std::atomic<int> refused{0};
    std::string winner;
    const auto writer = [&](const std::string& text) {
      check_output_target(target.string(), false);
      ++ready;
      while (ready.load() < 2) {
      }
      try {
        write_output_file(target.string(), text, false);
        ++won;
        winner = text;
      } catch (const studies::InputError&) {
        ++refused;
      }
    };
    std::thread a(writer, std::string(100000, 'a'));
    std::thread b(writer, std::string(100000, 'b'));
    a.join();
    b.join();
    EXPECT_EQ(won.load(), 1) << "round " << round;
    EXPECT_EQ(refused.load(), 1) << "round " << round;
    EXPECT_EQ(read(target), winner);
  }
  std::vector<std::string> keep;
  for (int round = 0; round < 20; ++round) keep.push_back("race" + std::to_string(round) + ".md");
  EXPECT_TRUE(others(keep).empty());
}

}  // namespace
}  // namespace ergopop::reports
