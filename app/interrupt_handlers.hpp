#pragma once
// What ergopop does on SIGINT, SIGTERM and SIGPIPE (docs/cli.md, "Exit codes").

namespace ergopop::app {

// SIGINT and SIGTERM: remove the temporary output file if one is being written, say so on standard error
// and exit at once with 128 + the signal (130, 143); nothing the run computed is kept. SIGPIPE is ignored,
// so that a closed pipe makes the write to standard output fail and the command exit 1 with a message.
void install_interrupt_handlers();

}  // namespace ergopop::app
