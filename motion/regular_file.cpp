#include "motion/regular_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string_view>

namespace ergopop::motion {
namespace {

// What a path that is not a regular file is, in words.
std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string open_failure(int error) {
  if (error == ENOENT) return "no such file";
  if (error == ELOOP) return "a symbolic-link loop (too many levels of symbolic links)";
  if (error == EACCES) return "permission denied";
  if (error == ENOTDIR) return "a folder on the path is not a folder";
  if (error == ENAMETOOLONG) return "the name is too long";
  return std::string("cannot open: ") + std::strerror(error);
}

// Closes the descriptor on every way out.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  [[nodiscard]] int get() const { return fd_; }

 private:
  int fd_;
};

// The length of the valid multi-byte UTF-8 sequence `s` starts with (RFC 3629: no overlong forms, no
// surrogates, at most U+10FFFF), or 1 for a single byte, valid or not.
std::size_t utf8_sequence_length(std::string_view s) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char lead = byte(0);
  const std::size_t length = lead >= 0xF0 && lead <= 0xF4 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC2 ? 2 : 1;
  if (lead < 0xC2 || lead > 0xF4 || s.size() < length) return 1;
  for (std::size_t k = 1; k < length; ++k)
    if ((byte(k) & 0xC0) != 0x80) return 1;
  const unsigned char second = byte(1);
  if (lead == 0xE0 && second < 0xA0) return 1;   // overlong
  if (lead == 0xED && second >= 0xA0) return 1;  // surrogate
  if (lead == 0xF0 && second < 0x90) return 1;   // overlong
  if (lead == 0xF4 && second >= 0x90) return 1;  // past U+10FFFF
  return length;
}

}  // namespace

std::string read_regular_file(const std::string& path, long long max_bytes, const std::string& expected) {
  // O_NONBLOCK: opening a FIFO with no writer would otherwise wait forever before the check below could
  // refuse it. The kind is then taken from the descriptor itself, so the file checked is the file read.
  const Descriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) throw std::invalid_argument(path + ": " + open_failure(errno) + "; " + expected);
  struct stat info {};
  if (::fstat(fd.get(), &info) != 0) throw std::runtime_error(path + ": cannot stat the file");
  if (!S_ISREG(info.st_mode))
    throw std::invalid_argument(path + ": " + kind_of(info.st_mode) + ", not a regular file; " + expected);
  const std::string too_large = "; a file read here holds at most " + std::to_string(max_bytes) + " bytes";
  if (info.st_size > max_bytes)
    throw std::invalid_argument(path + ": " + std::to_string(info.st_size) + " bytes" + too_large);
  // Read to the end rather than st_size bytes (a file may grow, /proc reports 0), never past the limit.
  std::string text;
  text.reserve(static_cast<std::size_t>(info.st_size));
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd.get(), buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::runtime_error(path + ": error while reading the file: " + std::strerror(errno));
    if (n == 0) break;
    if (static_cast<long long>(text.size()) + n > max_bytes)
      throw std::invalid_argument(path + ": more than " + std::to_string(max_bytes) + " bytes" + too_large);
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

std::string escaped_for_message(std::string_view text) {
  std::string out;
  std::size_t i = 0;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") {
    out = "<byte-order mark>";
    i = 3;
  }
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    const std::size_t length = utf8_sequence_length(text.substr(i));
    if (length > 1) {
      out += text.substr(i, length);
      i += length;
      continue;
    }
    if (c == '\0') {
      out += "\\0";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\n') {
      out += "\\n";
    } else if (c < 0x20 || c >= 0x7F) {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
    ++i;
  }
  return out;
}

}  // namespace ergopop::motion
