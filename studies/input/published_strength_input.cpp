#include "studies/input/published_strength_input.hpp"

#include <algorithm>
#include <stdexcept>

#include "models/anderson_2007_strength.hpp"
#include "models/harbo_2012_strength.hpp"
#include "models/joint_strength.hpp"
#include "models/published_strength_law.hpp"

namespace ergopop::studies {

namespace {

// The ages the sources' samples span: Harbo 2012 15–83 years, Anderson 2007 18 to over 65.
constexpr double kMinAgeYears = 15.0;
constexpr double kMaxAgeYears = 90.0;

AgeRange parse_range(const YamlInput& in, const YAML::Node& node, const std::string& what) {
  in.require_map(node, what, {"min", "max"});
  AgeRange r;
  r.min_years = in.number_in(in.required(node, "min"), what + ".min", kMinAgeYears, kMaxAgeYears);
  r.max_years = in.number_in(in.required(node, "max"), what + ".max", r.min_years, kMaxAgeYears);
  return r;
}

}  // namespace

bool is_published_strength_model(const std::string& model) {
  return model == "anderson_2007" || model == "harbo_2012" || model == "harbo_2012_angle";
}

StrengthSpec parse_published_strength(const YamlInput& in, const YAML::Node& node, const std::string& model) {
  for (const char* key : {"relative_load_at_mean", "cv", "female_ratio"})
    if (node[key])
      in.fail(node[key], std::string("strength.") + key + " is not used by the strength model '" + model +
                             "': its strength, spread and sex difference come from the source");
  StrengthSpec s;
  s.model = model;
  s.action = in.text(in.required(node, "action"), "strength.action");
  try {
    const models::JointAction action = models::parse_joint_action(s.action);
    // Build the law once for a man at the neutral posture: it throws, naming what the source covers, for
    // an action the source has no data for.
    static_cast<void>(models::published_strength_law(models::parse_published_strength_source(model), action,
                                                     models::Sex::male, 0.0, 0.0));
  } catch (const std::invalid_argument& e) {
    in.fail(node["action"], e.what());
  }
  return s;
}

std::array<AgeRange, 2> parse_age_years(const YamlInput& in, const YAML::Node& node, double female_fraction) {
  in.require_map(node, "population.age_years", {"male", "female"});
  std::array<AgeRange, 2> ranges{};
  if (female_fraction < 1.0)
    ranges[0] = parse_range(in, in.required(node, "male"), "population.age_years.male");
  if (female_fraction > 0.0)
    ranges[1] = parse_range(in, in.required(node, "female"), "population.age_years.female");
  return ranges;
}

void check_age_given(const YamlInput& in, const YAML::Node& population, const PopulationSpec& p,
                     const std::vector<OutcomeJointSpec>& joints) {
  const bool published = std::any_of(joints.begin(), joints.end(), [](const OutcomeJointSpec& j) {
    return is_published_strength_model(j.strength.model);
  });
  if (published && !p.age_years)
    in.fail(population,
            "a joint's strength model depends on age: population.age_years is required, e.g. "
            "{male: {min: 20, max: 65}, female: {min: 20, max: 65}}");
}

}  // namespace ergopop::studies
