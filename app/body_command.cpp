// `ergopop body`: prints the body model scaled to a stature and mass and, with a posture file, the joint
// torques of that state.
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "app/commands.hpp"
#include "app/option_checks.hpp"
#include "models/anthropometric_population.hpp"
#include "models/body_model.hpp"
#include "reports/body_report.hpp"
#include "reports/output_file.hpp"
#include "studies/input/anthropometry_ranges.hpp"
#include "studies/input/posture_file.hpp"

namespace ergopop::app {
namespace {

// 50th-percentile US civilian male of the NHANES-based set shipped with 3DSSPP (Chaffin, Andersson &
// Martin, Occupational Biomechanics, 1999): 175.9 cm, 78.9 kg.
constexpr double kDefaultStature_m = models::kProjectReferenceMale.stature_m;
constexpr double kDefaultMass_kg = models::kProjectReferenceMale.mass_kg;

struct BodyOptions {
  double stature_m = kDefaultStature_m;
  double mass_kg = kDefaultMass_kg;
  std::string posture_file;
  std::string format = "table";
  std::string support = "pelvis";
};

void run_body(const BodyOptions& options) {
  const models::BodyModel body = models::BodyModel::build({options.stature_m, options.mass_kg});
  std::optional<studies::TaskState> state;
  if (!options.posture_file.empty()) state = studies::load_task_state_file(options.posture_file);
  const models::BodySupport support = models::parse_body_support(options.support);
  const std::string text = options.format == "json" ? reports::render_body_json(body, state, support)
                                                    : reports::render_body_table(body, state, support);
  reports::write_standard_output(text);
}

}  // namespace

void add_body_command(CLI::App& app) {
  auto options = std::make_shared<BodyOptions>();
  auto* cmd =
      app.add_subcommand("body", "Print the body model scaled to a person, and joint torques for a posture");
  cmd->add_option("--stature", options->stature_m, "Stature in metres (default: 50th-percentile male, 1.759)")
      ->check(decimal_in(studies::kMinStature_m, studies::kMaxStature_m));
  cmd->add_option("--mass", options->mass_kg, "Body mass in kg (default: 50th-percentile male, 78.9)")
      ->check(decimal_in(studies::kMinMass_kg, studies::kMaxMass_kg));
  cmd->add_option("--posture", options->posture_file,
                  "YAML posture file: posture_deg, velocity_deg_s, acceleration_deg_s2, loads");
  cmd->add_option("--format", options->format, "Output format")->check(CLI::IsMember({"table", "json"}));
  cmd->add_option("--support", options->support,
                  "What carries the body for the torques: pelvis (fixed, default) or standing (the feet)")
      ->check(CLI::IsMember({"pelvis", "standing"}))
      ->needs("--posture");
  cmd->callback([options] { run_body(*options); });
}

}  // namespace ergopop::app
