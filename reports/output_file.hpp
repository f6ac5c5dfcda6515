#pragma once
// Writing a finished output where the user asked: all or nothing, and never over an existing file
// unless told to.
#include <string>

namespace ergopop::reports {

// Writes `contents` to `path` through a temporary file in the same directory renamed into place,
// so a failure leaves no partial file. Throws std::invalid_argument if `path` exists and
// `overwrite` is false, and std::runtime_error if it cannot be written.
void write_output_file(const std::string& path, const std::string& contents, bool overwrite);

}  // namespace ergopop::reports
