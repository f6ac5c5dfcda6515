// `ergopop strength`: one person's published joint strengths (Anderson 2007, Harbo 2012) at a posture.
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "app/commands.hpp"
#include "app/option_checks.hpp"
#include "models/anthropometric_population.hpp"
#include "models/person_strength.hpp"
#include "reports/output_file.hpp"
#include "reports/strength_report.hpp"
#include "studies/input/anthropometry_ranges.hpp"
#include "studies/input/posture_file.hpp"
#include "studies/input/reporting_times.hpp"
#include "studies/input/study_parser.hpp"
#include "studies/pipeline/phase_fatigue.hpp"
#include "studies/pipeline/phase_task_model.hpp"
#include "studies/pipeline/static_task_model.hpp"
#include "studies/runs/percent_capable.hpp"

namespace ergopop::app {
namespace {

struct StrengthOptions {
  std::string sex = "male";
  double age_years = 40.0;
  double stature_m = models::kProjectReferenceMale.stature_m;
  double mass_kg = models::kProjectReferenceMale.mass_kg;
  std::string posture_file;
  std::string format = "table";
  std::string study;
  std::uint64_t workers = 100000;
};

// --study: the population's strengths at the study's posture (a task of phases: at each worker's worst step
// of the cycle), over its first `workers` workers.
void run_study_strength(const StrengthOptions& options) {
  studies::Study study = studies::resolve_study(options.study);
  study.workers = options.workers;
  std::vector<studies::CapableJoint> joints;
  if (study.task.phases.empty()) {
    const studies::StaticTaskModel model(study);
    joints = studies::percent_capable(study, model, study.workers);
  } else {
    const studies::PhaseTaskModel model(study);
    const std::vector<double> times_s = studies::reporting_times(study.task);
    const studies::PhaseFatigueEvaluator phases(study, model, times_s);
    joints = studies::percent_capable_over_cycle(study, phases, study.workers);
  }
  const std::string text = options.format == "json" ? reports::render_study_strength_json(study, joints)
                                                    : reports::render_study_strength_table(study, joints);
  reports::write_standard_output(text);
}

void run_strength(const StrengthOptions& options) {
  if (!options.study.empty()) {
    run_study_strength(options);
    return;
  }
  models::Person person;
  person.sex = models::parse_sex(options.sex);
  person.age_years = options.age_years;
  person.stature_m = options.stature_m;
  person.mass_kg = options.mass_kg;
  studies::TaskState state;
  if (!options.posture_file.empty()) state = studies::load_task_state_file(options.posture_file);
  const std::vector<models::PersonStrengthRow> rows =
      models::person_strengths(person, state.angle_rad, state.velocity_rad_s);
  const std::string text = options.format == "json" ? reports::render_strength_json(person, rows)
                                                    : reports::render_strength_table(person, rows);
  reports::write_standard_output(text);
}

}  // namespace

void add_strength_command(CLI::App& app) {
  auto options = std::make_shared<StrengthOptions>();
  auto* cmd = app.add_subcommand(
      "strength", "Print one person's published joint strengths (Anderson 2007, Harbo 2012) at a posture");
  cmd->add_option("--sex", options->sex, "male or female (default male)")
      ->check(CLI::IsMember({"male", "female"}));
  cmd->add_option("--age", options->age_years, "Age in years (default 40)")->check(decimal_in(15.0, 90.0));
  cmd->add_option("--stature", options->stature_m, "Stature in metres (default 1.759)")
      ->check(decimal_in(studies::kMinStature_m, studies::kMaxStature_m));
  cmd->add_option("--mass", options->mass_kg, "Body mass in kg (default 78.9)")
      ->check(decimal_in(studies::kMinMass_kg, studies::kMaxMass_kg));
  cmd->add_option("--posture", options->posture_file,
                  "YAML posture file (posture_deg, velocity_deg_s); default: standing, at rest");
  cmd->add_option("--format", options->format, "Output format")->check(CLI::IsMember({"table", "json"}));
  auto* study =
      cmd->add_option("--study", options->study,
                      "Study file or built-in name: its population's published strengths at its posture");
  cmd->add_option("--workers", options->workers,
                  "Workers of the study's population to evaluate (default 100000)")
      ->check(whole_number_in(1, 20'000'000))
      ->needs(study);
  for (const char* person_option : {"--sex", "--age", "--stature", "--mass", "--posture"})
    study->excludes(cmd->get_option(person_option));
  cmd->callback([options] { run_strength(*options); });
}

}  // namespace ergopop::app
