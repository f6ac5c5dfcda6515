#pragma once
// Reading one of the user's input files (study, posture, motion, mapping) whole, safely: only a regular file
// (a symlink to one is followed), at most a stated number of bytes. A FIFO would block the run until someone
// writes to it, a directory reads as nothing, a device (/dev/zero) forever.
#include <string>
#include <string_view>

namespace ergopop::motion {

// The contents of `path`, at most `max_bytes` bytes (motion/input_limits.hpp). Throws std::invalid_argument
// (bad input) "PATH: ..." saying what the path is when it is not a regular file (no such file, a directory, a
// FIFO, a character or block device, a socket, a symbolic-link loop, no permission) or is too large, and
// std::runtime_error when a file that opened cannot be read (the system's failure, not the input's).
// `expected` ends the message of a path that is not a regular file ("expected a YAML file").
std::string read_regular_file(const std::string& path, long long max_bytes, const std::string& expected);

// `text` with every byte that is not printable ASCII or part of valid UTF-8 text written as an escape
// (\0, \t, \r, \xHH), and a byte-order mark at its start named: for quoting a file's bytes in a message.
std::string escaped_for_message(std::string_view text);

}  // namespace ergopop::motion
