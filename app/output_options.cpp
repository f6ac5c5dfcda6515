#include "app/output_options.hpp"

#include <limits.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "reports/output_file.hpp"
#include "studies/input/input_error.hpp"

namespace ergopop::app {
namespace {

// The written file's temporary sibling is "." + name + ".XXXXXX" (reports/output_file.cpp).
constexpr std::size_t kTemporaryNameExtra = 8;

std::string folder_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

void check_folder_writable(const std::string& option, const std::string& path, const std::string& folder) {
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    throw studies::InputError(path + ": cannot write into the folder " + folder + " (" +
                              std::strerror(errno) + "); expected a writable folder for " + option);
}

void check_target(const std::string& option, const std::string& path, bool force) {
  reports::check_output_target(path, force);
  const std::string folder = folder_of(path);
  const std::size_t slash = path.find_last_of('/');
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  long name_max = ::pathconf(folder.c_str(), _PC_NAME_MAX);
  if (name_max <= 0) name_max = NAME_MAX;
  if (name.size() + kTemporaryNameExtra > static_cast<std::size_t>(name_max))
    throw studies::InputError(
        path + ": the file name is " + std::to_string(name.size()) + " bytes; " + option + " takes at most " +
        std::to_string(static_cast<std::size_t>(name_max) - kTemporaryNameExtra) +
        " (the folder's limit less the temporary file's " + std::to_string(kTemporaryNameExtra) + ")");
  check_folder_writable(option, path, folder);
}

// Whether the two paths name one file: the same text once resolved, or the same existing file.
bool same_file(const std::string& a, const std::string& b) {
  std::error_code error;
  const auto resolved_a = std::filesystem::weakly_canonical(a, error);
  if (error) return a == b;
  const auto resolved_b = std::filesystem::weakly_canonical(b, error);
  if (error) return a == b;
  return resolved_a == resolved_b;
}

}  // namespace

void check_output_options(const std::string& output, const std::string& report, bool force,
                          bool output_is_folder) {
  if (!output.empty() && !report.empty() && same_file(output, report))
    throw studies::InputError("--output and --report both name " + report +
                              "; expected two different files (the report would be overwritten)");
  if (!output.empty()) {
    if (output_is_folder) {
      std::error_code error;
      if (std::filesystem::is_directory(output, error)) check_folder_writable("--output", output, output);
    } else {
      check_target("--output", output, force);
    }
  }
  if (!report.empty()) check_target("--report", report, force);
}

}  // namespace ergopop::app
