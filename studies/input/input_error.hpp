#pragma once
// The one error type for bad input: a study, posture or motion file, a built-in study name, or a command-line
// value that the parsers or the study's checks refuse. `ergopop` exits 2 for it and 1 for any other failure
// (I/O, resources), so the type, not the wording of a message, decides the exit code (docs/cli.md).
#include <stdexcept>
#include <string>

namespace ergopop::studies {

// Derives from std::invalid_argument so that callers which only care that the input was refused can keep
// catching that.
class InputError : public std::invalid_argument {
 public:
  explicit InputError(const std::string& message) : std::invalid_argument(message) {}
};

}  // namespace ergopop::studies
