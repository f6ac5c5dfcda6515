#pragma once
// The --output and --report targets of a command, checked before its run so that a run of minutes is not
// thrown away for a name: each as reports::check_output_target does (folder exists, no file there unless
// --force), and what only the write would otherwise find: the two naming the same file, a folder this user
// cannot write into, a name too long for the temporary file written beside it (reports/output_file.hpp).
// Throws studies::InputError (exit 2).
#include <string>

namespace ergopop::app {

// `output` or `report` may be empty (not given). `output` may be a folder (run's --output DIR/) when
// `output_is_folder`: then it is checked as a folder to write into.
void check_output_options(const std::string& output, const std::string& report, bool force,
                          bool output_is_folder = false);

}  // namespace ergopop::app
