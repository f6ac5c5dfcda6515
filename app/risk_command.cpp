// `ergopop risk`: one worker at one posture, what an ergonomist reads first beside fatigue: the low-back
// compression and shear at L5/S1 (single-equivalent-muscle model, models/low_back_load.hpp) against the
// NIOSH limits.
#include <memory>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/option_checks.hpp"
#include "models/anthropometric_population.hpp"
#include "models/body_model.hpp"
#include "models/body_support.hpp"
#include "models/low_back_load.hpp"
#include "reports/output_file.hpp"
#include "reports/risk_report.hpp"
#include "studies/input/anthropometry_ranges.hpp"
#include "studies/input/posture_file.hpp"

namespace ergopop::app {
namespace {

struct RiskOptions {
  double stature_m = models::kProjectReferenceMale.stature_m;
  double mass_kg = models::kProjectReferenceMale.mass_kg;
  std::string posture_file;
  std::string support = "pelvis";
  std::string format = "table";
};

void run_risk(const RiskOptions& options) {
  const models::BodyModel body = models::BodyModel::build({options.stature_m, options.mass_kg});
  const studies::TaskState state = studies::load_task_state_file(options.posture_file);
  const models::BodySupport support = models::parse_body_support(options.support);
  const std::vector<models::ExternalWrench> loads = models::resolve_loads(body, state.loads);
  const reports::PostureRisk risk{
      body, support,
      models::low_back::low_back_load(body, state.q(), state.qd(), state.qdd(), loads, support)};
  const std::string text =
      options.format == "json" ? reports::render_risk_json(risk) : reports::render_risk_table(risk);
  reports::write_standard_output(text);
}

}  // namespace

void add_risk_command(CLI::App& app) {
  auto options = std::make_shared<RiskOptions>();
  auto* cmd = app.add_subcommand("risk",
                                 "One worker at one posture: L5/S1 compression and shear against the NIOSH "
                                 "back compression design and upper limits");
  cmd->add_option("--posture", options->posture_file,
                  "YAML posture file: posture_deg, velocity_deg_s, acceleration_deg_s2, loads")
      ->required();
  cmd->add_option("--support", options->support,
                  "What carries the body: pelvis (fixed, default) or standing (the feet)")
      ->check(CLI::IsMember({"pelvis", "standing"}));
  cmd->add_option("--stature", options->stature_m, "Stature in metres (default: 50th-percentile male, 1.759)")
      ->check(decimal_in(studies::kMinStature_m, studies::kMaxStature_m));
  cmd->add_option("--mass", options->mass_kg, "Body mass in kg (default: 50th-percentile male, 78.9)")
      ->check(decimal_in(studies::kMinMass_kg, studies::kMaxMass_kg));
  cmd->add_option("--format", options->format, "Output format")->check(CLI::IsMember({"table", "json"}));
  cmd->callback([options] { run_risk(*options); });
}

}  // namespace ergopop::app
