#include "studies/pipeline/static_task_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "models/joint_table.hpp"
#include "models/strength_profile.hpp"
#include "studies/input/input_error.hpp"
#include "studies/pipeline/published_strength_notes.hpp"

namespace ergopop::studies {

namespace {
constexpr double kNoTorque_nm = 1e-6;
}  // namespace

namespace {

// Position of `value` in `values`, appending it if new.
template <class T>
std::size_t slot_of(std::vector<T>& values, T value) {
  const auto it = std::find(values.begin(), values.end(), value);
  if (it != values.end()) return static_cast<std::size_t>(it - values.begin());
  values.push_back(value);
  return values.size() - 1;
}

// The joint of the body whose angle an action's published strength depends on: an action of the hip, knee
// or ankle must be reported at that joint's flexion (dorsiflexion) axis, whose anatomical angle is the
// source's angle (models/anderson_2007_strength.hpp, "Angle zero and sign"); the elbow's at its flexion
// axis (models/single_subject_torque_angle.hpp, "Angle zero and sign").
std::string_view joint_axis_of(models::JointAction action) {
  switch (action) {
    case models::JointAction::hip_flexion:
    case models::JointAction::hip_extension:
      return "hip_flexion";
    case models::JointAction::knee_flexion:
    case models::JointAction::knee_extension:
      return "knee_flexion";
    case models::JointAction::ankle_dorsiflexion:
    case models::JointAction::ankle_plantarflexion:
      return "ankle_dorsiflexion";
    case models::JointAction::elbow_flexion:
    case models::JointAction::elbow_extension:
      return "elbow_flexion";
    default:
      return "";
  }
}

void set_published_strength(const Study& study, const OutcomeJointSpec& spec, models::JointAction action,
                            ReportedJoint& joint) {
  const models::PublishedStrengthSource source = models::parse_published_strength_source(spec.strength.model);
  const std::string_view axis = joint_axis_of(action);
  const bool angle_dependent = source == models::PublishedStrengthSource::anderson_2007 ||
                               source == models::PublishedStrengthSource::harbo_2012_angle;
  if (angle_dependent &&
      (spec.joint_name.size() < axis.size() ||
       spec.joint_name.compare(spec.joint_name.size() - axis.size(), axis.size(), axis) != 0))
    throw InputError(spec.source_location + ": joint '" + spec.label + "': strength " +
                     std::string(models::to_string(action)) + " (" + std::string(models::to_string(source)) +
                     ") depends on the " + std::string(axis) + " angle, so it must be reported at a *_" +
                     std::string(axis) + " joint, not '" + spec.joint_name + "'");
  const double angle_rad = study.task.state.angle_rad(joint.joint);
  const double rate_rad_s = study.task.state.velocity_rad_s(joint.joint);
  joint.published = true;
  for (models::Sex sex : {models::Sex::male, models::Sex::female}) {
    const std::size_t s = static_cast<std::size_t>(models::sex_index(sex));
    joint.published_law[s] = models::published_strength_law(source, action, sex, angle_rad, rate_rad_s);
    const double age = study.population.age_years ? (*study.population.age_years)[s].middle_years() : 0.0;
    joint.strength[s] = joint.published_law[s].at(age, study.population.reference_stature_m,
                                                  study.population.reference_mass_kg);
  }
}

}  // namespace

void StaticTaskModel::add_provenance(std::string_view provenance) {
  if (provenance.empty() || strength_provenance_.find(provenance) != std::string::npos) return;
  if (!strength_provenance_.empty()) strength_provenance_ += "; ";
  strength_provenance_ += provenance;
}

StaticTaskModel::StaticTaskModel(const Study& study, std::span<const double> calibration_torque_nm) {
  if (study.joints.size() > kMaxReportedJoints)
    throw InputError(study.source + ": a study reports at most " + std::to_string(kMaxReportedJoints) +
                     " joints, got " + std::to_string(study.joints.size()));
  const models::JointVector q = models::q_from_anatomical(study.task.state.angle_rad);
  const models::StaticTorqueBasis basis(q, study.task.state.loads, study.task.support);
  // Torques in the anatomical sense of each joint (positive = the torque a flexion moment makes).
  const models::JointVector a = models::anatomical_torque(basis.gravity_per_m_kg());
  const models::JointVector b = models::anatomical_torque(basis.force_per_m());
  const models::JointVector c = models::anatomical_torque(basis.moment());
  const models::JointVector shift_a = models::anatomical_torque(basis.shift_gravity_per_m_kg());
  const models::JointVector shift_b = models::anatomical_torque(basis.shift_force_per_m());
  const models::JointVector shift_c = models::anatomical_torque(basis.shift_moment());
  const PopulationSpec& population = study.population;

  for (const OutcomeJointSpec& spec : study.joints) {
    ReportedJoint joint;
    joint.label = spec.label;
    joint.joint = models::joint_index(spec.joint_name);
    const models::JointAction action = models::parse_joint_action(spec.strength.action);
    joint.action_slot = slot_of(actions_, action);
    const std::size_t group_slot = slot_of(groups_, models::parse_muscle_group(spec.muscle_group));
    if (group_slot == resistance_laws_.size()) {
      resistance_laws_.push_back(spec.resistance);
    } else if (resistance_laws_[group_slot].mean_min != spec.resistance.mean_min ||
               resistance_laws_[group_slot].sd_min != spec.resistance.sd_min) {
      throw InputError(spec.source_location + ": joint '" + spec.label + "' gives muscle group '" +
                       spec.muscle_group +
                       "' a different fatigue-resistance law than an earlier joint of that group");
    }
    joint.group_slot = group_slot;
    joint.torque_per_m_kg = a(joint.joint);
    joint.torque_per_m = b(joint.joint);
    joint.torque_constant_nm = c(joint.joint);
    joint.shares_couples = basis.standing();
    joint.shift_per_m_kg = shift_a(joint.joint);
    joint.shift_per_m = shift_b(joint.joint);
    joint.shift_constant_nm = shift_c(joint.joint);
    joint.right_vertical = basis.right_vertical();
    joint.total_vertical = basis.total_vertical();
    joint.reference_torque_nm =
        calibration_torque_nm.empty()
            ? joint.torque_nm(population.reference_stature_m, population.reference_mass_kg)
            : calibration_torque_nm[joints_.size()];

    if (spec.strength.model != "calibrated") {
      set_published_strength(study, spec, action, joint);
      add_provenance(models::published_strength_provenance(joint.published_law[0].source));
      add_provenance(published_strength_notes(study, spec, joint));
      joints_.push_back(std::move(joint));
      continue;
    }
    // Calibrated profile: S such that the reference worker's |τ|/S is the study's target; a joint the
    // posture and loads do not load (τ = 0 up to rounding, 1 µN·m) has no such S.
    if (!(std::abs(joint.reference_torque_nm) > kNoTorque_nm))
      throw InputError(spec.source_location + ": joint '" + spec.label + "' (" + spec.joint_name +
                       "): the task puts no torque on it at the reference body, so no strength can be " +
                       "calibrated to relative_load_at_mean; report a joint the posture or loads load");
    models::CalibratedStrengthProfile profile;
    const double male_mean_nm =
        models::calibrated_mean_nm(joint.reference_torque_nm, spec.strength.relative_load_at_mean);
    profile.set(action, models::Sex::male, {male_mean_nm, spec.strength.cv});
    profile.set(action, models::Sex::female, {male_mean_nm * spec.strength.female_ratio, spec.strength.cv});
    for (models::Sex sex : {models::Sex::male, models::Sex::female})
      joint.strength[models::sex_index(sex)] = profile.strength(action, models::StrengthPosture{}, sex);
    add_provenance(profile.provenance());
    joints_.push_back(std::move(joint));
  }
}

}  // namespace ergopop::studies
