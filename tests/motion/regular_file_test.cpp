// The one reader of the user's files (motion/regular_file.hpp): only a regular file, at most its limit, and
// a message saying what the path is otherwise; and the escaping of a file's bytes quoted in a message.
#include "motion/regular_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "tests/support/private_temp_folder.hpp"

namespace ergopop::motion {
namespace {

std::string error_of(const std::string& path, long long max_bytes = 100) {
  try {
    read_regular_file(path, max_bytes, "expected a test file");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(RegularFile, ReadsARegularFileAndASymlinkToOne) {
  const auto& folder = test_support::private_temp_folder();
  std::ofstream(folder.file("a.txt"), std::ios::binary) << std::string("one\0two", 7);
  std::filesystem::create_symlink(folder.file("a.txt"), folder.file("link.txt"));
  EXPECT_EQ(read_regular_file(folder.file("a.txt"), 7, ""), std::string("one\0two", 7));
  EXPECT_EQ(read_regular_file(folder.file("link.txt"), 7, ""), std::string("one\0two", 7));
}

TEST(RegularFile, SaysWhatAPathThatIsNotARegularFileIs) {
  const auto& folder = test_support::private_temp_folder();
  const std::string fifo = folder.file("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::filesystem::create_symlink(folder.file("loop_b"), folder.file("loop_a"));
  std::filesystem::create_symlink(folder.file("loop_a"), folder.file("loop_b"));
  const std::string dir = folder.path().string();
  EXPECT_EQ(error_of(dir), dir + ": a directory, not a regular file; expected a test file");
  // Opened without blocking: a FIFO with no writer is refused at once, not waited on.
  EXPECT_EQ(error_of(fifo), fifo + ": a FIFO (named pipe), not a regular file; expected a test file");
  EXPECT_EQ(error_of("/dev/null"), "/dev/null: a character device, not a regular file; expected a test file");
  EXPECT_EQ(error_of(folder.file("loop_a")),
            folder.file("loop_a") +
                ": a symbolic-link loop (too many levels of symbolic links); expected a test file");
  EXPECT_EQ(error_of(folder.file("none")), folder.file("none") + ": no such file; expected a test file");
}

TEST(RegularFile, RefusesAFileOverItsLimit) {
  const auto& folder = test_support::private_temp_folder();
  std::ofstream(folder.file("big.txt")) << std::string(101, 'x');
  std::ofstream(folder.file("edge.txt")) << std::string(100, 'x');
  EXPECT_EQ(error_of(folder.file("big.txt")),
            folder.file("big.txt") + ": 101 bytes; a file read here holds at most 100 bytes");
  EXPECT_EQ(read_regular_file(folder.file("edge.txt"), 100, "").size(), 100U);
}

TEST(RegularFile, EscapesBadBytesAndNamesAByteOrderMark) {
  EXPECT_EQ(escaped_for_message(std::string("a\0b\tc\r\x01\x7F", 8)), "a\\0b\\tc\\r\\x01\\x7F");
  EXPECT_EQ(escaped_for_message("\xEF\xBB\xBFtime_s"), "<byte-order mark>time_s");
  // Valid UTF-8 stays as it is; a lone continuation byte, an overlong form and a surrogate are escaped.
  EXPECT_EQ(escaped_for_message("45\xC2\xB0 \xE2\x80\x94"), "45\xC2\xB0 \xE2\x80\x94");
  EXPECT_EQ(escaped_for_message("\x80\xC0\xAF\xED\xA0\x80"), "\\x80\\xC0\\xAF\\xED\\xA0\\x80");
}

}  // namespace
}  // namespace ergopop::motion
