#pragma once
// The exit codes of ergopop, one convention for every command (docs/cli.md, "Exit codes").
#include <csignal>

namespace ergopop::app {

inline constexpr int kExitSuccess = 0;
// A failure at run time that the input did not cause: I/O (a full disk, a closed pipe), memory.
inline constexpr int kExitRuntimeFailure = 1;
// Bad input of any kind: a command-line option, a study, posture or motion file (studies::InputError).
inline constexpr int kExitInputError = 2;
// Interrupted: 128 + the signal, as shells report it (app/interrupt_handlers.hpp).
inline constexpr int kExitInterrupted = 128 + SIGINT;  // 130
inline constexpr int kExitTerminated = 128 + SIGTERM;  // 143

}  // namespace ergopop::app
