// `ergopop validate [STUDY] [--cohorts N] [--seed S] [--threads T] [--format md|json] [--output FILE]
// [--report FILE.html] [--force] [--quiet]`: simulated cohorts of the study's experiment against its measured
// cohort (studies/runs/validation.hpp). Default study: the built-in validation_40_workers.
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "app/commands.hpp"
#include "app/option_checks.hpp"
#include "app/output_options.hpp"
#include "reports/html_report.hpp"
#include "reports/output_file.hpp"
#include "reports/validation_report.hpp"
#include "studies/input/input_error.hpp"
#include "studies/input/study_parser.hpp"
#include "studies/runs/study_size.hpp"

namespace ergopop::app {

namespace {

constexpr const char* kDefaultValidationStudy = "validation_40_workers";
constexpr std::uint64_t kMaxCohorts = studies::kMaxValidationCohorts;

struct ValidateArguments {
  std::string study{kDefaultValidationStudy};
  std::uint64_t cohorts = 0;
  std::uint64_t seed = 0;
  unsigned threads = 0;
  std::string format = "md";
  std::string output;
  std::string report;  // the HTML report, besides the text output
  bool force = false;
  bool quiet = false;
};

void validate(const ValidateArguments& args, const CLI::App& cmd) {
  // Before a long run: a refused target is refused now, not after it.
  check_output_options(args.output, args.report, args.force);
  studies::Study study = studies::resolve_study(args.study);
  if (!study.validation)
    throw studies::InputError(study.source + ": the study has no validation section; expected one like " +
                              "the built-in " + kDefaultValidationStudy);
  if (cmd.count("--cohorts") > 0) study.validation->cohorts = args.cohorts;
  if (cmd.count("--seed") > 0) study.seed = args.seed;
  studies::check_validation_size(study);
  engine::RunOptions options;
  options.threads = args.threads;
  options.show_progress = !args.quiet;
  const studies::ValidationResult result = studies::run_validation(study, options);
  const std::string text = args.format == "json" ? reports::render_validation_json(result)
                                                 : reports::render_validation_markdown(result);
  if (!args.report.empty())
    reports::write_output_file(args.report, reports::render_validation_html(result), args.force);
  if (args.output.empty()) {
    reports::write_standard_output(text);
  } else {
    reports::write_output_file(args.output, text, args.force);
  }
}

}  // namespace

void add_validate_command(CLI::App& app) {
  auto args = std::make_shared<ValidateArguments>();
  CLI::App* cmd = app.add_subcommand(
      "validate", "Compare simulated cohorts with a measured experiment (default: the paper's 40 workers)");
  cmd->add_option("study", args->study, "Study file (YAML) with a validation section, or a built-in study")
      ->capture_default_str();
  cmd->add_option("--cohorts", args->cohorts, "Number of simulated cohorts (default: the study's)")
      ->check(whole_number_in(std::uint64_t{1}, kMaxCohorts));
  cmd->add_option("--seed", args->seed, "Random seed (default: the study's)")
      ->check(whole_number_in(0, std::numeric_limits<std::uint64_t>::max()));
  cmd->add_option("--threads", args->threads, "Threads (0 = all cores); results do not depend on it")
      ->check(whole_number_in(0U, 1024U))
      ->capture_default_str();
  cmd->add_option("--format", args->format, "Output format: md or json")
      ->check(CLI::IsMember({"md", "json"}))
      ->capture_default_str();
  cmd->add_option("--output", args->output, "Write to this file instead of standard output");
  cmd->add_option("--report", args->report, "Also write the HTML report (figures, every table) to this file");
  cmd->add_flag("--force", args->force, "Overwrite --output and --report if they exist");
  cmd->add_flag("--quiet", args->quiet, "No progress bar");
  cmd->callback([args, cmd] { validate(*args, *cmd); });
}

}  // namespace ergopop::app
