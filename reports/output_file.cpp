#include "reports/output_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include "studies/input/input_error.hpp"

namespace ergopop::reports {

namespace {

// The temporary files being written, for the signal handler: fixed buffers (no allocation in the handler),
// one slot per concurrent write_output_file, each with a lock-free state (async-signal-safe to read). A slot
// is `pending` only while its file exists; it changes state with SIGINT and SIGTERM blocked in its thread.
constexpr std::size_t kMaxTemporaryPath = 4096;
constexpr std::size_t kTemporarySlots = 16;
enum SlotState : int { slot_free = 0, slot_claimed = 1, slot_pending = 2 };
struct TemporarySlot {
  std::atomic<int> state{slot_free};
  std::array<char, kMaxTemporaryPath> path{};
};
std::array<TemporarySlot, kTemporarySlots> g_slots;
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler reads the slot states");

// Blocks SIGINT and SIGTERM in this thread for its lifetime, so that creating or publishing the temporary
// file and recording it happen together with respect to the handler.
class InterruptsBlocked {
 public:
  InterruptsBlocked() {
    sigset_t blocked;
    sigemptyset(&blocked);
    sigaddset(&blocked, SIGINT);
    sigaddset(&blocked, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &blocked, &previous_);
  }
  ~InterruptsBlocked() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
  InterruptsBlocked(const InterruptsBlocked&) = delete;
  InterruptsBlocked& operator=(const InterruptsBlocked&) = delete;

 private:
  sigset_t previous_{};
};

std::string system_error(const std::string& path, const std::string& what, int error) {
  return path + ": " + what + ": " + std::strerror(error);
}

std::string folder_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string name_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The target as lstat sees it (a symlink is not followed); false if nothing is there.
bool look_at_target(const std::string& path, struct stat& info) {
  if (::lstat(path.c_str(), &info) == 0) return true;
  if (errno == ENOENT) return false;
  throw studies::InputError(system_error(path, "cannot examine the output file", errno));
}

void write_all(int fd, const std::string& contents, const std::string& path) {
  std::size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(system_error(path, "cannot write the output file", errno));
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) throw std::runtime_error(system_error(path, "cannot write the output file", errno));
}

TemporarySlot& claim_slot(const std::string& path) {
  for (TemporarySlot& slot : g_slots) {
    int expected = slot_free;
    if (slot.state.compare_exchange_strong(expected, slot_claimed)) return slot;
  }
  throw std::runtime_error(path + ": more than " + std::to_string(kTemporarySlots) +
                           " output files written at once");
}

// Moves the temporary file to `path` only if nothing is there. renameat2 does it in one step; on a file
// system without RENAME_NOREPLACE, link() refuses an existing name just as atomically.
void publish_without_replacing(const char* temporary, const std::string& path) {
  if (::renameat2(AT_FDCWD, temporary, AT_FDCWD, path.c_str(), RENAME_NOREPLACE) == 0) return;
  int error = errno;
  if (error == EINVAL || error == ENOSYS) {
    if (::link(temporary, path.c_str()) == 0) {
      ::unlink(temporary);
      return;
    }
    error = errno;
  }
  if (error == EEXIST)
    throw studies::InputError(path + ": file exists (created while this run was computing); pass --force " +
                              "to overwrite it");
  throw std::runtime_error(system_error(path, "cannot publish the output file", error));
}

mode_t new_file_mode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return static_cast<mode_t>(0666) & ~mask;
}

}  // namespace

void check_output_target(const std::string& path, bool force) {
  if (path.empty()) throw studies::InputError("--output: expected a file name, got an empty one");
  if (name_of(path).empty() || name_of(path) == "." || name_of(path) == "..")
    throw studies::InputError(path + ": expected a file name, got a folder");
  const std::string folder = folder_of(path);
  struct stat info {};
  if (::stat(folder.c_str(), &info) != 0 || !S_ISDIR(info.st_mode))
    throw studies::InputError(path + ": no such directory " + folder);
  if (!look_at_target(path, info)) return;
  if (!force) throw studies::InputError(path + ": file exists; pass --force to overwrite it");
  if (!S_ISREG(info.st_mode))
    throw studies::InputError(path + ": not a regular file (a directory, symlink, FIFO or device); --force " +
                              "replaces regular files only");
}

void write_output_file(const std::string& path, const std::string& contents, bool force) {
  check_output_target(path, force);
  const std::string pattern = folder_of(path) + "/." + name_of(path) + ".XXXXXX";
  if (pattern.size() >= kMaxTemporaryPath) throw studies::InputError(path + ": path too long");
  TemporarySlot& slot = claim_slot(path);
  int fd = -1;
  {
    const InterruptsBlocked blocked;
    std::memcpy(slot.path.data(), pattern.c_str(), pattern.size() + 1);
    // mkstemp: a fresh name, created with O_EXCL, mode 0600; never a file or link already there.
    fd = ::mkstemp(slot.path.data());
    if (fd < 0) {
      const int error = errno;
      slot.state = slot_free;
      throw std::runtime_error(system_error(path, "cannot create a temporary file beside it", error));
    }
    slot.state = slot_pending;
  }
  const std::string temporary(slot.path.data());
  try {
    struct stat existing {};
    const bool replacing = force && look_at_target(path, existing);
    const mode_t mode = replacing ? (existing.st_mode & 07777) : new_file_mode();
    // The replacement keeps the replaced file's owner and group, as an edit in place would (root may give
    // it any owner; another user can only when the owner is theirs and the group one of theirs, and a
    // replacement that would change hands is refused). Before fchmod: a change of owner clears set-id bits.
    if (replacing && ::fchown(fd, existing.st_uid, existing.st_gid) != 0)
      throw std::runtime_error(system_error(path,
                                            "cannot keep the owner (uid " + std::to_string(existing.st_uid) +
                                                ") and group (gid " + std::to_string(existing.st_gid) +
                                                ") of the file it replaces",
                                            errno));
    if (::fchmod(fd, mode) != 0)
      throw std::runtime_error(system_error(path, "cannot set the output file's mode", errno));
    write_all(fd, contents, path);
    const int closed = ::close(fd);
    fd = -1;
    if (closed != 0) throw std::runtime_error(system_error(path, "cannot write the output file", errno));
    const InterruptsBlocked blocked;  // the name is published and forgotten together
    if (force) {
      // Between the check and here something else may have taken the name: look again, never replace a
      // non-regular file.
      if (look_at_target(path, existing) && !S_ISREG(existing.st_mode))
        throw studies::InputError(path + ": not a regular file; --force replaces regular files only");
      if (::rename(temporary.c_str(), path.c_str()) != 0)
        throw std::runtime_error(system_error(path, "cannot publish the output file", errno));
    } else {
      publish_without_replacing(temporary.c_str(), path);
    }
    slot.state = slot_free;  // published: nothing to remove any more
  } catch (...) {
    if (fd >= 0) ::close(fd);
    const InterruptsBlocked blocked;
    ::unlink(temporary.c_str());
    slot.state = slot_free;
    throw;
  }
}

void write_standard_output(std::string_view text) {
  errno = 0;
  const bool written = std::fwrite(text.data(), 1, text.size(), stdout) == text.size();
  if (!written || std::fflush(stdout) != 0) {
    const int error = errno;
    throw std::runtime_error(std::string("standard output: cannot write the result: ") +
                             (error != 0 ? std::strerror(error) : "write error"));
  }
}

void remove_pending_temporary_file() noexcept {
  for (TemporarySlot& slot : g_slots)
    if (slot.state.load() == slot_pending) ::unlink(slot.path.data());
}

}  // namespace ergopop::reports
