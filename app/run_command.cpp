// `ergopop run [STUDY] [--workers N] [--seed S] [--threads T] [--format md|csv|json] [--output FILE]
// [--report FILE.html]`
#include <filesystem>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "app/commands.hpp"
#include "app/option_checks.hpp"
#include "app/output_options.hpp"
#include "reports/html_report.hpp"
#include "reports/output_file.hpp"
#include "reports/run_report.hpp"
#include "reports/run_table_files.hpp"
#include "studies/input/builtin_studies.hpp"
#include "studies/input/input_error.hpp"
#include "studies/input/study_parser.hpp"
#include "studies/runs/run_study.hpp"
#include "studies/runs/study_size.hpp"

namespace ergopop::app {

namespace {

struct RunArguments {
  std::string study{studies::kDefaultStudy};
  std::uint64_t workers = 0;  // 0: the study's own
  std::uint64_t seed = 0;
  bool seed_given = false;
  unsigned threads = 0;
  std::string format = "md";
  std::string output;
  std::string report;  // the HTML report, besides the text output
  bool force = false;
  bool quiet = false;
};

// `--output DIR/` (a trailing slash, or an existing directory): one CSV or JSON file per table. Every target
// is checked before the first is written, so that a refused overwrite leaves the directory as it was.
bool is_directory_output(const std::string& output) {
  return !output.empty() && (output.back() == '/' || std::filesystem::is_directory(output));
}

void write_table_directory(const std::string& dir, const std::vector<reports::TableFile>& files, bool force) {
  std::filesystem::create_directories(dir);
  for (const reports::TableFile& f : files)
    reports::check_output_target((std::filesystem::path(dir) / f.name).string(), force);
  for (const reports::TableFile& f : files)
    reports::write_output_file((std::filesystem::path(dir) / f.name).string(), f.contents, force);
}

void run(const RunArguments& args, const CLI::App& cmd) {
  const reports::OutputFormat format = reports::parse_output_format(args.format);
  const bool to_directory = is_directory_output(args.output);
  if (to_directory && format == reports::OutputFormat::markdown)
    throw studies::InputError(
        "--output " + args.output +
        " is a directory: that writes one file per table and needs --format csv or json");
  // Before a long run: every target a single path names is refused now, not after it.
  check_output_options(args.output, args.report, args.force, to_directory);
  studies::Study study = studies::resolve_study(args.study);
  if (cmd.count("--workers") > 0) study.workers = args.workers;
  if (cmd.count("--seed") > 0) study.seed = args.seed;
  studies::check_study_size(study, study.workers);
  engine::RunOptions options;
  options.threads = args.threads;
  options.show_progress = !args.quiet;
  const studies::RunResult result = studies::run_study(study, options, !args.report.empty());
  const std::string text = to_directory ? std::string() : reports::render(result, format);
  // The report first: a report that cannot be written then leaves no text output behind either.
  if (!args.report.empty())
    reports::write_output_file(args.report, reports::render_run_html(result), args.force);
  if (to_directory) {
    write_table_directory(args.output,
                          reports::render_table_files(result, format == reports::OutputFormat::csv
                                                                  ? reports::TableFileFormat::csv
                                                                  : reports::TableFileFormat::json),
                          args.force);
  } else if (args.output.empty()) {
    reports::write_standard_output(text);
  } else {
    reports::write_output_file(args.output, text, args.force);
  }
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArguments>();
  CLI::App* cmd =
      app.add_subcommand("run", "Run a study: the paper's percentile tables and the Monte Carlo population");
  cmd->add_option("study", args->study, "Study file (YAML), or the name of a built-in study")
      ->capture_default_str();
  cmd->add_option("--workers", args->workers, "Number of workers (default: the study's)")
      ->check(whole_number_in(1ULL, 10'000'000'000ULL));
  cmd->add_option("--seed", args->seed, "Random seed (default: the study's)")
      ->check(whole_number_in(0, std::numeric_limits<std::uint64_t>::max()));
  cmd->add_option("--threads", args->threads, "Threads (0 = all cores); results do not depend on it")
      ->check(whole_number_in(0U, 1024U))
      ->capture_default_str();
  cmd->add_option("--format", args->format, "Output format: md, csv or json")
      ->check(CLI::IsMember({"md", "csv", "json"}))
      ->capture_default_str();
  cmd->add_option(
      "--output", args->output,
      "Write to this file instead of standard output; with --format csv or json, a directory (DIR/) "
      "gets one file per table");
  cmd->add_option("--report", args->report,
                  "Also write the HTML report (figures, posture, every table) to this file, e.g. run.html");
  cmd->add_flag("--force", args->force, "Overwrite --output and --report if they exist");
  cmd->add_flag("--quiet", args->quiet, "No progress bar");
  cmd->callback([args, cmd] { run(*args, *cmd); });
}

}  // namespace ergopop::app
